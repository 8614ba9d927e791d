// Starting the CLI as a child process, for the tests that signal or kill it mid-run
// (interrupt_cli_test.cpp, kill9_cli_test.cpp), and what such a run may leave behind.
#pragma once

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <filesystem>
#include <signal.h>
#include <spawn.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "support/paths.hpp"

extern char** environ;

namespace testsupport {

// `hls4pc-sim args...`, stdin and stdout on /dev/null, stderr into `err_file`.
inline pid_t spawn_cli(const std::vector<std::string>& args, const std::string& err_file) {
    std::vector<std::string> all{testsupport::sim_exe()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    // A test run from a background shell ignores SIGINT; the child must not inherit that.
    posix_spawnattr_t at;
    posix_spawnattr_init(&at);
    sigset_t def, none;
    sigemptyset(&def);
    sigaddset(&def, SIGINT);
    sigaddset(&def, SIGTERM);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&at, &def);
    posix_spawnattr_setsigmask(&at, &none);
    posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, argv[0], &fa, &at, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&at);
    REQUIRE(rc == 0);
    return pid;
}

// How a child run ended and the most memory it held (its peak resident set).
struct ChildPeak {
    int exit_code = -1;  // -1: ended by a signal
    long peak_rss_kib = 0;
};
inline ChildPeak run_cli_peak(const std::vector<std::string>& args, const std::string& err_file) {
    const pid_t pid = spawn_cli(args, err_file);
    int status = 0;
    struct rusage ru {};
    REQUIRE(wait4(pid, &status, 0, &ru) == pid);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ru.ru_maxrss};
}

// Names under `dir` that look like a staging path of some process.
inline std::vector<std::string> leftovers(const std::filesystem::path& dir) {
    std::vector<std::string> v;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.find(".partial.") != std::string::npos || n.find(".tmp.") != std::string::npos ||
            n.find(".old.") != std::string::npos)
            v.push_back(e.path().string());
    }
    return v;
}

}  // namespace testsupport
