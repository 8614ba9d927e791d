// FINN's post_synth_resources.json reader (utilization_report.hpp).
//
// Layout, from Xilinx/finn (src/finn/builder/build_dataflow_steps.py, step_synthesize_bitfile:
// `json.dump(model.analysis(post_synth_res), f, indent=2)`; the dict is built by
// src/finn/analysis/fpgadataflow/post_synth_res.py from the XML form of Vivado's hierarchical
// utilisation report): one object a key — "(top)" for the whole design (the row whose
// Module is "(top)"), then one per HLS/RTL node that has a row named after it
// ("MVAU_hls_0", "Thresholding_rtl_1", "StreamingFIFO_rtl_3"; older FINN:
// "StreamingFCLayer_Batch_0", "MatrixVectorActivation_0") — mapping the resource names to
// int counts: "LUT" (Total LUTs), "SRL", "FF", "BRAM_36K", "BRAM_18K", "URAM" (parts that
// have it) and "DSP" ("DSP Blocks"; FINN before 2024 wrote "DSP48"). Keys come from the
// table's headers, so a report lacking a column lacks the key.
#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/utilization_report.hpp"
#include "util/error.hpp"
#include "util/file_stamp.hpp"

namespace hls4pc::io {

namespace {

constexpr std::size_t kMaxJsonBytes = 16u << 20;

// The line of every key of the top object ("node") and of its objects ("node\nkey"), for
// error messages: nlohmann keeps no positions of values. Runs on text nlohmann accepted.
std::map<std::string, int> key_lines(const std::string& text) {
    std::map<std::string, int> lines;
    int line = 1, depth = 0;
    std::string node;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') ++line;
        else if (c == '{' || c == '[') ++depth;
        else if (c == '}' || c == ']') --depth;
        else if (c == '"') {
            std::string s;
            std::size_t j = i + 1;
            for (; j < text.size() && text[j] != '"'; ++j) {
                if (text[j] == '\\' && j + 1 < text.size()) ++j;
                s += text[j];
            }
            i = j;
            std::size_t k = j + 1;
            while (k < text.size() && (text[k] == ' ' || text[k] == '\t' || text[k] == '\r' || text[k] == '\n')) ++k;
            if (k >= text.size() || text[k] != ':') continue;
            if (depth == 1) {
                node = s;
                lines.emplace(node, line);
            } else if (depth == 2) {
                lines.emplace(node + "\n" + s, line);
            }
        }
    }
    return lines;
}

}  // namespace

static FinnResourceReport read_finn_post_synth_once(const std::string& path);

FinnResourceReport read_finn_post_synth(const std::string& path) {
    return read_unchanged(path, "report", [&] { return read_finn_post_synth_once(path); });
}

static FinnResourceReport read_finn_post_synth_once(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot be read");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    if (text.size() > kMaxJsonBytes)
        throw InputError(path + ": " + std::to_string(text.size()) + " bytes, more than a post_synth_resources.json "
                         "can be (at most " + std::to_string(kMaxJsonBytes) + ")");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(path + ": not JSON (" + e.what() + ")");
    }
    if (!j.is_object())
        throw InputError(path + ": expected a JSON object of FINN node names (as post_synth_resources.json), got " +
                         std::string(j.type_name()));
    const auto lines = key_lines(text);
    auto line_of = [&](const std::string& key) {
        auto it = lines.find(key);
        return it == lines.end() ? 0 : it->second;
    };
    FinnResourceReport r;
    r.file = path;
    for (const auto& item : j.items()) {
        // Named copies, not a structured binding: the lambda below captures them (C++17).
        const std::string name = item.key();
        const nlohmann::json& v = item.value();
        const int nl = line_of(name);
        const std::string where = path + ":" + std::to_string(nl) + ": node '" + name + "'";
        if (!v.is_object())
            throw InputError(where + ": expected an object of resource counts (LUT, FF, BRAM_36K, BRAM_18K, ...), got " +
                             std::string(v.type_name()));
        FinnNodeResources n;
        n.name = name;
        n.line = nl;
        auto count = [&](const char* key) -> std::optional<double> {
            if (!v.contains(key)) return std::nullopt;
            const auto& x = v.at(key);
            const std::string at = path + ":" + std::to_string(line_of(name + "\n" + key)) + ": node '" + name +
                                   "', key '" + key + "'";
            if (!x.is_number_integer() && !(x.is_number_float() && x.get<double>() == (double)(long long)x.get<double>()))
                throw_bad_value(at, x.dump(), "a non-negative whole count of primitives");
            const double d = x.get<double>();
            if (d < 0 || d > 1e15) throw_bad_value(at, x.dump(), "a non-negative whole count of primitives");
            return d;
        };
        auto need = [&](const char* key) {
            const auto c = count(key);
            if (!c)
                throw InputError(where + ": no '" + key + "' (expected LUT, FF, BRAM_36K and BRAM_18K, as FINN's "
                                 "post_synth_res writes them)");
            return *c;
        };
        n.lut = need("LUT");
        n.ff = need("FF");
        n.bram36 = need("BRAM_36K");
        n.bram18 = need("BRAM_18K");
        n.srl = count("SRL");
        n.uram = count("URAM");
        n.dsp = count("DSP");
        if (!n.dsp) n.dsp = count("DSP48");
        if (name == "(top)") r.top = n;
        else r.nodes.push_back(n);
    }
    std::stable_sort(r.nodes.begin(), r.nodes.end(),
                     [](const FinnNodeResources& a, const FinnNodeResources& b) { return a.line < b.line; });
    return r;
}

}  // namespace hls4pc::io
