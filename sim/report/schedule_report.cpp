#include "report/schedule_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "report/text_layout.hpp"

namespace hls4pc::report {

using nlohmann::json;

namespace {
std::string fmt_cycles(std::uint64_t c) {
    char b[32];
    if (c >= 10000000) std::snprintf(b, sizeof b, "%.1f M", (double)c / 1e6);
    else if (c >= 1000000) std::snprintf(b, sizeof b, "%.2f M", (double)c / 1e6);
    else {
        std::string s = std::to_string(c);
        for (int i = (int)s.size() - 3; i > 0; i -= 3) s.insert((std::size_t)i, ",");
        return s;
    }
    return b;
}
}  // namespace

json loops_json(const timing::LoopSchedule& s) {
    json a = json::array();
    for (const auto& t : s.loops)
        a.push_back({{"name", t.name},
                     {"hls_name", t.hls_name},
                     {"level", t.level},
                     {"trip_count", t.trip_count},
                     {"entries", t.entries},
                     {"pipelined", t.pipelined},
                     {"pipelined_reason", t.pipelined_reason},
                     {"ii", t.ii},
                     {"ii_reason", t.ii_reason},
                     {"iteration_latency", t.iteration_latency},
                     {"cycles", t.cycles},
                     {"cycles_ideal", t.cycles_ideal},
                     {"from_report", t.from_report}});
    return a;
}

std::string schedule_cause(const timing::StageEstimate& s) {
    if (s.schedule == graph::ScheduleSource::Ideal) return "ideal schedule";
    // The innermost loops carry the cycles: the one with the largest excess over its ideal.
    const timing::LoopTiming* worst = nullptr;
    std::int64_t most = 0;
    for (std::size_t i = 0; i < s.loops.loops.size(); ++i) {
        const auto& t = s.loops.loops[i];
        const bool leaf = i + 1 == s.loops.loops.size() || s.loops.loops[i + 1].level <= t.level;
        if (!leaf) continue;
        const std::int64_t excess = (std::int64_t)t.cycles - (std::int64_t)t.cycles_ideal;
        if (excess > most) most = excess, worst = &t;
    }
    if (!worst) return "no loop above its ideal";
    const auto& t = *worst;
    std::string o = "`" + t.name + "` (" + t.hls_name + ")";
    if (t.from_report) return o + ": " + fmt_cycles(t.cycles) + " cycles in the report vs " + fmt_cycles(t.cycles_ideal) + " ideal";
    if (!t.pipelined) {
        o += " not pipelined (" + t.pipelined_reason + "), " + std::to_string(t.iteration_latency) + "-cycle iterations";
        o += "; PIPELINE II=1 would reach II " + std::to_string(t.pipeline_ii);
        if (!t.port_bound.empty())
            o += " (" + t.port_bound + "), II " + std::to_string(t.unbanked_ii) + " with " +
                 (t.port_remedy.empty() ? std::string("that array partitioned cyclic") : t.port_remedy);
    } else if (t.ii > 1) {
        o += " at II " + std::to_string(t.ii) + " (" + t.ii_reason + ")";
        if (!t.port_bound.empty())
            o += "; " + (t.port_remedy.empty() ? std::string("partitioning that array") : t.port_remedy) + " gives II " +
                 std::to_string(t.unbanked_ii);
    } else {
        o += ": pipeline depth and loop entry/exit over its trips";
    }
    return o;
}

void print_schedule_causes(std::ostream& o, const timing::Estimate& e, std::size_t top) {
    std::vector<const timing::StageEstimate*> v;
    for (const auto& s : e.stages)
        if (s.cycles_ideal && s.cycles_per_frame > s.cycles_ideal) v.push_back(&s);
    std::stable_sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->ratio() > b->ratio(); });
    if (v.empty()) return;
    o << "\nlargest gaps to the ideal schedule:\n";
    for (std::size_t i = 0; i < v.size() && i < top; ++i) {
        char r[32];
        std::snprintf(r, sizeof r, "%.1fx", v[i]->ratio());
        o << wrap(fmt_cycles(v[i]->cycles_per_frame) + " cycles " + graph::schedule_name(v[i]->schedule) + " vs " +
                      fmt_cycles(v[i]->cycles_ideal) + " ideal (" + r + "): " + schedule_cause(*v[i]),
                  "  " + v[i]->name + ": ", "      ");
    }
}

std::string schedule_summary(const timing::Estimate& e, const graph::Graph& g) {
    std::map<std::string, int> n;
    for (std::size_t i = 0; i < e.stages.size(); ++i) {
        std::string k = graph::schedule_name(e.stages[i].schedule);
        if (e.stages[i].schedule == graph::ScheduleSource::AsWritten)
            k += std::string(" (") + graph::tool_title(g.stages[i].latency.tool) + ")";
        ++n[k];
    }
    if (n.size() == 1) return n.begin()->first;
    std::string s = "mixed:";
    for (const auto& [k, c] : n) s += " " + std::to_string(c) + " " + k + ",";
    s.pop_back();
    return s;
}

}  // namespace hls4pc::report
