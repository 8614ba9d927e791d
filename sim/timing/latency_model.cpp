#include "timing/latency_model.hpp"

#include "graph/stage_kind.hpp"
#include "timing/models.hpp"
#include "util/error.hpp"

namespace hls4pc::timing {

std::uint64_t FrameSchedule::busy_cycles() const {
    std::uint64_t c = fill_cycles;
    for (const auto& ph : phases) {
        std::uint64_t body = 0;
        for (const auto& s : ph.body) body += s.count * s.cycles;
        c += ph.repeat * body;
    }
    return c;
}

std::uint64_t FrameSchedule::tokens_read(int port) const {
    std::uint64_t n = 0;
    for (const auto& ph : phases)
        for (const auto& s : ph.body) n += ph.repeat * s.count * s.reads[port];
    return n;
}

std::uint64_t FrameSchedule::tokens_written(int port) const {
    std::uint64_t n = 0;
    for (const auto& ph : phases)
        for (const auto& s : ph.body) n += ph.repeat * s.count * s.writes[port];
    return n;
}

std::uint64_t effective_ii(const graph::LatencyParams& l, std::uint64_t fold) {
    return l.ii_fold ? fold : (std::uint64_t)l.ii;
}

std::uint64_t ceil_div(std::uint64_t a, std::uint64_t b) { return (a + b - 1) / b; }

const LatencyModel& latency_model(const std::string& kind) { return *graph::stage_kind(kind).latency; }

FrameSchedule stage_schedule(const graph::Graph& g, int stage) {
    const auto& node = g.stages[stage];
    FrameSchedule s = graph::stage_kind_of(node.config).latency->schedule(node);
    for (std::size_t p = 0; p < node.inputs.size(); ++p)
        if (node.inputs[p] >= 0 && s.tokens_read((int)p) != g.channels[node.inputs[p]].tokens_per_frame)
            throw std::logic_error("latency model of " + node.name + " reads " +
                                   std::to_string(s.tokens_read((int)p)) + " tokens on port " + std::to_string(p) +
                                   ", its channel carries " +
                                   std::to_string(g.channels[node.inputs[p]].tokens_per_frame));
    for (std::size_t p = 0; p < node.outputs.size(); ++p)
        if (node.outputs[p] >= 0 && s.tokens_written((int)p) != g.channels[node.outputs[p]].tokens_per_frame)
            throw std::logic_error("latency model of " + node.name + " writes " +
                                   std::to_string(s.tokens_written((int)p)) + " tokens on port " + std::to_string(p));
    return s;
}

FrameSchedule source_schedule(const graph::Graph& g) {
    const auto& c = g.channels[g.input_channel];
    FrameSchedule s;
    Step st;
    st.count = c.tokens_per_frame;
    st.cycles = (std::uint64_t)c.words_per_token;
    st.writes[0] = 1;
    s.phases.push_back(Phase{1, {st}});
    return s;
}

}  // namespace hls4pc::timing
