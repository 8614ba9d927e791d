#include "graph/schedule.hpp"

#include <cmath>
#include <stdexcept>

#include "io/yaml_config.hpp"
#include "util/error.hpp"

namespace hls4pc::graph {

const char* schedule_name(ScheduleSource s) {
    switch (s) {
        case ScheduleSource::Ideal: return "ideal";
        case ScheduleSource::AsWritten: return "as-written";
        case ScheduleSource::Report: return "report";
    }
    return "?";
}

const char* tool_name(HlsTool t) { return t == HlsTool::VivadoHls2019_2 ? "vivado-hls-2019.2" : "vitis-hls-2022.2"; }
const char* tool_title(HlsTool t) { return t == HlsTool::VivadoHls2019_2 ? "Vivado HLS 2019.2" : "Vitis HLS 2022.2"; }

std::optional<ScheduleSource> parse_schedule(const std::string& s) {
    for (auto v : {ScheduleSource::Ideal, ScheduleSource::AsWritten, ScheduleSource::Report})
        if (s == schedule_name(v)) return v;
    return std::nullopt;
}

std::optional<HlsTool> parse_tool(const std::string& s) {
    for (auto v : {HlsTool::VivadoHls2019_2, HlsTool::VitisHls2022_2})
        if (s == tool_name(v)) return v;
    return std::nullopt;
}

const ReportedLoop* ReportedSchedule::loop(const std::string& name) const {
    for (const auto& l : loops)
        if (l.name == name) return &l;
    return nullptr;
}

double OperatorLatency::ByWidth::at(int width) const {
    if (values.empty()) throw std::logic_error("operator table entry without values");
    auto it = values.lower_bound(width);
    return it == values.end() ? values.rbegin()->second : it->second;
}

double OperatorLatency::delay(const std::string& op, int width) const {
    auto it = delay_ns.find(op);
    if (it == delay_ns.end()) throw std::logic_error("operator table " + file + " has no delay_ns for '" + op + "'");
    return it->second.at(width);
}

std::uint64_t OperatorLatency::cycles(const std::string& op, int width) const {
    auto it = latency.find(op);
    if (it == latency.end()) throw std::logic_error("operator table " + file + " has no latency for '" + op + "'");
    return (std::uint64_t)std::llround(it->second.at(width));
}

const OperatorLatency::Tool& OperatorLatency::tool(HlsTool t) const {
    auto it = tools.find(tool_name(t));
    if (it == tools.end()) throw std::logic_error("operator table " + file + " has no entry for " + tool_name(t));
    return it->second;
}

double OperatorLatency::usable_ns(double clock_mhz, HlsTool t) const {
    const double period = 1000.0 / clock_mhz;
    const double u = tool(t).uncertainty_ns.value_or(uncertainty_ns);
    return period * (1.0 - u / period_ns);
}

namespace {

// A value given either for all widths (`latency: 1`) or by width (`{8: 1.5, 32: 2.6}`).
OperatorLatency::ByWidth read_by_width(io::ConfigNode& n, const std::string& key, double hi) {
    OperatorLatency::ByWidth b;
    if (auto m = n.optional_child(key); m && m->keys().size() > 0) {
        for (const auto& w : m->keys()) {
            int width = 0;
            try {
                std::size_t used = 0;
                width = std::stoi(w, &used);
                if (used != w.size() || width < 1 || width > 4096) throw std::invalid_argument(w);
            } catch (const std::exception&) {
                m->fail(w, w, "an operand width in bits (1..4096) as the key");
            }
            b.values[width] = m->number(w, 0, 0, hi);
        }
        m->reject_unknown_keys();
    }
    return b;
}

bool is_map(const io::ConfigNode& n, const std::string& key) {
    const std::string v = n.value_text(key);
    return !v.empty() && v.front() == '{';
}

}  // namespace

std::shared_ptr<const OperatorLatency> load_operator_latency(const std::string& path) {
    io::ConfigNode root = io::ConfigNode::load(path);
    auto t = std::make_shared<OperatorLatency>();
    t->file = path;
    t->device = root.text("device");
    {
        auto c = root.child("clock");
        t->period_ns = c.number("period_ns", 0, 0.1, 1000);
        if (t->period_ns <= 0) c.fail("period_ns", c.value_text("period_ns"), "a period in ns > 0");
        t->uncertainty_ns = c.number("uncertainty_ns", 0, 0, t->period_ns * 0.9);
        c.text("source");
        c.reject_unknown_keys();
    }
    static const char* delays[] = {"add", "compare", "select", "mux_level", "mul_lut"};
    static const char* latencies[] = {"mul_dsp", "urem", "udiv", "mem_read", "mem_write", "stream_read", "stream_write"};
    auto ops = root.child("operators");
    auto entry = [&](const std::string& name, bool need_delay, bool need_latency) {
        auto o = ops.child(name);
        if (o.text("source").empty()) o.fail("source", "", "where the value comes from");
        for (const char* key : {"delay_ns", "latency"}) {
            if (!o.has(key)) {
                o.text(key, "");
                continue;
            }
            OperatorLatency::ByWidth b;
            if (is_map(o, key)) b = read_by_width(o, key, key[0] == 'd' ? 100.0 : 1000.0);
            else b.values[1] = o.number(key, 0, 0, key[0] == 'd' ? 100.0 : 1000.0);
            if (b.values.empty()) o.fail(key, o.value_text(key), "a number or a map of width: number");
            (key[0] == 'd' ? t->delay_ns : t->latency)[name] = b;
        }
        if (need_delay && !t->delay_ns.count(name)) o.fail("delay_ns", "", "delay_ns (ns, by operand width)");
        if (need_latency && !t->latency.count(name)) o.fail("latency", "", "latency (cycles)");
        if (o.has("per_cycle")) o.integer("per_cycle", 1, 1);
        else o.text("per_cycle", "");
        o.reject_unknown_keys();
    };
    for (const char* d : delays) entry(d, true, false);
    for (const char* l : latencies) entry(l, false, true);
    ops.reject_unknown_keys();
    {
        auto m = root.child("memory");
        t->ports_per_bank = (int)m.integer("ports_per_bank", 1, 2);
        m.text("source");
        m.reject_unknown_keys();
    }
    {
        auto l = root.child("loops");
        t->loop_entry_exit = (std::uint64_t)l.integer("entry_exit", 0, 16);
        t->trip_one_vanishes = l.boolean("trip_one_vanishes", true);
        l.text("source");
        l.reject_unknown_keys();
    }
    {
        auto tl = root.child("tools");
        for (HlsTool tool : {HlsTool::VivadoHls2019_2, HlsTool::VitisHls2022_2}) {
            auto n = tl.child(tool_name(tool));
            OperatorLatency::Tool v;
            v.auto_pipeline_min_trip_count = (std::uint64_t)n.integer("auto_pipeline_min_trip_count", 0, 1 << 30);
            v.innermost_only = n.boolean("innermost_only", true);
            if (n.has("uncertainty_ns")) v.uncertainty_ns = n.number("uncertainty_ns", 0, 0, t->period_ns * 0.9);
            else n.text("uncertainty_ns", "");
            n.text("source");
            n.reject_unknown_keys();
            t->tools[tool_name(tool)] = v;
        }
        auto f = tl.child("flatten_perfect_nests");
        t->flatten_perfect_nests = f.boolean("value", true);
        f.text("source");
        f.reject_unknown_keys();
        tl.reject_unknown_keys();
    }
    root.reject_unknown_keys();
    return t;
}

std::string default_operator_latency_path() {
    return std::string(HLS4PC_SOURCE_DIR) + "/hw_config/operator_latency.yaml";
}

}  // namespace hls4pc::graph
