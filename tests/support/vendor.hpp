// The read-only vendor sources under ../shared/vendor (the HLS4PC library, Xilinx's open
// ap_types): tests that compile them check them against its SHA256SUMS first.
#pragma once

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <sys/wait.h>

#include "support/paths.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

namespace testsupport {

// A shell command's exit status (128 + signal when killed).
inline int shell(const std::string& command) {
    const int status = std::system(command.c_str());
    return status == -1 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline std::filesystem::path vendor_dir() { return std::filesystem::path(shared_dir()) / "vendor"; }

// Every file of vendor/<folder> is pinned by vendor/SHA256SUMS and matches it (REQUIREs).
inline void verify_vendor(const std::string& folder, const std::filesystem::path& scratch) {
    namespace fs = std::filesystem;
    const fs::path vendor = vendor_dir(), sums = scratch / (folder + ".sha256");
    REQUIRE(shell("grep -E '^[0-9a-f]{64}  \\./" + folder + "/' " + shell_word((vendor / "SHA256SUMS").string()) + " > " +
                  shell_word(sums.string())) == 0);
    std::set<std::string> pinned;
    std::ifstream in(sums);
    for (std::string line; std::getline(in, line);) pinned.insert(line.substr(66));
    for (const auto& e : fs::recursive_directory_iterator(vendor / folder))
        if (e.is_regular_file()) {
            const std::string rel = "./" + fs::relative(e.path(), vendor).generic_string();
            INFO(rel << " is not pinned by " << (vendor / "SHA256SUMS").string());
            CHECK(pinned.count(rel) == 1);
        }
    const fs::path log = scratch / (folder + ".sha256.log");
    const int rc = shell("cd " + shell_word(vendor.string()) + " && sha256sum -c --quiet " + shell_word(sums.string()) +
                         " > " + shell_word(log.string()) + " 2>&1");
    INFO("sha256sum -c against " << (vendor / "SHA256SUMS").string() << ":\n" << slurp(log.string()));
    REQUIRE(rc == 0);
}

}  // namespace testsupport
