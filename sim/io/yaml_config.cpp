#include "io/yaml_config.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <yaml-cpp/depthguard.h>

#include "util/did_you_mean.hpp"
#include "util/error.hpp"
#include "util/file_stamp.hpp"

namespace hls4pc::io {

namespace {
std::string join_path(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}
// A bound as a person writes it ("1", "0.5", "1e+12"), not std::to_string's "1.000000".
std::string bound_text(double v) {
    std::ostringstream o;
    o << std::setprecision(15) << v;
    return o.str();
}
}  // namespace

namespace {

// Checks what yaml-cpp accepts but a config must not contain, before any reader walks the
// tree: map keys that are not single values (yaml-cpp throws on converting them later) and
// keys given twice (yaml-cpp keeps both and a reader would see only one). Aliases share
// nodes, so a tree can be exponentially larger than its text ("billion laughs"): the walk
// counts visits and gives up at kMaxConfigNodes.
constexpr std::size_t kMaxConfigNodes = 1000000;

// Nesting deeper than any configuration (a recursive alias such as `a: &x {<<: *x}` makes
// the node graph a cycle): refused before the recursion exhausts the stack.
constexpr int kMaxConfigDepth = 256;

void check_tree(const YAML::Node& n, const std::string& name, const std::string& path, std::size_t& visits,
                int depth = 0) {
    if (depth > kMaxConfigDepth)
        throw InputError(name + ": field '" + path.substr(0, 200) + "...': nested deeper than " +
                         std::to_string(kMaxConfigDepth) + " levels (a recursive alias?), expected a configuration file");
    if (++visits > kMaxConfigNodes)
        throw InputError(name + ": more than " + std::to_string(kMaxConfigNodes) +
                         " values (through aliases?), expected a configuration file");
    const auto where = [&](const std::string& p) { return name + ": field '" + (p.empty() ? "(top level)" : p) + "'"; };
    if (n.IsMap()) {
        std::set<std::string> seen;
        for (const auto& kv : n) {
            if (kv.first.IsNull() || (kv.first.IsScalar() && kv.first.Scalar().empty()))
                throw InputError(where(path) + ": has an empty key (line " + std::to_string(kv.first.Mark().line + 1) +
                                 "), expected field names");
            if (!kv.first.IsScalar())
                throw InputError(where(path) + ": has a key that is not a single value (a list or map as a key, line " +
                                 std::to_string(kv.first.Mark().line + 1) + "), expected field names");
            const std::string key = kv.first.Scalar();
            if (!seen.insert(key).second)
                throw InputError(where(join_path(path, key)) + ": given twice (line " +
                                 std::to_string(kv.first.Mark().line + 1) + "), expected each field once");
            check_tree(kv.second, name, join_path(path, key), visits, depth + 1);
        }
    } else if (n.IsSequence()) {
        for (std::size_t i = 0; i < n.size(); ++i) check_tree(n[i], name, path + "[" + std::to_string(i) + "]", visits, depth + 1);
    }
}

}  // namespace

namespace {
std::string read_config_text(const std::string& path);
}

ConfigNode ConfigNode::load(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path + ": is a directory, expected a YAML or JSON configuration file");
    const std::string text =
        read_unchanged(path, "configuration file", [&] { return read_config_text(path); });
    return parse(text, path);
}

namespace {

std::string read_config_text(const std::string& path) {
    std::error_code ec;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the configuration file");
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > ConfigNode::kMaxConfigBytes)
        throw InputError(path + ": " + std::to_string(size) + " bytes, expected a configuration file of at most " +
                         std::to_string(ConfigNode::kMaxConfigBytes) + " bytes");
    // Read at most one byte more than the limit: a device or pipe (/dev/zero) has no size.
    std::string text;
    try {
        char buf[1 << 16];
        while (text.size() <= ConfigNode::kMaxConfigBytes && in.read(buf, sizeof buf).gcount() > 0) {
            text.append(buf, (std::size_t)in.gcount());
            if (!in) break;
        }
    } catch (const std::exception& e) {
        throw InputError(path + ": cannot read the configuration file (" + e.what() + ")");
    }
    if (in.bad()) throw InputError(path + ": cannot read the configuration file");
    if (text.size() > ConfigNode::kMaxConfigBytes)
        throw InputError(path + ": more than " + std::to_string(ConfigNode::kMaxConfigBytes) +
                         " bytes, expected a configuration file of at most " + std::to_string(ConfigNode::kMaxConfigBytes) + " bytes");
    return text;
}

}  // namespace

ConfigNode ConfigNode::parse(const std::string& text, const std::string& name) {
    if (text.size() > ConfigNode::kMaxConfigBytes)
        throw InputError(name + ": " + std::to_string(text.size()) + " bytes, expected a configuration file of at most " +
                         std::to_string(ConfigNode::kMaxConfigBytes) + " bytes");
    if (text.find('\0') != std::string::npos)
        throw InputError(name + ": contains a NUL byte at offset " + std::to_string(text.find('\0')) +
                         ", expected a YAML or JSON text file");
    try {
        YAML::Node root = YAML::Load(text);
        if (!root.IsMap()) throw InputError(name + ": expected a map of fields at the top level");
        std::size_t visits = 0;
        check_tree(root, name, "", visits);
        return ConfigNode(root, name, "");
    } catch (const YAML::DeepRecursion& e) {
        throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: nested more than " +
                         std::to_string(e.depth() - 1) + " levels deep");
    } catch (const YAML::Exception& e) {
        throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
    }
}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)),
      file_(std::make_shared<const std::string>(std::move(file))),
      path_(std::move(path)),
      read_(std::make_shared<std::set<std::string>>()) {}

std::string ConfigNode::where(const std::string& key) const {
    const std::string p = key.empty() ? path_ : join_path(path_, key);
    return *file_ + ": field '" + (p.empty() ? "(top level)" : p) + "'";
}

void ConfigNode::fail(const std::string& key, const std::string& value, const std::string& expected) const {
    throw_bad_value(where(key), value, expected);
}

YAML::Node ConfigNode::lookup(const std::string& key) const {
    if (!node_.IsMap()) throw InputError(where() + ": expected a map");
    read_->insert(key);
    return node_[key];
}

bool ConfigNode::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }

ConfigNode ConfigNode::child(const std::string& key) {
    YAML::Node n = lookup(key);
    if (!n.IsDefined() || n.IsNull()) throw InputError(where(key) + ": missing (required)");
    ConfigNode c(n, *file_, join_path(path_, key));
    return c;
}

std::optional<ConfigNode> ConfigNode::optional_child(const std::string& key) {
    if (!has(key)) {
        read_->insert(key);
        return std::nullopt;
    }
    return child(key);
}

std::vector<ConfigNode> ConfigNode::items() {
    if (!node_.IsSequence()) throw InputError(where() + ": expected a list");
    std::vector<ConfigNode> out;
    for (std::size_t i = 0; i < node_.size(); ++i)
        out.emplace_back(node_[i], *file_, path_ + "[" + std::to_string(i) + "]");
    return out;
}

std::vector<std::string> ConfigNode::keys() const {
    std::vector<std::string> out;
    if (!node_.IsMap()) throw InputError(where() + ": expected a map");
    for (const auto& kv : node_) out.push_back(kv.first.IsScalar() ? kv.first.Scalar() : "(not a single value)");
    return out;
}

std::string ConfigNode::scalar_text() const {
    if (!node_.IsScalar()) throw InputError(where() + ": expected a single value");
    return node_.Scalar();
}

std::string ConfigNode::value_text(const std::string& key) const {
    const YAML::Node n = lookup(key);
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter out;
    out.SetMapFormat(YAML::Flow);
    out.SetSeqFormat(YAML::Flow);
    out << n;
    return out.c_str();
}

long long ConfigNode::integer(const std::string& key, long long lo, long long hi) {
    YAML::Node n = lookup(key);
    if (!n.IsDefined() || n.IsNull()) throw InputError(where(key) + ": missing (required, an integer in [" +
                                                       std::to_string(lo) + ", " + std::to_string(hi) + "])");
    const std::string range = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!n.IsScalar()) fail(key, "(not a single value)", range);
    long long v = 0;
    try {
        std::size_t used = 0;
        v = std::stoll(n.Scalar(), &used, 0);
        if (used != n.Scalar().size()) fail(key, n.Scalar(), range);
    } catch (const std::logic_error&) {
        fail(key, n.Scalar(), range);
    }
    if (v < lo || v > hi) fail(key, n.Scalar(), range);
    return v;
}

long long ConfigNode::integer(const std::string& key, long long fallback, long long lo, long long hi) {
    if (!has(key)) {
        read_->insert(key);
        return fallback;
    }
    return integer(key, lo, hi);
}

double ConfigNode::number(const std::string& key, double fallback, double lo, double hi) {
    if (!has(key)) {
        read_->insert(key);
        return fallback;
    }
    YAML::Node n = lookup(key);
    const std::string range = "a number in [" + bound_text(lo) + ", " + bound_text(hi) + "]";
    if (!n.IsScalar()) fail(key, "(not a single value)", range);
    double v = 0;
    try {
        std::size_t used = 0;
        v = std::stod(n.Scalar(), &used);
        if (used != n.Scalar().size()) fail(key, n.Scalar(), range);
    } catch (const std::logic_error&) {
        fail(key, n.Scalar(), range);
    }
    if (!std::isfinite(v) || v < lo || v > hi) fail(key, n.Scalar(), range);
    return v;
}

bool ConfigNode::boolean(const std::string& key, bool fallback) {
    if (!has(key)) {
        read_->insert(key);
        return fallback;
    }
    YAML::Node n = lookup(key);
    const std::string s = n.IsScalar() ? n.Scalar() : "(not a single value)";
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
    fail(key, s, "true or false");
}

std::string ConfigNode::text(const std::string& key) {
    YAML::Node n = lookup(key);
    if (!n.IsDefined() || n.IsNull()) throw InputError(where(key) + ": missing (required)");
    if (!n.IsScalar()) fail(key, "(not a single value)", "a text value");
    return n.Scalar();
}

std::string ConfigNode::text(const std::string& key, const std::string& fallback) {
    if (!has(key)) {
        read_->insert(key);
        return fallback;
    }
    return text(key);
}

std::string ConfigNode::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) {
    const std::string v = text(key, fallback);
    for (const auto& c : choices)
        if (c == v) return v;
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    fail(key, v, "one of " + list);
}

fx::Format ConfigNode::format(const std::string& key, const fx::Format& fallback) {
    if (!has(key)) {
        read_->insert(key);
        return fallback;
    }
    const std::string s = text(key);
    try {
        return fx::Format::parse(s);
    } catch (const InputError& e) {
        throw InputError(where(key) + ": " + e.what());
    }
}

std::vector<long long> ConfigNode::integers(const std::string& key, long long lo, long long hi) {
    YAML::Node n = lookup(key);
    if (!n.IsDefined() || !n.IsSequence()) throw InputError(where(key) + ": expected a list of integers");
    std::vector<long long> out;
    ConfigNode list(n, *file_, join_path(path_, key));
    for (auto& item : list.items()) {
        const std::string s = item.scalar_text();
        long long v = 0;
        try {
            std::size_t used = 0;
            v = std::stoll(s, &used, 0);
            if (used != s.size()) item.fail("", s, "an integer");
        } catch (const std::logic_error&) {
            item.fail("", s, "an integer");
        }
        if (v < lo || v > hi)
            item.fail("", s, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        out.push_back(v);
    }
    return out;
}

void ConfigNode::reject_unknown_keys() const {
    if (!node_.IsMap()) return;
    for (const auto& kv : node_) {
        const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "(not a single value)";
        if (read_->count(k)) continue;
        const std::string hint =
            did_you_mean(k, std::vector<std::string>(read_->begin(), read_->end()), path_.empty() ? "" : path_ + ".");
        throw InputError(where(k) + ": unknown field" + (hint.empty() ? " (misspelt?)" : hint));
    }
}

}  // namespace hls4pc::io
