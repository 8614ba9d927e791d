// Runs the hls4pc-sim binary as a user would and captures exit code, stdout and stderr.
#pragma once

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "support/paths.hpp"

namespace testsupport {

struct CliResult {
    int exit_code = -1;
    std::string out, err;
};

inline std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// `args` is appended to the binary's path as shell words (quote them yourself); `env`, if
// any, goes before it as the shell's VAR=value words.
inline CliResult run_cli_env(const std::string& env, const std::string& args) {
    static int counter = 0;
    const std::string base = (std::filesystem::temp_directory_path() /
                              ("hls4pc-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)))
                                 .string();
    const std::string cmd = env + " " + sim_exe() + " " + args + " >" + base + ".out 2>" + base + ".err </dev/null";
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    std::remove((base + ".out").c_str());
    std::remove((base + ".err").c_str());
    return r;
}

inline CliResult run_cli(const std::string& args) { return run_cli_env("", args); }

}  // namespace testsupport
