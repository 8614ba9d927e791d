#include "functional/fused_mvau.hpp"

#include "kernels/arith_common.hpp"
#include "kernels/relu.hpp"
#include "kernels/requant.hpp"

namespace hls4pc::functional {

namespace {

// The one stage reading `channel`, when exactly one stage does (and it is `expected`).
bool only_reader(const graph::Graph& g, int channel, std::size_t expected) {
    if (channel < 0 || channel == g.score_channel || channel == g.output_channel) return false;
    std::size_t readers = 0;
    bool found = false;
    for (std::size_t i = 0; i < g.stages.size(); ++i)
        for (int c : g.stages[i].inputs)
            if (c == channel) {
                ++readers;
                found = found || i == expected;
            }
    return readers == 1 && found;
}

}  // namespace

std::optional<FusedMvau> FusedMvau::at(const graph::Graph& g, std::size_t first) {
    if (first + 1 >= g.stages.size()) return std::nullopt;
    const auto& m = g.stages[first];
    const auto& r = g.stages[first + 1];
    const auto* mc = std::get_if<kernels::MvauConfig>(&m.config);
    const auto* rc = std::get_if<kernels::RequantConfig>(&r.config);
    if (!mc || !rc || !m.weights || m.inputs.size() != 1 || m.inputs[0] == g.score_channel || m.outputs.size() != 1 || r.inputs.size() != 1 || r.outputs.size() != 1 ||
        r.inputs[0] != m.outputs[0] || !only_reader(g, m.outputs[0], first + 1))
        return std::nullopt;
    if (!kernels::holds_exactly(mc->output, mc->acc) || !(rc->input == mc->output)) return std::nullopt;
    kernels::MvauConfig fused = *mc;
    fused.output = rc->output;
    int out_channel = r.outputs[0];
    bool relu = false;
    if (first + 2 < g.stages.size()) {
        const auto& u = g.stages[first + 2];
        const auto* uc = std::get_if<kernels::ReluConfig>(&u.config);
        if (uc && u.inputs.size() == 1 && u.outputs.size() == 1 && u.inputs[0] == r.outputs[0] &&
            only_reader(g, r.outputs[0], first + 2) && uc->input == rc->output &&
            kernels::holds_exactly(uc->output, uc->input)) {
            relu = true;
            out_channel = u.outputs[0];
        }
    }
    return FusedMvau(fused, *m.weights, relu, out_channel);
}

void FusedMvau::run(const Frame& in, Frame& out, StageCounters* counters) {
    kernels::MvauCounters m;
    engine_.run(in, out, &m);
    if (relu_)
        for (auto& v : out) v = v < 0 ? 0 : v;
    kernels::RequantCounters q;
    q.output = m.output;  // Q_Req's overflows: the requant stage's
    m.output = 0;         // Q_Output held every accumulator exactly
    counters[0].add(m.overflows());
    counters[1].add(q.overflows());
    if (relu_) counters[2].add(kernels::ReluCounters{}.overflows());
}

}  // namespace hls4pc::functional
