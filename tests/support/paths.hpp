// Where tests find the CLI binary and the read-only shared material (../shared beside the
// clone, or $HLS4PC_SHARED_DIR), and a scratch folder of their own.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace testsupport {

inline std::string shared_dir() {
    if (const char* env = std::getenv("HLS4PC_SHARED_DIR")) return env;
    return HLS4PC_SHARED_DIR;
}
inline bool shared_present(const std::string& sub) {
    return std::filesystem::exists(std::filesystem::path(shared_dir()) / sub);
}
inline std::string sim_exe() { return HLS4PC_SIM_EXE; }

// A fresh, empty directory for one test (under the system temp dir).
inline std::filesystem::path scratch_dir(const std::string& name) {
    auto p = std::filesystem::temp_directory_path() /
             ("hls4pc-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
}

}  // namespace testsupport
