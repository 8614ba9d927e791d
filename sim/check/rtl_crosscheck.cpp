#include "check/rtl_crosscheck.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include "util/error.hpp"

namespace hls4pc::check {

bool RtlCrosscheck::identical() const {
    if (!bits.identical()) return false;
    for (const auto& s : trace.streams)
        if (s.unknown_words || s.tlast_wrong) return false;
    return true;
}

namespace {

bool frame_complete(const RtlStream& s, const DumpManifest& m, std::size_t f) {
    return f < s.frames.size() && s.frames[f].words == m.streams[s.stream].words;
}

}  // namespace

std::vector<RtlStageTiming> rtl_stage_timing(const RtlTrace& t, const DumpManifest& m) {
    std::vector<RtlStageTiming> out;
    std::map<std::string, const StageCycles*> model;
    for (const auto& s : m.stages) model[s.stage] = &s;
    std::vector<std::string> done;
    for (const RtlStream& o : t.streams) {
        const DumpStream& os = m.streams[o.stream];
        if (std::find(done.begin(), done.end(), os.stage) != done.end()) continue;
        done.push_back(os.stage);
        RtlStageTiming st;
        st.stage = os.stage;
        st.kind = os.kind;
        if (const auto it = model.find(os.stage); it != model.end()) {
            st.model = it->second->cycles_per_frame;
            st.schedule = it->second->schedule;
        }
        if (os.channels > 0) st.pixels = os.words / (std::uint64_t)(os.channels / os.lanes);
        std::vector<const RtlStream*> ins, outs;
        for (const RtlStream& s : t.streams) {
            const DumpStream& d = m.streams[s.stream];
            if (d.stage == os.stage) outs.push_back(&s);
            if (d.consumer == os.stage) ins.push_back(&s);
        }
        // Only a stage the trace shows both sides of: an output alone moves at the pace of
        // whatever feeds the design (a testbench, stages outside the RTL), not its own.
        if (ins.empty()) continue;
        std::vector<std::uint64_t> values;
        double idle = 0, blocked = 0;
        st.measure = "first input to last output";
        for (std::size_t f = 0;; ++f) {
            bool all = true;
            for (auto* s : ins) all &= frame_complete(*s, m, f);
            for (auto* s : outs) all &= frame_complete(*s, m, f);
            if (!all) break;
            std::uint64_t first = std::numeric_limits<std::uint64_t>::max(), last = 0;
            for (auto* s : ins) {
                first = std::min(first, s->frames[f].first);
                idle += (double)s->frames[f].idle;
            }
            for (auto* s : outs) {
                last = std::max(last, s->frames[f].last);
                blocked += (double)s->frames[f].blocked;
            }
            values.push_back(last >= first ? last - first + 1 : 0);
        }
        if (values.empty()) {
            st.measure.clear();
            st.why_not = "no frame of its input and output streams is whole in the trace";
        } else {
            st.frames = values.size();
            double sum = 0;
            for (auto v : values) sum += (double)v;
            st.measured = sum / (double)values.size();
            st.measured_min = *std::min_element(values.begin(), values.end());
            st.measured_max = *std::max_element(values.begin(), values.end());
            st.input_idle = idle / (double)values.size();
            st.output_blocked = blocked / (double)values.size();
        }
        out.push_back(std::move(st));
    }
    return out;
}

RtlCrosscheck crosscheck_rtl_trace(const std::string& vcd, const std::string& map_path, const std::string& expected_dir,
                                   const std::string& clock, std::size_t keep, bool keep_all,
                                   const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
    RtlCrosscheck c;
    const RtlTraceMap map = read_rtl_trace_map(map_path);
    DumpManifest m = read_dump_manifest(expected_dir);
    c.trace = read_rtl_trace(vcd, map, m, clock, keep_all ? 0 : m.frames, progress);
    const RtlTrace& t = c.trace;

    std::vector<std::size_t> mapped;
    std::map<std::size_t, const RtlStream*> by_stream;
    for (const auto& s : t.streams) {
        mapped.push_back(s.stream);
        by_stream[s.stream] = &s;
    }
    c.bits = compare_dump_streams(
        m, vcd, mapped,
        [&](std::uint64_t f, std::size_t i) -> std::optional<fx::PackedStream> {
            return rtl_frame_words(*by_stream.at(i), m, f);
        },
        keep);
    for (const auto& s : t.streams) {
        const std::uint64_t kept = m.frames * m.streams[s.stream].words;
        c.beyond.push_back(s.transactions > kept ? s.transactions - kept : 0);
    }

    // Cycles: from the earliest mapped stream's first transaction (and its first token).
    const RtlStream& ref = t.streams.front();
    const DumpStream& ref_d = m.streams[ref.stream];
    c.reference_stream = ref_d.file;
    c.reference_cycle = ref.frames.empty() ? 0 : ref.frames.front().first;
    if (!ref_d.cycles.empty()) c.simulated_reference = ref_d.cycles.front().first;
    for (std::size_t i = 0; i < t.streams.size(); ++i) {
        const RtlStream& s = t.streams[i];
        const DumpStream& d = m.streams[s.stream];
        for (std::size_t f = 0; f < s.frames.size(); ++f) {
            RtlStreamFrameTiming r;
            r.trace_stream = i;
            r.frame = f;
            const RtlFrame& rf = s.frames[f];
            r.complete = rf.words == d.words;
            // Reference first: a stream that moved before it (a reset-time word) shows 0.
            r.first = rf.first >= c.reference_cycle ? rf.first - c.reference_cycle : 0;
            r.last = rf.last >= c.reference_cycle ? rf.last - c.reference_cycle : 0;
            r.idle = rf.idle;
            r.blocked = rf.blocked;
            if (f > 0) r.interval = rf.first - s.frames[f - 1].first;
            if (c.simulated_reference && f < d.cycles.size()) {
                const std::uint64_t base = *c.simulated_reference;
                const FrameCycles& sc = d.cycles[f];
                r.simulated = FrameCycles{sc.first >= base ? sc.first - base : 0, sc.last >= base ? sc.last - base : 0};
                if (f > 0) r.simulated_interval = sc.first - d.cycles[f - 1].first;
            }
            c.streams.push_back(r);
        }
    }
    c.stages = rtl_stage_timing(t, m);

    // End to end: the earliest mapped stream's first transaction of a frame to the latest's last.
    const RtlStream& last_s = t.streams.back();
    if (t.streams.size() > 1) {
        RtlEndToEnd e;
        e.from = ref_d.file;
        e.to = m.streams[last_s.stream].file;
        const auto& last_d = m.streams[last_s.stream];
        double sum = 0, sim_sum = 0;
        for (std::size_t f = 0; frame_complete(ref, m, f) && frame_complete(last_s, m, f); ++f) {
            sum += (double)(last_s.frames[f].last - std::min(last_s.frames[f].last, ref.frames[f].first) + 1);
            ++e.frames;
            if (f < ref_d.cycles.size() && f < last_d.cycles.size()) {
                sim_sum += (double)(last_d.cycles[f].last - std::min(last_d.cycles[f].last, ref_d.cycles[f].first) + 1);
                ++e.simulated_frames;
            }
        }
        if (e.frames) {
            e.measured = sum / (double)e.frames;
            if (e.simulated_frames) e.simulated = sim_sum / (double)e.simulated_frames;
            c.end_to_end = e;
        }
    }
    return c;
}

}  // namespace hls4pc::check
