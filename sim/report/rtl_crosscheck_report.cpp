#include "report/rtl_crosscheck_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "report/crosscheck_report.hpp"
#include "report/text_layout.hpp"

namespace hls4pc::report {

namespace {

// A frame's duration on a stream (first to last transfer, inclusive), measured over simulated.
std::optional<double> span_ratio(const check::RtlStreamFrameTiming& r) {
    if (!r.simulated || !r.complete) return std::nullopt;
    return (double)(r.last - r.first + 1) / (double)(r.simulated->last - r.simulated->first + 1);
}

std::string signed_count(double v, int decimals) {
    return (v >= 0 ? "+" : "-") + grouped(std::fabs(v), decimals);
}

// "+6.248%": `d` relative to `base`.
std::string signed_percent(double d, double base) {
    char pct[32];
    std::snprintf(pct, sizeof pct, "%+.3f%%", base > 0 ? 100.0 * d / base : 0.0);
    return pct;
}

// A mean of whole counts: no decimals when it is whole.
std::string mean_count(double v) { return grouped(v, v == std::floor(v) ? 0 : 1); }

}  // namespace

std::string rtl_stage_line(const check::RtlStageTiming& s) {
    std::string line = s.stage + ": ";
    if (s.measure.empty()) return line + "not measured: " + s.why_not;
    const bool whole = s.measured_min == s.measured_max;
    line += "measured " + grouped(s.measured, whole ? 0 : 1) + " cycles a frame";
    if (!whole) line += " (" + grouped((double)s.measured_min) + ".." + grouped((double)s.measured_max) + ")";
    if (!s.model) return line + ", no model figure in the dump's manifest";
    const double model = (double)*s.model, d = s.measured - model;
    line += ", model " + grouped(model) + (s.schedule.empty() ? "" : " (" + s.schedule + ")") + ", " +
            signed_count(d, whole ? 0 : 1);
    line += " (" + signed_percent(d, model);
    if (s.pixels) {
        char px[32];
        std::snprintf(px, sizeof px, "%+.3f", d / (double)s.pixels);
        line += std::string(", ") + px + " a pixel";
    }
    line += ")";
    if (s.input_idle > 0 || s.output_blocked > 0)
        line += "; waited " + mean_count(s.input_idle) + " cycles on its input, " + mean_count(s.output_blocked) +
                " on its output";
    return line;
}

void print_rtl_crosscheck(std::ostream& out, const check::RtlCrosscheck& c) {
    const auto& t = c.trace;
    const auto& m = c.bits.expected;
    out << "trace:    " << t.vcd << " (map " << t.map << ", clock " << t.clock << ", timescale "
        << (t.timescale.empty() ? "unstated" : t.timescale) << "): " << grouped((double)t.edges) << " rising edges";
    if (t.edges_in_reset) out << ", " << grouped((double)t.edges_in_reset) << " in reset";
    out << ", " << grouped(t.bytes / 1e6, 1) << " MB in " << grouped(t.seconds, 2) << " s\n";
    if (t.dumpoffs)
        out << "warning: the trace was off ($dumpoff) " << t.dumpoffs << (t.dumpoffs == 1 ? " time" : " times")
            << ": transactions then are not in it\n";
    if (t.edges_dumped_off)
        out << "warning: " << grouped((double)t.edges_dumped_off)
            << " rising edges fell where the trace was off ($dumpoff): their transactions are not seen\n";
    for (std::size_t i = 0; i < t.streams.size(); ++i) {
        const auto& s = t.streams[i];
        const auto& d = m.streams[s.stream];
        if (s.unknown_words)
            out << "X/Z: " << d.file << ": " << grouped((double)s.unknown_words)
                << " transactions carried x or z bits in " << s.tdata << " (the first at cycle "
                << s.first_unknown_cycle << "; compared as 0/1)\n";
        if (s.unknown_handshakes)
            out << "warning: " << d.file << ": " << grouped((double)s.unknown_handshakes)
                << " edges with TVALID or TREADY x/z (no transaction counted)\n";
        if (s.tlast_wrong)
            out << "TLAST: " << d.file << ": wrong on " << grouped((double)s.tlast_wrong)
                << " transactions (the first at word " << s.first_tlast_wrong_word
                << "); it must be 1 exactly on each frame's last word (" << d.words << " words a frame)\n";
        if (c.beyond[i])
            out << "note: " << d.file << ": " << grouped((double)c.beyond[i]) << " transactions after the dump's "
                << m.frames << " frames (not compared)\n";
    }
    print_dump_comparison(out, c.bits, false);

    out << "\ncycles: rising edges of " << t.clock << " from the first transaction of " << c.reference_stream;
    out << (c.simulated_reference ? "; the simulator's from its first token there (a token: a pixel, written with "
                                    "its last word)\n"
                                  : "; the dump has no simulated cycles (a functional run): the stages' model "
                                    "figures only\n");
    char line[200];
    std::snprintf(line, sizeof line, "%-5s %-36s %12s %12s %10s %9s %9s %12s %12s %7s\n", "frame", "stream", "first",
                  "last", "interval", "idle", "blocked", "sim first", "sim last", "ratio");
    out << line;
    // A human table: the dump's frames (at least 4); --json has every frame.
    const std::uint64_t shown = std::max<std::uint64_t>(m.frames, 4);
    std::uint64_t hidden = 0;
    for (const auto& r : c.streams) {
        if (r.frame >= shown) {
            ++hidden;
            continue;
        }
        const auto& d = m.streams[t.streams[r.trace_stream].stream];
        const std::string interval = r.interval ? grouped((double)*r.interval) : "-";
        const std::string sf = r.simulated ? grouped((double)r.simulated->first) : "-";
        const std::string sl = r.simulated ? grouped((double)r.simulated->last) : "-";
        const auto ratio = span_ratio(r);
        char ratio_text[32] = "-";
        if (ratio) std::snprintf(ratio_text, sizeof ratio_text, "%.3f", *ratio);
        std::snprintf(line, sizeof line, "%-5llu %-36s %12s %12s %10s %9s %9s %12s %12s %7s%s\n",
                      (unsigned long long)r.frame, d.file.c_str(), grouped((double)r.first).c_str(),
                      grouped((double)r.last).c_str(), interval.c_str(), grouped((double)r.idle).c_str(),
                      grouped((double)r.blocked).c_str(), sf.c_str(), sl.c_str(), ratio_text,
                      r.complete ? "" : "  (partial)");
        out << line;
    }
    if (hidden)
        out << "... and " << grouped((double)hidden) << " rows of frames from " << shown
            << " on (--json lists every frame)\n";
    out << "stages (measured: first input to last output transaction, inclusive; model: its latency model never "
           "stalled, the dump's schedule):\n";
    for (const auto& s : c.stages) out << wrap(rtl_stage_line(s), "  ", "    ");
    if (c.stages.empty())
        out << "  none: a stage is measured when the map names its input and output streams\n";
    if (c.end_to_end) {
        const auto& e = *c.end_to_end;
        std::string l = "end to end (" + e.from + " first to " + e.to + " last): measured " + grouped(e.measured, 0) +
                        " cycles a frame";
        if (e.simulated)
            l += ", simulated " + grouped(*e.simulated, 0) + " (the SystemC run's tokens" +
                 (e.simulated_frames < e.frames ? ", its " + std::to_string(e.simulated_frames) + " frames" : "") +
                 "), " + signed_percent(e.measured - *e.simulated, *e.simulated);
        out << wrap(l, "", "  ");
    }
    out << (c.identical() ? "result: IDENTICAL bits in the " + std::to_string(c.trace.streams.size()) +
                                " mapped streams (cycles are reported, not judged; --cycle-tolerance)\n"
                          : std::string("result: DIFFERENT\n"));
}

nlohmann::json rtl_crosscheck_json(const check::RtlCrosscheck& c) {
    const auto& t = c.trace;
    const auto& m = c.bits.expected;
    nlohmann::json j = dump_comparison_json(c.bits);
    j["identical"] = c.identical();
    j["trace"] = {{"vcd", t.vcd},
                  {"map", t.map},
                  {"clock", t.clock},
                  {"timescale", t.timescale},
                  {"bytes", t.bytes},
                  {"seconds", t.seconds},
                  {"rising_edges", t.edges},
                  {"edges_in_reset", t.edges_in_reset},
                  {"edges_dumped_off", t.edges_dumped_off},
                  {"dumpoffs", t.dumpoffs}};
    auto& ts = j["trace"]["streams"] = nlohmann::json::array();
    for (std::size_t i = 0; i < t.streams.size(); ++i) {
        const auto& s = t.streams[i];
        ts.push_back({{"stream", m.streams[s.stream].file},
                      {"tdata", s.tdata},
                      {"tdata_bits", s.tdata_bits},
                      {"transactions", s.transactions},
                      {"beyond_dump", c.beyond[i]},
                      {"unknown_words", s.unknown_words},
                      {"unknown_handshakes", s.unknown_handshakes},
                      {"tlast_checked", s.has_tlast},
                      {"tlast_wrong", s.tlast_wrong}});
    }
    nlohmann::json cy = {{"reference_stream", c.reference_stream}, {"reference_cycle", c.reference_cycle}};
    cy["simulated_reference"] = c.simulated_reference ? nlohmann::json(*c.simulated_reference) : nlohmann::json(nullptr);
    auto& fr = cy["frames"] = nlohmann::json::array();
    for (const auto& r : c.streams) {
        nlohmann::json e = {{"stream", m.streams[t.streams[r.trace_stream].stream].file},
                            {"frame", r.frame},
                            {"complete", r.complete},
                            {"first", r.first},
                            {"last", r.last},
                            {"idle", r.idle},
                            {"blocked", r.blocked}};
        e["interval"] = r.interval ? nlohmann::json(*r.interval) : nlohmann::json(nullptr);
        e["simulated_first"] = r.simulated ? nlohmann::json(r.simulated->first) : nlohmann::json(nullptr);
        e["simulated_last"] = r.simulated ? nlohmann::json(r.simulated->last) : nlohmann::json(nullptr);
        e["simulated_interval"] = r.simulated_interval ? nlohmann::json(*r.simulated_interval) : nlohmann::json(nullptr);
        const auto ratio = span_ratio(r);
        e["ratio"] = ratio ? nlohmann::json(*ratio) : nlohmann::json(nullptr);
        fr.push_back(e);
    }
    auto& st = cy["stages"] = nlohmann::json::array();
    for (const auto& s : c.stages) {
        nlohmann::json e = {{"stage", s.stage}, {"kind", s.kind},         {"schedule", s.schedule},
                            {"measure", s.measure}, {"frames", s.frames}, {"pixels", s.pixels}};
        if (s.measure.empty()) e["why_not"] = s.why_not;
        e["measured"] = s.measure.empty() ? nlohmann::json(nullptr) : count_json(s.measured);
        e["measured_min"] = s.measured_min;
        e["measured_max"] = s.measured_max;
        e["model"] = s.model ? nlohmann::json(*s.model) : nlohmann::json(nullptr);
        e["difference"] = s.model && !s.measure.empty() ? count_json(s.measured - (double)*s.model) : nlohmann::json(nullptr);
        e["input_idle"] = count_json(s.input_idle);
        e["output_blocked"] = count_json(s.output_blocked);
        e["line"] = rtl_stage_line(s);
        st.push_back(e);
    }
    cy["end_to_end"] = nullptr;
    if (c.end_to_end) {
        const auto& e = *c.end_to_end;
        cy["end_to_end"] = {{"from", e.from}, {"to", e.to}, {"frames", e.frames}, {"measured", count_json(e.measured)}};
        cy["end_to_end"]["simulated"] = e.simulated ? count_json(*e.simulated) : nlohmann::json(nullptr);
    }
    j["cycles"] = cy;
    return j;
}

}  // namespace hls4pc::report
