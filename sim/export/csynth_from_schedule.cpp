#include "export/csynth_from_schedule.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "export/hls_export.hpp"
#include "util/atomic_file.hpp"

namespace hls4pc::hls {

namespace {

using u64 = std::uint64_t;

u64 loop_entry_exit(const graph::LatencyParams& l) {
    if (l.ops) return l.ops->loop_entry_exit;
    static const auto bundled = graph::load_operator_latency(graph::default_operator_latency_path());
    return bundled->loop_entry_exit;
}

io::HlsLoopReport loop_of(const timing::LoopTiming& t, u64 lee) {
    io::HlsLoopReport r;
    r.name = t.hls_name;
    r.trip_count = {t.trip_count, t.trip_count};
    u64 lo = 0, hi = 0;
    bool first = true;
    for (u64 e : t.per_entry) {
        const u64 own = e > lee ? e - lee : 0;
        lo = first ? own : std::min(lo, own);
        hi = first ? own : std::max(hi, own);
        first = false;
    }
    r.latency = {lo, hi};
    if (t.pipelined) {
        r.pipeline_ii = t.ii;
        r.pipeline_depth = t.iteration_latency;
    } else {
        // A constant loop: its Latency over its trips (children included, as the tools'
        // IterationLatency). A varying loop is played as trips x IterationLatency: the largest
        // entry's cycles over the largest trip count (its own body and its constant children).
        r.iteration_latency = t.trip_count ? hi / t.trip_count : 0;
        if (t.per_entry.size() > 1 && t.trip_count && hi % t.trip_count != 0) r.iteration_latency = t.iteration_latency;
    }
    return r;
}

}  // namespace

std::string csynth_module_name(const std::string& stage_name) { return c_identifier(stage_name); }
std::string csynth_file_name(const std::string& stage_name) { return csynth_module_name(stage_name) + "_csynth.xml"; }

io::ReportLayout report_layout(graph::HlsTool tool) {
    return tool == graph::HlsTool::VitisHls2022_2 ? io::ReportLayout::VitisHls2022_2 : io::ReportLayout::VivadoHls2019_2;
}

io::HlsModuleReport csynth_from_stage(const graph::Graph& g, const timing::Estimate& e, std::size_t i,
                                      const std::string& part) {
    const graph::StageNode& node = g.stages.at(i);
    const timing::StageEstimate& s = e.stages.at(i);
    if (s.name != node.name) throw std::logic_error("csynth_from_stage: estimate and graph disagree on stage " + node.name);
    const bool vitis = node.latency.tool == graph::HlsTool::VitisHls2022_2;
    io::HlsModuleReport m;
    m.tool = vitis ? "Vitis HLS" : "Vivado HLS";
    m.version = vitis ? "2022.2" : "2019.2";
    m.module = csynth_module_name(node.name);
    m.part = part;
    m.target_clock_ns = 1000.0 / (g.clock_mhz > 0 ? g.clock_mhz : 100.0);
    m.latency = {s.cycles_per_frame, s.cycles_per_frame};
    m.interval = {s.cycles_per_frame, s.cycles_per_frame};
    const u64 lee = loop_entry_exit(node.latency);
    // Depth first rows -> a tree. `parents[level]` is where a loop of that level goes; a
    // vanished loop's children go where it would have gone.
    std::vector<std::vector<io::HlsLoopReport>*> parents{&m.loops};
    for (const auto& t : s.loops.loops) {
        const std::size_t level = (std::size_t)t.level;
        if (level >= parents.size()) throw std::logic_error("csynth_from_stage: loop " + t.name + " skips a level");
        parents.resize(level + 1);
        auto* into = parents[level];
        if (t.vanished) {
            parents.push_back(into);
            continue;
        }
        into->push_back(loop_of(t, lee));
        parents.push_back(&into->back().loops);
    }
    return m;
}

void write_csynth_reports(StagedDirectory& out, const graph::Graph& g, const timing::Estimate& e,
                          const std::string& part) {
    nlohmann::json manifest;
    manifest["schema"] = kCsynthSchema;
    manifest["model"] = g.model_name;
    manifest["hw"] = g.hw_name;
    manifest["clock_mhz"] = g.clock_mhz;
    manifest["reports"] = nlohmann::json::array();
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const io::HlsModuleReport m = csynth_from_stage(g, e, i, part);
        const std::string file = csynth_file_name(g.stages[i].name);
        const std::string xml = io::write_csynth_xml(m, report_layout(g.stages[i].latency.tool));
        write_file_atomically(out.path(file), [&](std::ostream& f) { f << xml; });
        manifest["reports"].push_back({{"stage", g.stages[i].name},
                                       {"module", m.module},
                                       {"file", file},
                                       {"tool", m.tool + " " + m.version},
                                       {"schedule", graph::schedule_name(e.stages[i].schedule)},
                                       {"cycles_per_frame", e.stages[i].cycles_per_frame}});
    }
    write_file_atomically(out.path(kCsynthManifest), [&](std::ostream& f) { f << manifest.dump(2) << "\n"; });
}

}  // namespace hls4pc::hls
