// Starting the CLI as a child process, for the tests that signal or kill it mid-run
// (interrupt_cli_test.cpp, kill9_cli_test.cpp), and what such a run may leave behind.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "support/child_process.hpp"
#include "support/paths.hpp"

namespace testsupport {

// `hls4pc-sim args...`, stdin and stdout on /dev/null, stderr into `err_file`.
inline pid_t spawn_cli(const std::vector<std::string>& args, const std::string& err_file) {
    std::vector<std::string> all{testsupport::sim_exe()};
    all.insert(all.end(), args.begin(), args.end());
    const pid_t pid = spawn_child(all, err_file);
    REQUIRE(pid > 0);
    return pid;
}

// How a child run ended and the most memory it held.
inline ChildPeak run_cli_peak(const std::vector<std::string>& args, const std::string& err_file) {
    const ChildPeak p = wait_child_peak(spawn_cli(args, err_file));
    REQUIRE(p.waited);
    return p;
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
