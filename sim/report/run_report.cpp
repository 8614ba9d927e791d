#include "report/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "report/accuracy_report.hpp"
#include "report/library_compat_report.hpp"
#include "report/schedule_report.hpp"
#include "report/text_layout.hpp"
#include "timing/latency_model.hpp"

namespace hls4pc::report {

using nlohmann::json;

namespace {

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

std::string pct(std::uint64_t part, std::uint64_t whole) {
    return whole ? fmt("%.1f%%", 100.0 * (double)part / (double)whole) : "-";
}

json counters_json(const std::map<std::string, std::uint64_t>& m) {
    json j = json::object();
    for (const auto& [k, v] : m) j[k] = v;
    return j;
}

struct Throughput {
    double cycles_per_frame = 0, latency = 0;
    std::string bottleneck;
    // One simulated frame has a latency but no interval between frames: cycles/frame (and all
    // that follows from it) is then the estimate's.
    bool from_estimate = false;
};

Throughput throughput_of(const RunSummary& s) {
    Throughput t;
    if (s.sim) {
        t.from_estimate = s.sim->frames.size() < 2;
        t.cycles_per_frame = t.from_estimate ? (double)s.estimate.cycles_per_frame : s.sim->cycles_per_frame();
        t.latency = s.sim->frames.empty() ? 0 : (double)(s.sim->frames[0].last_out - s.sim->frames[0].first_in);
        std::uint64_t best = 0;
        for (const auto& st : s.sim->stages)
            if (st.busy >= best) {
                best = st.busy;
                t.bottleneck = st.name;
            }
    } else {
        t.cycles_per_frame = (double)s.estimate.cycles_per_frame;
        t.latency = (double)s.estimate.latency_cycles;
        t.bottleneck = s.estimate.bottleneck;
    }
    return t;
}

std::int64_t predicted_of(const RunSummary& s, std::size_t f) {
    return s.sim ? s.sim->frames[f].predicted : (*s.functional)[f].predicted;
}
std::size_t frame_count(const RunSummary& s) { return s.sim ? s.sim->frames.size() : s.functional ? s.functional->size() : 0; }

std::string endpoint_name(const graph::Graph& g, int stage, const char* io) {
    return stage >= 0 ? g.stages[(std::size_t)stage].name : io;
}

// Who writes and who reads a FIFO: the graph's edges, so that a reader of the JSON (and the
// HTML report) can draw the dataflow graph without parsing "<producer>-><consumer>".
void add_endpoints(json& fj, const graph::Graph& g, const graph::Channel& c) {
    fj["producer"] = endpoint_name(g, c.producer, "source");
    fj["producer_port"] = c.producer_port;
    fj["consumer"] = endpoint_name(g, c.consumer, "sink");
    fj["consumer_port"] = c.consumer_port;
}

// The graph's FIFOs as the estimate sizes them (no simulation): estimate and functional runs.
json estimate_fifos_json(const timing::Estimate& e, const graph::Graph& g) {
    json a = json::array();
    for (std::size_t i = 0; i < g.channels.size(); ++i) {
        json fj = {{"name", g.channels[i].name},
                   {"width_bits", g.channels[i].width_bits()},
                   {"words_per_token", g.channels[i].words_per_token},
                   {"depth", i < e.fifo_depths.size() ? e.fifo_depths[i] : 0},
                   {"depth_auto", !g.channels[i].depth.has_value()},
                   {"occupancy_one_frame", i < e.fifo_occupancy.size() ? e.fifo_occupancy[i] : 0}};
        add_endpoints(fj, g, g.channels[i]);
        a.push_back(fj);
    }
    return a;
}

}  // namespace

std::string ii_text(const graph::LatencyParams& l) { return l.ii_fold ? "fold" : std::to_string(l.ii); }
// The II in cycles: the configured one, or the stage's fold (its latency model's ideal II).
std::uint64_t ii_value(const graph::StageNode& n) { return timing::latency_model(n.kind()).ideal_ii(n); }

json estimate_json(const timing::Estimate& e, const graph::Graph& g) {
    json j;
    j["model"] = g.model_name;
    j["hw"] = g.hw_name;
    j["clock_mhz"] = g.clock_mhz;
    j["throughput"] = {{"cycles_per_frame", e.cycles_per_frame},
                       {"samples_per_second", e.samples_per_second()},
                       {"latency_cycles", e.latency_cycles},
                       {"bottleneck", e.bottleneck},
                       {"gops", e.gops()},
                       {"macs_per_frame", count_json(e.macs_per_frame)},
                       {"schedule", schedule_summary(e, g)},
                       {"cycles_per_frame_ideal", e.cycles_per_frame_ideal},
                       {"samples_per_second_ideal", e.samples_per_second_ideal()},
                       {"bottleneck_ideal", e.bottleneck_ideal}};
    j["stages"] = json::array();
    for (std::size_t i = 0; i < e.stages.size(); ++i) {
        const auto& s = e.stages[i];
        j["stages"].push_back({{"name", s.name},
                               {"kind", s.kind},
                               {"cycles_per_frame", s.cycles_per_frame},
                               {"ii", ii_value(g.stages[i])},
                               {"ii_fold", g.stages[i].latency.ii_fold},
                               {"pipeline_depth", g.stages[i].latency.depth},
                               {"first_out_cycle", s.first_out},
                               {"last_out_cycle", s.last_out},
                               {"macs_per_frame", count_json(s.macs_per_frame)},
                               {"schedule", graph::schedule_name(s.schedule)},
                               {"hls_tool", graph::tool_name(g.stages[i].latency.tool)},
                               {"cycles_ideal", s.cycles_ideal},
                               {"loops", loops_json(s.loops)},
                               {"notes", s.notes}});
    }
    j["fifos"] = estimate_fifos_json(e, g);
    j["library_compat"] = library_compat_json(g, check::library_compatibility(g));
    return j;
}

namespace {
// The hw config's published figure `key` (the paper preset's) as the paper gives it: 990, 648.
std::string published_text(const graph::Graph& g, const char* key) {
    const auto it = g.published.find(key);
    if (it == g.published.end()) return "";
    return it->second == std::floor(it->second) ? fmt("%.0f", it->second) : rate_text(it->second);
}
}  // namespace

void print_estimate(std::ostream& o, const timing::Estimate& e, const graph::Graph& g) {
    o << "model " << g.model_name << " on " << g.hw_name << " at " << g.clock_mhz << " MHz (estimate, no simulation)\n";
    o << "  schedule      " << schedule_summary(e, g) << "\n";
    o << "  cycles/frame  " << e.cycles_per_frame << "   (bottleneck " << e.bottleneck << "; ideal "
      << e.cycles_per_frame_ideal << ", " << e.bottleneck_ideal << ")\n";
    const std::string paper_sps = published_text(g, "samples_per_second"), paper_gops = published_text(g, "gops");
    o << "  samples/s     " << rate_text(e.samples_per_second()) << "   (ideal " << rate_text(e.samples_per_second_ideal())
      << ")" << (paper_sps.empty() ? "" : "   paper: " + paper_sps) << "\n";
    o << "  latency       " << e.latency_cycles << " cycles (" << fmt("%.3f", e.latency_cycles / g.clock_mhz / 1e3)
      << " ms)\n";
    o << "  GOPS          " << rate_text(e.gops()) << "   (" << fmt("%.2f", e.macs_per_frame / 1e6)
      << " M MAC/frame, one op a MAC)" << (paper_gops.empty() ? "" : "   paper: " + paper_gops) << "\n";
    if (!paper_sps.empty() || !paper_gops.empty())
        o << wrap("paper: the figures the HLS4PC paper published, from the hw config's `published` block; "
                  "compared against, never fitted into the models (docs/paper-comparison.md)",
                  "  ", "  ");
    o << "\n";
    o << std::left << std::setw(24) << "stage" << std::setw(13) << "kind" << std::setw(11) << "schedule" << std::right
      << std::setw(12) << "cycles/frame" << std::setw(12) << "ideal" << std::setw(8) << "x ideal" << std::setw(8)
      << "load" << "\n";
    for (std::size_t i = 0; i < e.stages.size(); ++i) {
        const auto& s = e.stages[i];
        o << std::left << std::setw(24) << s.name << std::setw(13) << s.kind << std::setw(11)
          << graph::schedule_name(s.schedule) << std::right << std::setw(12) << s.cycles_per_frame << std::setw(12)
          << s.cycles_ideal << std::setw(8) << fmt("%.2f", s.ratio()) << std::setw(8)
          << pct(s.cycles_per_frame, e.cycles_per_frame) << "\n";
    }
    print_schedule_causes(o, e);
    for (const auto& s : e.stages)
        for (const auto& n : s.notes) o << wrap(n, "note: " + s.name + ": ", "      ");
}

json run_report_json(const RunSummary& s) {
    const graph::Graph& g = *s.graph;
    const Throughput t = throughput_of(s);
    const double sps = t.cycles_per_frame > 0 ? g.clock_mhz * 1e6 / t.cycles_per_frame : 0;
    json j;
    j["schema"] = "hls4pc-sim/run/1";
    j["mode"] = s.mode;
    j["model"] = g.model_name;
    j["hw"] = g.hw_name;
    j["weights"] = g.weights_source;
    j["data"] = s.data_source;
    j["clock_mhz"] = g.clock_mhz;
    j["wall_seconds"] = s.wall_seconds;
    j["throughput"] = {{"source", s.sim && !t.from_estimate ? "systemc" : "estimate"},
                       {"cycles_per_frame", count_json(t.cycles_per_frame)},
                       {"samples_per_second", sps},
                       {"latency_cycles", count_json(t.latency)},
                       {"bottleneck", t.bottleneck},
                       {"gops", g.macs_per_frame() * sps / 1e9},
                       {"macs_per_frame", count_json(g.macs_per_frame())},
                       {"estimate_cycles_per_frame", s.estimate.cycles_per_frame},
                       {"frames_simulated", s.sim ? s.sim->frames.size() : 0},
                       {"schedule", schedule_summary(s.estimate, g)},
                       {"cycles_per_frame_ideal", s.estimate.cycles_per_frame_ideal},
                       {"samples_per_second_ideal", s.estimate.samples_per_second_ideal()}};
    if (s.sim && t.from_estimate)
        j["throughput"]["note"] = "one frame simulated: it gives the latency, not a steady state; cycles_per_frame "
                                  "is the estimate's (simulate --frames 2 or more to measure it)";
    j["frames"] = json::array();
    std::size_t correct = 0;
    for (std::size_t f = 0; f < frame_count(s); ++f) {
        json fr = {{"index", f}, {"predicted", predicted_of(s, f)}};
        if (f < s.labels.size()) {
            fr["label"] = s.labels[f];
            correct += s.labels[f] == predicted_of(s, f);
        }
        if (s.sim) {
            const auto& ft = s.sim->frames[f];
            fr["first_in_cycle"] = ft.first_in;
            fr["last_out_cycle"] = ft.last_out;
            fr["latency_cycles"] = ft.last_out - ft.first_in;
            fr["overflows"] = ft.overflows;
            fr["knn_inf_hazards"] = ft.hazards;
            fr["scores"] = ft.scores;
        } else {
            std::uint64_t ov = 0, hz = 0;
            for (const auto& c : (*s.functional)[f].counters) {
                ov += c.total_overflows();
                for (const auto& [k, v] : c.hazards) hz += v;
            }
            fr["overflows"] = ov;
            fr["knn_inf_hazards"] = hz;
            fr["scores"] = (*s.functional)[f].scores;
        }
        j["frames"].push_back(fr);
    }
    if (s.evaluation) {
        j["accuracy"] = accuracy_json(*s.evaluation, s.accuracy_context);
        j["layers"] = layer_errors_json(*s.evaluation);
    } else if (!s.labels.empty()) {
        j["accuracy"] = {{"correct", correct}, {"samples", std::min(s.labels.size(), frame_count(s))}};
    }

    // Overflows and hazards per stage, all frames.
    std::vector<functional::StageCounters> per_stage(g.stages.size());
    if (s.sim)
        for (std::size_t i = 0; i < g.stages.size(); ++i) per_stage[i] = s.sim->stages[i].counters;
    else if (s.functional)
        for (const auto& fr : *s.functional)
            for (std::size_t i = 0; i < g.stages.size(); ++i) per_stage[i].add(fr.counters[i]);
    std::uint64_t total_ov = 0, total_hz = 0;
    json ov_stages = json::object();
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        total_ov += per_stage[i].total_overflows();
        for (const auto& [k, v] : per_stage[i].hazards) total_hz += v;
        if (per_stage[i].total_overflows()) ov_stages[g.stages[i].name] = counters_json(per_stage[i].overflows);
    }
    j["overflows"] = {{"total", total_ov}, {"stages", ov_stages}};
    j["knn_inf_hazards"] = total_hz;

    j["stages"] = json::array();
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const auto& node = g.stages[i];
        json st = {{"name", node.name},
                   {"kind", node.kind()},
                   {"ii", ii_value(node)},
                   {"ii_fold", node.latency.ii_fold},
                   {"pipeline_depth", node.latency.depth},
                   {"schedule_cycles_per_frame", s.estimate.stages[i].cycles_per_frame},
                   {"schedule", graph::schedule_name(s.estimate.stages[i].schedule)},
                   {"hls_tool", graph::tool_name(node.latency.tool)},
                   {"cycles_ideal", s.estimate.stages[i].cycles_ideal},
                   {"loops", loops_json(s.estimate.stages[i].loops)},
                   {"overflows", counters_json(per_stage[i].overflows)},
                   {"hazards", counters_json(per_stage[i].hazards)},
                   {"notes", s.estimate.stages[i].notes}};
        if (const auto* mv = std::get_if<kernels::MvauConfig>(&node.config)) {
            st["pe"] = mv->pe;
            st["simd"] = mv->simd;
            st["macs_per_frame"] = count_json(node.macs_per_frame);
        }
        if (s.sim) {
            const auto& ss = s.sim->stages[i];
            for (const auto& stat : systemc::stage_statistics()) st[stat.key] = ss.*stat.member;
            st["frames"] = json::array();
            for (const auto& span : ss.frames) st["frames"].push_back({{"start", span.start}, {"end", span.end}});
        }
        j["stages"].push_back(st);
    }
    j["fifos"] = s.sim ? json::array() : estimate_fifos_json(s.estimate, g);
    if (s.sim)
        for (std::size_t i = 0; i < s.sim->fifos.size(); ++i) {
            const auto& f = s.sim->fifos[i];
            json fj = {{"name", f.name},
                       {"width_bits", f.width_bits},
                       {"words_per_token", f.words_per_token},
                       {"depth_auto", f.depth_auto}};
            for (const auto& stat : systemc::fifo_statistics()) fj[stat.key] = f.*stat.member;
            fj["min_depth"] = f.min_depth >= 0 ? json(f.min_depth) : json(nullptr);
            add_endpoints(fj, g, g.channels[i]);
            fj["occupancy"] = {{"bin_cycles", f.occupancy.bin_cycles}, {"max_words", f.occupancy.max_words}};
            j["fifos"].push_back(fj);
        }
    j["fifo_sizing"] = s.fifo_sizing;
    j["library_compat"] = library_compat_json(g, check::library_compatibility(g));
    return j;
}

namespace {

// A count of cycles: whole as it is; a mean over frame intervals to 0.1.
std::string cycles_text(double v) { return v == std::floor(v) ? fmt("%.0f", v) : fmt("%.1f", v); }

// "17 guitar": the class index and, when the data names classes, its name ("-": a class of
// the model the data does not name).
std::string class_text(const RunSummary& s, std::int64_t c) {
    std::string t = std::to_string(c);
    if (s.class_names.empty()) return t;
    const bool named = c >= 0 && (std::size_t)c < s.class_names.size() && !s.class_names[(std::size_t)c].empty();
    t += " " + (named ? s.class_names[(std::size_t)c] : std::string("-"));
    return t.size() > 20 ? t.substr(0, 20) : t;
}

void print_frames(std::ostream& o, const RunSummary& s) {
    constexpr std::size_t kShown = 20;
    const std::size_t n = frame_count(s);
    std::size_t correct = 0, labelled = std::min(n, s.labels.size());
    // Misclassified frames first (they are what a reader looks for), each group in index order.
    std::vector<std::size_t> order, right;
    for (std::size_t f = 0; f < n; ++f) {
        const bool ok = f < s.labels.size() && s.labels[f] == predicted_of(s, f);
        correct += ok;
        (f < s.labels.size() && !ok ? order : right).push_back(f);
    }
    const std::size_t wrong = order.size();
    order.insert(order.end(), right.begin(), right.end());
    o << "frames";
    if (labelled) o << " (" << wrong << " misclassified" << (wrong ? ", listed first" : "") << ")";
    o << "\n";
    // Each row padded to its columns, then trimmed: a functional run has no cycles column.
    auto row = [&](const std::string& frame, const std::string& predicted, const std::string& label,
                   const std::string& cycles) {
        std::ostringstream l;
        l << "  " << std::left << std::setw(7) << frame << std::setw(22) << predicted << std::setw(24) << label
          << std::right << std::setw(12) << cycles;
        std::string t = l.str();
        o << t.erase(t.find_last_not_of(' ') + 1) << "\n";
    };
    row("frame", "predicted", "label", s.sim ? "cycles" : "");
    for (std::size_t i = 0; i < n && i < kShown; ++i) {
        const std::size_t f = order[i];
        const bool known = f < s.labels.size();
        const bool miss = i < wrong;
        row(std::to_string(f), class_text(s, predicted_of(s, f)),
            known ? class_text(s, s.labels[f]) + (miss ? " x" : "") : "-",
            s.sim ? std::to_string(s.sim->frames[f].last_out - s.sim->frames[f].first_in) : "");
    }
    if (n > kShown) o << "  ... " << n - kShown << " more in the JSON report\n";
    if (labelled) o << "  accuracy " << correct << "/" << labelled << " (x: misclassified)\n";
    o << "\n";
}

void print_stage_table(std::ostream& o, const RunSummary& s) {
    const graph::Graph& g = *s.graph;
    const std::uint64_t total = s.sim->end_cycle;
    std::size_t name_w = 6, kind_w = 5;
    for (const auto& st : s.sim->stages)
        name_w = std::max(name_w, st.name.size() + 1), kind_w = std::max(kind_w, st.kind.size() + 1);
    // 66 columns of figures: the names get the rest of the 100.
    name_w = std::min(name_w, kTextWidth - 66 - kind_w);
    o << std::left << std::setw((int)name_w) << "stage" << std::setw((int)kind_w) << "kind" << std::right
      << std::setw(9) << "model/frm" << std::setw(9) << "ideal" << std::setw(7) << "busy" << std::setw(9)
      << "stall in" << std::setw(10) << "stall out" << std::setw(7) << "idle" << std::setw(5) << "II"
      << std::setw(10) << "overflows" << "\n";
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const auto& st = s.sim->stages[i];
        o << std::left << std::setw((int)name_w) << st.name.substr(0, name_w - 1) << std::setw((int)kind_w) << st.kind
          << std::right << std::setw(9) << st.schedule_cycles << std::setw(9) << s.estimate.stages[i].cycles_ideal
          << std::setw(7) << pct(st.busy, total) << std::setw(9) << pct(st.stall_in, total) << std::setw(10)
          << pct(st.stall_out, total) << std::setw(7) << pct(st.idle, total) << std::setw(5)
          << ii_text(g.stages[i].latency) << std::setw(10) << st.counters.total_overflows() << "\n";
    }
    o << wrap("model/frm: the stage's cycles a frame by its latency model; busy, stalls and idle: shares of the "
              "run's " + std::to_string(total) + " cycles.", "  ", "  ");
    std::size_t fifo_w = 6;
    for (const auto& f : s.sim->fifos) fifo_w = std::max(fifo_w, f.name.size() + 1);
    fifo_w = std::min<std::size_t>(fifo_w, kTextWidth - 35);
    o << "\n" << std::left << std::setw((int)fifo_w) << "fifo" << std::right << std::setw(7) << "bits" << std::setw(9)
      << "depth" << std::setw(9) << "max occ" << std::setw(10) << "min depth" << "\n";
    for (const auto& f : s.sim->fifos)
        o << std::left << std::setw((int)fifo_w) << f.name.substr(0, fifo_w - 1) << std::right << std::setw(7)
          << f.width_bits << std::setw(9) << (std::to_string(f.depth) + (f.depth_auto ? "*" : "")) << std::setw(9)
          << f.max_occupancy << std::setw(10) << (f.min_depth >= 0 ? std::to_string(f.min_depth) : "-") << "\n";
    o << wrap("depths in words; * = auto. " + s.fifo_sizing, "  ", "  ");
}

}  // namespace

void print_run_report(std::ostream& o, const RunSummary& s) {
    const graph::Graph& g = *s.graph;
    const Throughput t = throughput_of(s);
    const double sps = t.cycles_per_frame > 0 ? g.clock_mhz * 1e6 / t.cycles_per_frame : 0;
    o << "model " << g.model_name << " on " << g.hw_name << " at " << g.clock_mhz << " MHz, " << s.mode << " run\n";
    o << wrap(g.weights_source, "  weights: ", "           ") << wrap(s.data_source, "  data:    ", "           ")
      << "\n";
    if (s.evaluation) print_accuracy(o, *s.evaluation, s.accuracy_context);
    if (s.sim) {
        o << "throughput (SystemC, " << s.sim->frames.size()
          << (s.sim->frames.size() == 1 ? " frame)\n" : " frames back to back)\n");
    } else {
        o << "throughput (estimate: "
          << (s.no_systemc_reason.empty() ? std::string("--functional runs no timing") : s.no_systemc_reason) << ")\n";
    }
    o << "  schedule      " << schedule_summary(s.estimate, g) << "\n";
    const std::string ideal = std::to_string(s.estimate.cycles_per_frame_ideal);
    if (t.from_estimate)
        o << "  cycles/frame  " << cycles_text(t.cycles_per_frame) << "   (estimate: 1 frame gives only the latency; "
          << "ideal " << ideal << ")\n                (--frames >= 2 measures it)\n";
    else
        o << wrap(std::string(t.cycles_per_frame != std::floor(t.cycles_per_frame) ? "(a mean over frame intervals; "
                                                                                   : "(") +
                      "estimate " + std::to_string(s.estimate.cycles_per_frame) + "; bottleneck " + t.bottleneck +
                      "; ideal " + ideal + ")",
                  "  cycles/frame  " + cycles_text(t.cycles_per_frame) + "   ", "                ");
    o << "  samples/s     " << rate_text(sps) << "   (ideal " << rate_text(s.estimate.samples_per_second_ideal())
      << ")\n";
    o << "  latency       " << cycles_text(t.latency) << " cycles, first input word to last output word\n";
    o << "  GOPS          " << rate_text(g.macs_per_frame() * sps / 1e9) << "   ("
      << fmt("%.2f", g.macs_per_frame() / 1e6) << " M MAC/frame, one op a MAC as the paper counts)\n\n";

    print_frames(o, s);
    if (s.sim) print_stage_table(o, s);
    print_schedule_causes(o, s.estimate);
    std::uint64_t hz = 0;
    for (std::size_t i = 0; i < g.stages.size(); ++i)
        for (const auto& n2 : s.estimate.stages[i].notes) o << wrap(n2, "note: " + g.stages[i].name + ": ", "      ");
    if (s.sim)
        for (const auto& f : s.sim->frames) hz += f.hazards;
    else if (s.functional)
        for (const auto& fr : *s.functional)
            for (const auto& c : fr.counters)
                for (const auto& [k, v] : c.hazards) hz += v;
    if (hz)
        o << wrap(std::to_string(hz) + " kNN neighbour slots had no point nearer than INF (hardware hazard)",
                  "warning: ", "         ");
}

}  // namespace hls4pc::report
