// Reading the YAML (or JSON, which is YAML) configuration files of models/ and hw_config/.
// A ConfigNode remembers which keys were read, so a misspelt key is an error instead of
// being ignored; every error names the file, the field path, the value and what was
// expected (InputError, exit 2).
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fixed/format.hpp"

namespace hls4pc::io {

class ConfigNode {
public:
    // Limits every configuration file is checked against before it is parsed.
    static constexpr std::size_t kMaxConfigBytes = 16u << 20;
    static ConfigNode load(const std::string& path);  // file missing / not YAML -> InputError
    // The same from text already in memory; `name` is what errors quote (the fuzz target's).
    static ConfigNode parse(const std::string& text, const std::string& name);
    ConfigNode(YAML::Node node, std::string file, std::string path);

    bool has(const std::string& key) const;
    ConfigNode child(const std::string& key);            // required map/sequence
    std::optional<ConfigNode> optional_child(const std::string& key);
    std::vector<ConfigNode> items();                     // a sequence's elements
    std::vector<std::string> keys() const;               // a map's keys, in file order

    long long integer(const std::string& key, long long lo, long long hi);  // required
    long long integer(const std::string& key, long long fallback, long long lo, long long hi);
    double number(const std::string& key, double fallback, double lo, double hi);
    bool boolean(const std::string& key, bool fallback);
    std::string text(const std::string& key);
    std::string text(const std::string& key, const std::string& fallback);
    // One of `choices`; the error lists them.
    std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices);
    fx::Format format(const std::string& key, const fx::Format& fallback);
    std::vector<long long> integers(const std::string& key, long long lo, long long hi);

    // This node as a scalar (for sequences of scalars).
    std::string scalar_text() const;
    // A field's value as errors quote it: a scalar's text, a map or list in one-line flow
    // style ("{ii: 2}").
    std::string value_text(const std::string& key) const;

    // Throws naming the first key of this map nobody read (recursion is the caller's:
    // every child a reader took is checked when the reader calls this on it).
    void reject_unknown_keys() const;
    // Every key a reader asked for so far, given or not (what its documentation must list).
    const std::set<std::string>& keys_read() const { return *read_; }
    [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& expected) const;
    std::string where(const std::string& key = "") const;  // "file: field a.b.c"
    const std::string& file() const { return *file_; }
    const std::string& path() const { return path_; }

private:
    YAML::Node lookup(const std::string& key) const;
    YAML::Node node_;
    std::shared_ptr<const std::string> file_;
    std::string path_;
    std::shared_ptr<std::set<std::string>> read_;
};

}  // namespace hls4pc::io
