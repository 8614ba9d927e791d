// A scratch directory removed when the test ends, and small file writers for CLI tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/paths.hpp"

namespace testsupport {

struct ScratchDir {
    std::filesystem::path path;
    explicit ScratchDir(const std::string& name) : path(scratch_dir(name)) {}
    ~ScratchDir() { std::filesystem::remove_all(path); }
    std::string file(const std::string& name) const { return (path / name).string(); }
};

// `s` as one single-quoted shell word.
inline std::string shell_word(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

inline void write_json(const std::string& path, const nlohmann::json& j) { std::ofstream(path) << j.dump(2); }

}  // namespace testsupport
