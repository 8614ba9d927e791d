// What a path holds, to compare before and after a run that must leave it as it was (the
// fault tests): relative path -> bytes, "<dir>" for a directory; the "" key is the path
// itself when it is a file; empty when it does not exist.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "support/run_cli.hpp"

namespace testsupport {

using TreeSnapshot = std::map<std::string, std::string>;

inline TreeSnapshot tree_snapshot(const std::filesystem::path& root) {
    namespace fs = std::filesystem;
    TreeSnapshot s;
    if (!fs::exists(root)) return s;
    if (!fs::is_directory(root)) {
        s[""] = slurp(root.string());
        return s;
    }
    for (const auto& e : fs::recursive_directory_iterator(root))
        s[fs::relative(e.path(), root).string()] = e.is_directory() ? "<dir>" : slurp(e.path().string());
    return s;
}

// What changed between two snapshots, for a failure message.
inline std::string tree_difference(const TreeSnapshot& a, const TreeSnapshot& b) {
    std::string d;
    for (const auto& [k, v] : a)
        if (!b.count(k)) d += "  gone: " + k + "\n";
        else if (b.at(k) != v) d += "  changed: " + k + " (" + std::to_string(v.size()) + " -> " +
                                   std::to_string(b.at(k).size()) + " bytes)\n";
    for (const auto& [k, v] : b)
        if (!a.count(k)) d += "  new: " + k + " (" + std::to_string(v.size()) + " bytes)\n";
    return d;
}

}  // namespace testsupport
