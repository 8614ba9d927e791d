#include "dse/parameter_space.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "io/yaml_config.hpp"
#include "util/did_you_mean.hpp"
#include "util/error.hpp"

namespace hls4pc::dse {

namespace {

const std::vector<std::string> kLayerFields = {"pe", "simd", "relu_simd", "res_type", "ram_style"};
const char* kPathsExpected =
    "one of <layer>.pe|simd|relu_simd|res_type|ram_style (a layer, `default`, `*` or `<prefix>.*`), knn.pes, "
    "clock_mhz, fifo.default_depth, schedule, hls_tool, latency.<kind or stage>.ii|depth|schedule";

std::string where(const std::string& path) { return "parameter '" + path + "'"; }

[[noreturn]] void bad_path(const std::string& path, const std::string& why, const std::string& hint = "") {
    throw InputError(where(path) + ": " + why + hint + "; expected " + kPathsExpected);
}

std::string trim(const std::string& s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace((unsigned char)s[b])) ++b;
    while (e > b && std::isspace((unsigned char)s[e - 1])) --e;
    return s.substr(b, e - b);
}

long long parse_integer(const std::string& path, const std::string& value, long long lo, long long hi) {
    const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    long long v = 0;
    try {
        std::size_t used = 0;
        v = std::stoll(value, &used, 10);
        if (used != value.size()) throw_bad_value(where(path), value, expected);
    } catch (const std::logic_error&) {
        throw_bad_value(where(path), value, expected);
    }
    if (v < lo || v > hi) throw_bad_value(where(path), value, expected);
    return v;
}

double parse_number(const std::string& path, const std::string& value, double lo, double hi) {
    const std::string expected = "a number in [" + std::to_string((long long)lo) + ", " + std::to_string((long long)hi) + "]";
    double v = 0;
    try {
        std::size_t used = 0;
        v = std::stod(value, &used);
        if (used != value.size()) throw_bad_value(where(path), value, expected);
    } catch (const std::logic_error&) {
        throw_bad_value(where(path), value, expected);
    }
    if (!(v >= lo && v <= hi)) throw_bad_value(where(path), value, expected);
    return v;
}

std::string parse_choice(const std::string& path, const std::string& value, const std::vector<std::string>& choices) {
    if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    throw_bad_value(where(path), value, "one of " + list);
}

// A parsed path.
struct Parsed {
    enum Kind { Layer, KnnPes, Clock, FifoDefault, Latency, Schedule, Tool } kind = Layer;
    std::string key;    // layer name (or wildcard pattern), latency key
    std::string field;  // layer field, ii|depth
};

Parsed parse_path(const std::string& path) {
    if (path.empty()) bad_path(path, "empty path");
    if (path == "clock_mhz") return {Parsed::Clock, "", ""};
    if (path == "knn.pes") return {Parsed::KnnPes, "", ""};
    if (path == "fifo.default_depth") return {Parsed::FifoDefault, "", ""};
    if (path == "schedule") return {Parsed::Schedule, "", ""};
    if (path == "hls_tool") return {Parsed::Tool, "", ""};
    if (path.rfind("latency.", 0) == 0) {
        const auto dot = path.rfind('.');
        const std::string key = path.substr(8, dot > 8 ? dot - 8 : 0);
        const std::string field = path.substr(dot + 1);
        if (dot <= 8 || key.empty() || (field != "ii" && field != "depth" && field != "schedule"))
            bad_path(path, "a latency path is latency.<kind or stage>.ii, .depth or .schedule");
        return {Parsed::Latency, key, field};
    }
    const auto dot = path.rfind('.');
    static const std::vector<std::string> kFixedPaths = {"clock_mhz", "knn.pes", "fifo.default_depth", "schedule",
                                                         "hls_tool"};
    if (dot == std::string::npos || dot == 0) bad_path(path, "unknown parameter", did_you_mean(path, kFixedPaths));
    const std::string layer = path.substr(0, dot), field = path.substr(dot + 1);
    if (layer == "knn" || layer == "fifo") bad_path(path, "unknown parameter", did_you_mean(path, kFixedPaths));
    if (std::find(kLayerFields.begin(), kLayerFields.end(), field) == kLayerFields.end())
        bad_path(path, "unknown layer field '" + field + "'", did_you_mean(field, kLayerFields, layer + "."));
    if (layer.find('*') != std::string::npos && layer != "*" &&
        (layer.size() < 3 || layer.compare(layer.size() - 2, 2, ".*") != 0 ||
         layer.substr(0, layer.size() - 2).find('*') != std::string::npos))
        bad_path(path, "a wildcard is `*.<field>` (every layer) or `<prefix>.*.<field>` (the layers under <prefix>)");
    return {Parsed::Layer, layer, field};
}

// 0: `*.`, 1: `prefix.*.`, 2: concrete.
int specificity(const std::string& path) {
    if (path.rfind("*.", 0) == 0) return 0;
    return is_wildcard(path) ? 1 : 2;
}

void apply_parsed(graph::HwSpec& hw, const Parsed& p, const std::string& path, const std::string& value) {
    switch (p.kind) {
    case Parsed::Clock: hw.clock_mhz = parse_number(path, value, 1.0, 2000.0); return;
    case Parsed::KnnPes: hw.knn_pes = (int)parse_integer(path, value, 1, 4096); return;
    case Parsed::FifoDefault:
        if (value == "auto") hw.fifo_default_depth.reset();
        else {
            const std::string expected = "auto or an integer in [1, " + std::to_string(1 << 26) + "]";
            try {
                hw.fifo_default_depth = (int)parse_integer(path, value, 1, 1 << 26);
            } catch (const InputError&) {
                throw_bad_value(where(path), value, expected);
            }
        }
        return;
    case Parsed::Schedule:
        // Every stage, as --schedule: `report` plays the reports there are.
        hw.force_schedule(graph::parse_schedule(parse_choice(path, value, {"ideal", "as-written", "report"})), std::nullopt);
        return;
    case Parsed::Tool:
        hw.hls_tool = *graph::parse_tool(parse_choice(path, value, {"vivado-hls-2019.2", "vitis-hls-2022.2"}));
        return;
    case Parsed::Latency: {
        auto& l = hw.latency[p.key];
        if (p.field == "schedule") {
            l.schedule = graph::parse_schedule(parse_choice(path, value, {"ideal", "as-written", "report"}));
        } else if (p.field == "ii") {
            if (value == "fold") l.ii = 0;
            else {
                try {
                    l.ii = (int)parse_integer(path, value, 1, 1 << 20);
                } catch (const InputError&) {
                    throw_bad_value(where(path), value, "fold or an integer in [1, " + std::to_string(1 << 20) + "]");
                }
            }
        } else {
            l.depth = (int)parse_integer(path, value, 0, 1 << 24);
        }
        return;
    }
    case Parsed::Layer: break;
    }
    if (is_wildcard(p.key)) throw InputError(where(path) + ": a wildcard path needs the model's layer names");
    auto it = hw.layers.find(p.key);
    if (it == hw.layers.end()) {
        auto d = hw.layers.find("default");
        it = hw.layers.emplace(p.key, d != hw.layers.end() ? d->second : graph::LayerFolding{}).first;
    }
    graph::LayerFolding& f = it->second;
    if (p.field == "pe") f.pe = (int)parse_integer(path, value, 1, 65536);
    else if (p.field == "simd") f.simd = (int)parse_integer(path, value, 1, 65536);
    else if (p.field == "relu_simd") f.relu_simd = (int)parse_integer(path, value, 0, 65536);
    else if (p.field == "res_type") f.res_type = parse_choice(path, value, {"lut", "dsp"});
    else f.ram_style = parse_choice(path, value, {"auto", "block", "distributed"});
}

}  // namespace

bool is_wildcard(const std::string& path) { return path.find('*') != std::string::npos; }

std::vector<std::string> expand_path(const std::string& path, const std::vector<std::string>& layers) {
    if (!is_wildcard(path)) return {path};
    const Parsed p = parse_path(path);
    const std::string prefix = p.key == "*" ? "" : p.key.substr(0, p.key.size() - 1);  // "s1." for "s1.*"
    std::vector<std::string> out;
    for (const auto& l : layers)
        if (l.compare(0, prefix.size(), prefix) == 0) out.push_back(l + "." + p.field);
    if (out.empty()) throw InputError(where(path) + ": the wildcard matches no layer of the model");
    return out;
}

void validate_path(const std::string& path, const std::vector<std::string>* layers) {
    const Parsed p = parse_path(path);
    if (p.kind != Parsed::Layer || !layers) return;
    if (is_wildcard(path)) {
        expand_path(path, *layers);
        return;
    }
    if (p.key != "default" && std::find(layers->begin(), layers->end(), p.key) == layers->end()) {
        std::string list;
        for (std::size_t i = 0; i < layers->size() && i < 6; ++i) list += (*layers)[i] + ", ";
        // "layers.s4.transfer": the hw config's `layers:` map written into the path.
        std::string hint;
        for (const auto& l : *layers)
            if (p.key.size() > l.size() + 1 && p.key.compare(p.key.size() - l.size(), l.size(), l) == 0 &&
                p.key[p.key.size() - l.size() - 1] == '.') {
                hint = "; did you mean '" + l + "." + p.field + "'? (a path names the layer, without the hw config's "
                       "`layers:` map around it)";
                break;
            }
        if (hint.empty()) {
            const std::string near = nearest_name(p.key, *layers);
            if (!near.empty()) hint = "; did you mean '" + near + "." + p.field + "'?";
        }
        throw InputError(where(path) + ": no MVAU layer '" + p.key + "' in the model (layers: " + list +
                         "...; or `default`, `*`, `<prefix>.*`)" + hint);
    }
}

void apply(graph::HwSpec& hw, const std::string& path, const std::string& value) {
    apply_parsed(hw, parse_path(path), path, value);
}

void apply(graph::HwSpec& hw, const std::string& path, const std::string& value,
           const std::vector<std::string>& layers) {
    if (!is_wildcard(path)) return apply(hw, path, value);
    for (const auto& p : expand_path(path, layers)) apply_parsed(hw, parse_path(p), path, value);  // errors name `path`
}

namespace {

bool all_digits(const std::string& s) {
    return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
}

// "4..64:x2" -> 4, 8, 16, 32, 64; `item` is not a range (a plain value) -> {item}.
std::vector<std::string> expand_range(const std::string& spec, const std::string& item) {
    const auto dots = item.find("..");
    // Only what starts with a digit: a value such as a path "../x.yaml" is not a range.
    if (dots == std::string::npos || !std::isdigit((unsigned char)item[0])) return {item};
    const auto colon = item.find(':', dots);
    const std::string lo = item.substr(0, dots);
    const std::string hi = item.substr(dots + 2, colon == std::string::npos ? std::string::npos : colon - dots - 2);
    std::string step = colon == std::string::npos ? "1" : item.substr(colon + 1);
    const bool times = !step.empty() && step[0] == 'x';
    if (!step.empty() && (step[0] == 'x' || step[0] == '+')) step.erase(0, 1);
    const std::string where = "--set '" + spec + "'";
    const std::string expected = "A..B, A..B:S (every S-th) or A..B:xF (times F), with integers 0 <= A <= B";
    if (!all_digits(lo) || !all_digits(hi) || !all_digits(step)) throw_bad_value(where, item, expected);
    const long long a = std::stoll(lo), b = std::stoll(hi), s = std::stoll(step);
    if (a > b) throw_bad_value(where, item, expected + " (here A > B)");
    if (times ? (s < 2 || a < 1) : s < 1)
        throw_bad_value(where, item, times ? "a factor F >= 2 and A >= 1 in A..B:xF" : "a step S >= 1 in A..B:S");
    constexpr std::size_t kMaxValues = 10000;  // a typo (1..1000000) should not start a year-long sweep
    std::vector<std::string> out;
    for (long long v = a; v <= b; v = times ? v * s : v + s) {
        if (out.size() == kMaxValues) throw_bad_value(where, item, "a range of at most 10000 values");
        out.push_back(std::to_string(v));
    }
    return out;
}

}  // namespace

Axis parse_set(const std::string& spec) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos)
        throw InputError("--set '" + spec + "': expected PATH=V1,V2,... (e.g. embed.pe=1,2,4)");
    Axis a;
    a.path = trim(spec.substr(0, eq));
    if (a.path.empty()) throw InputError("--set '" + spec + "': empty path; expected PATH=V1,V2,...");
    const std::string values = spec.substr(eq + 1);
    std::size_t start = 0;
    while (true) {
        const auto comma = values.find(',', start);
        const std::string v = trim(values.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (v.empty()) throw InputError("--set '" + spec + "': an empty value; expected PATH=V1,V2,...");
        for (auto& e : expand_range(spec, v)) a.values.push_back(std::move(e));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    parse_path(a.path);
    return a;
}

std::size_t ParameterSpace::size() const {
    std::size_t n = points.empty() ? 1 : points.size();
    for (const auto& a : axes) n *= a.values.size();
    return n;
}

std::vector<std::string> ParameterSpace::values(std::size_t index) const {
    std::size_t per_point = 1;
    for (const auto& a : axes) per_point *= a.values.size();
    std::vector<std::string> out(columns.size());
    const std::size_t point_columns = columns.size() - axes.size();
    if (!points.empty()) {
        const auto& p = points.at(index / per_point);
        std::copy(p.begin(), p.begin() + (std::ptrdiff_t)point_columns, out.begin());
    }
    std::size_t rest = index % per_point;
    for (std::size_t j = axes.size(); j-- > 0;) {
        const std::size_t n = axes[j].values.size();
        out[point_columns + j] = axes[j].values[rest % n];
        rest /= n;
    }
    return out;
}

void ParameterSpace::apply_to(graph::HwSpec& hw, std::size_t index, const std::vector<std::string>& layers) const {
    const auto v = values(index);
    for (int group = 0; group < 3; ++group)
        for (std::size_t c = 0; c < columns.size(); ++c)
            if (!v[c].empty() && specificity(columns[c]) == group) apply(hw, columns[c], v[c], layers);
}

void ParameterSpace::add_axis(Axis axis) {
    parse_path(axis.path);
    if (axis.values.empty()) throw InputError(where(axis.path) + ": no values");
    if (std::find(columns.begin(), columns.end(), axis.path) != columns.end())
        throw InputError(where(axis.path) + ": given twice (each path once, in --set or the grid file)");
    columns.push_back(axis.path);
    axes.push_back(std::move(axis));
}

void ParameterSpace::validate(const graph::HwSpec& hw, const std::vector<std::string>& layers) const {
    const std::size_t point_columns = columns.size() - axes.size();
    for (std::size_t c = 0; c < columns.size(); ++c) {
        validate_path(columns[c], &layers);
        std::set<std::string> seen;
        if (c < point_columns)
            for (const auto& p : points) {
                if (!p[c].empty()) seen.insert(p[c]);
            }
        else
            seen.insert(axes[c - point_columns].values.begin(), axes[c - point_columns].values.end());
        for (const auto& v : seen) {
            graph::HwSpec copy = hw;
            apply(copy, columns[c], v, layers);
        }
    }
}

ParameterSpace load_grid(const std::string& path) {
    io::ConfigNode root = io::ConfigNode::load(path);
    ParameterSpace s;
    auto rethrow = [&](const io::ConfigNode& n, const std::string& key, const InputError& e) {
        throw InputError(n.where(key) + ": " + e.what());
    };
    if (auto pts = root.optional_child("points")) {
        std::vector<std::vector<std::pair<std::string, std::string>>> rows;
        for (auto& item : pts->items()) {
            std::vector<std::pair<std::string, std::string>> row;
            for (const auto& k : item.keys()) {
                try {
                    parse_path(k);
                } catch (const InputError& e) {
                    rethrow(item, k, e);
                }
                const std::string v = item.text(k);
                if (trim(v).empty()) item.fail(k, v, "a value");
                row.emplace_back(k, trim(v));
                if (std::find(s.columns.begin(), s.columns.end(), k) == s.columns.end()) s.columns.push_back(k);
            }
            item.reject_unknown_keys();
            if (row.empty()) throw InputError(item.where() + ": a point sets no parameter");
            rows.push_back(std::move(row));
        }
        if (rows.empty()) throw InputError(pts->where() + ": an empty list of points");
        for (const auto& row : rows) {
            std::vector<std::string> v(s.columns.size());
            for (const auto& [k, val] : row)
                v[std::find(s.columns.begin(), s.columns.end(), k) - s.columns.begin()] = val;
            s.points.push_back(std::move(v));
        }
    }
    if (auto set = root.optional_child("set")) {
        for (const auto& k : set->keys()) {
            Axis a;
            a.path = k;
            auto c = set->child(k);
            std::vector<io::ConfigNode> items;
            bool list = true;
            try {
                items = c.items();
            } catch (const InputError&) {
                list = false;
            }
            if (list) {
                for (const auto& it : items) {
                    const std::string v = trim(it.scalar_text());
                    if (v.empty()) throw InputError(it.where() + ": an empty value");
                    a.values.push_back(v);
                }
                if (a.values.empty()) throw InputError(c.where() + ": an empty list of values");
            } else {
                const std::string v = trim(set->text(k));
                if (v.empty()) set->fail(k, v, "a value or a list of values");
                a.values.push_back(v);
            }
            try {
                s.add_axis(std::move(a));
            } catch (const InputError& e) {
                rethrow(*set, k, e);
            }
        }
        set->reject_unknown_keys();
    }
    root.reject_unknown_keys();
    if (s.columns.empty()) throw InputError(path + ": a grid needs `set:` and/or `points:` (docs/sweep.md)");
    return s;
}

ParameterSpace make_space(const std::string& grid_file, const std::vector<std::string>& set_specs) {
    ParameterSpace s = grid_file.empty() ? ParameterSpace{} : load_grid(grid_file);
    for (const auto& spec : set_specs) s.add_axis(parse_set(spec));
    return s;
}

}  // namespace hls4pc::dse
