#include "timing/models.hpp"

namespace hls4pc::timing {

FrameSchedule pixelwise_schedule(std::uint64_t pixels, std::uint64_t cycles, int inputs, int outputs,
                                 std::uint64_t fill) {
    Step s;
    s.count = pixels;
    s.cycles = cycles;
    for (int p = 0; p < inputs; ++p) s.reads[p] = 1;
    for (int p = 0; p < outputs; ++p) s.writes[p] = 1;
    FrameSchedule f;
    f.phases.push_back(Phase{1, {s}});
    f.fill_cycles = fill;
    return f;
}

std::uint64_t cycles_per_iteration(const LoopTiming& t, bool ideal, std::uint64_t ideal_ii) {
    if (ideal) return ideal_ii;
    return t.pipelined ? t.ii : t.iteration_latency;
}

void spread(std::vector<Step>& body, std::uint64_t tokens, std::uint64_t cycles, std::array<std::uint32_t, kMaxPorts> reads,
            std::array<std::uint32_t, kMaxPorts> writes) {
    if (tokens == 0) {
        if (cycles) body.push_back(Step{1, cycles, {}, {}});
        return;
    }
    body.push_back(Step{tokens, cycles / tokens, reads, writes});
    if (cycles % tokens) body.push_back(Step{1, cycles % tokens, {}, {}});
}

FrameSchedule one_loop_frame(const graph::StageNode& n, const LoopSchedule& s, const std::string& loop,
                             std::uint64_t words, int inputs, int outputs, bool ideal, std::uint64_t ideal_ii) {
    const LoopTiming& t = s.loop(loop);
    return pixelwise_schedule(n.pixels_in, words * cycles_per_iteration(t, ideal, ideal_ii), inputs, outputs, 0);
}

LoopSpec loop_spec(const std::string& name, const std::string& hls_name, int line, const std::string& code,
                   std::vector<std::uint64_t> trips, std::vector<std::uint64_t> ideal_trips) {
    LoopSpec l;
    l.name = name;
    l.hls_name = hls_name;
    l.line = line;
    l.code = code;
    l.trips = std::move(trips);
    l.ideal_trips = std::move(ideal_trips);
    return l;
}

int log2_ceil(std::uint64_t v) {
    int l = 0;
    while ((1ull << l) < v) ++l;
    return l;
}

LoopSpec pipelined_loop(const std::string& name, const std::string& hls_name, const std::string& code,
                        std::uint64_t trips, std::vector<std::pair<std::string, std::uint32_t>> streams,
                        std::vector<Op> body) {
    LoopSpec l = loop_spec(name, hls_name, 0, code, {trips}, {trips});
    l.pipeline_pragma = true;
    l.pragma_ii = 1;
    l.streams = std::move(streams);
    l.body = std::move(body);
    return l;
}

}  // namespace hls4pc::timing
