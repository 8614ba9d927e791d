#include "functional/fused_mvau.hpp"

#include "kernels/arith_common.hpp"
#include "kernels/maxpool.hpp"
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

// The stage writing `channel`, and on which port; -1 when none.
int producer(const graph::Graph& g, int channel, std::size_t* port) {
    for (std::size_t i = 0; i < g.stages.size(); ++i)
        for (std::size_t p = 0; p < g.stages[i].outputs.size(); ++p)
            if (g.stages[i].outputs[p] == channel) {
                *port = p;
                return (int)i;
            }
    return -1;
}

// The grouper whose new-points rows reach `channel` through DWCs only (-1 if none), with D.
int grouper_behind(const graph::Graph& g, int channel, int* D) {
    for (int hops = 0; hops < 8; ++hops) {
        std::size_t port = 0;
        const int s = producer(g, channel, &port);
        if (s < 0) return -1;
        const auto& st = g.stages[(std::size_t)s];
        if (const auto* gc = std::get_if<kernels::GrouperConfig>(&st.config)) {
            if (port != 1) return -1;  // port 0 is new-xyz
            *D = gc->D;
            return s;
        }
        if (st.kind() != "dwc" || st.inputs.size() != 1) return -1;
        channel = st.inputs[0];
    }
    return -1;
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
    std::size_t count = 2;
    // The ReLU after the requant, directly or through one DWC (which moves values unchanged).
    int relu_input = r.outputs[0];
    std::size_t u_at = first + 2;
    if (u_at < g.stages.size() && g.stages[u_at].kind() == "dwc" && g.stages[u_at].inputs.size() == 1 &&
        g.stages[u_at].outputs.size() == 1 && g.stages[u_at].inputs[0] == relu_input &&
        only_reader(g, relu_input, u_at)) {
        relu_input = g.stages[u_at].outputs[0];
        ++u_at;
    }
    if (u_at < g.stages.size()) {
        const auto& u = g.stages[u_at];
        const auto* uc = std::get_if<kernels::ReluConfig>(&u.config);
        if (uc && u.inputs.size() == 1 && u.outputs.size() == 1 && u.inputs[0] == relu_input &&
            only_reader(g, relu_input, u_at) && uc->input == rc->output &&
            kernels::holds_exactly(uc->output, uc->input)) {
            count = u_at - first + 1;
            out_channel = u.outputs[0];
        }
    }
    FusedMvau f(fused, *m.weights, count, out_channel);
    f.output_format_ = count > 2 ? std::get<kernels::ReluConfig>(g.stages[first + count - 1].config).output
                                 : rc->output;
    if (count > 2) {
        f.relu_offset_ = count - 1;
        f.rectified_ = f.engine_.set_rectify(true);  // the ReLU inside Q_Out's pass
    }
    // A max-pool reading the chain's output: folded into the conversion pass when it is
    // max() alone (Q_Out the identity, no raw check that can fail) over whole windows.
    const std::size_t p_at = first + count;
    if ((count == 2 || f.rectified_) && p_at < g.stages.size()) {
        const auto& p = g.stages[p_at];
        const auto* pc = std::get_if<kernels::MaxPoolConfig>(&p.config);
        if (pc && p.inputs.size() == 1 && p.outputs.size() == 1 && p.inputs[0] == out_channel &&
            only_reader(g, out_channel, p_at) && pc->channels == mc->out_channels && pc->window > 0 &&
            p.pixels_in % pc->window == 0 && kernels::holds_exactly(pc->input, f.output_format_) &&
            kernels::holds_exactly(pc->output, pc->input) &&
            f.engine_.set_output_window_max((std::size_t)pc->window)) {
            f.stage_count_ = count + 1;
            f.output_channel_ = p.outputs[0];
            f.output_format_ = pc->output;
            f.pooled_ = true;
        }
    }
    int D = 0;
    const int grouper = grouper_behind(g, m.inputs[0], &D);
    if (grouper >= 0 && 2 * D == mc->in_channels && f.engine_.has_halves()) {
        const auto& gc = std::get<kernels::GrouperConfig>(g.stages[(std::size_t)grouper].config);
        f.grouper_stage_ = grouper;
        f.grouper_points_ = gc.N;
        f.grouper_neighbours_ = gc.S;
    }
    return f;
}

void FusedMvau::run(const Frame& in, Frame& out, StageCounters* counters, const std::vector<std::int64_t>* neighbours) {
    kernels::MvauCounters m;
    if (neighbours && grouper_stage_ >= 0 && grouper_neighbours_ > 0) {
        // Row r = [feature(neighbours[r]) | feature(center of group r / S)]: the keys; the
        // engine checks that the rows really share those halves.
        const std::size_t rows = neighbours->size(), S = (std::size_t)grouper_neighbours_;
        left_key_.resize(rows);
        right_key_.resize(rows);
        bool in_range = true;
        for (std::size_t r = 0; r < rows; ++r) {
            const std::int64_t p = (*neighbours)[r];
            in_range = in_range && p >= 0 && p < grouper_points_;
            left_key_[r] = (std::uint32_t)p;
            right_key_[r] = (std::uint32_t)(r / S);
        }
        if (in_range)
            engine_.run_shared_halves(in, left_key_, (std::size_t)grouper_points_, right_key_, (rows + S - 1) / S,
                                      out, &m);
        else
            engine_.run(in, out, &m);
    } else {
        engine_.run(in, out, &m);
    }
    attribute(m, out, counters);
}

void FusedMvau::attribute(kernels::MvauCounters m, Frame& out, StageCounters* counters) const {
    if (relu_offset_ && !rectified_)
        for (auto& v : out) v = v < 0 ? 0 : v;
    kernels::RequantCounters q;
    q.output = m.output;  // Q_Req's overflows: the requant stage's
    m.output = 0;         // Q_Output held every accumulator exactly
    counters[0].add(m.overflows());
    counters[1].add(q.overflows());
    // (a DWC counts nothing; the ReLU and a fused max-pool convert nothing)
    if (relu_offset_) counters[relu_offset_].add(kernels::ReluCounters{}.overflows());
    if (pooled_) counters[stage_count_ - 1].add(kernels::MaxPoolCounters{}.overflows());
}

int FusedMvau::narrow_reader(const graph::Graph& g) const {
    int channel = output_channel_;
    for (int hops = 0; hops < 8; ++hops) {
        int reader = -1;
        for (std::size_t i = 0; i < g.stages.size() && reader < 0; ++i)
            if (only_reader(g, channel, i)) reader = (int)i;
        if (reader < 0) return -1;
        const auto& st = g.stages[(std::size_t)reader];
        const auto* dc = std::get_if<kernels::DwcConfig>(&st.config);
        if (!dc) return st.kind() == "mvau" && st.inputs.size() == 1 ? reader : -1;
        // A DWC checks its raws against its lane format: not running it is the same only
        // when every raw reaching it is one of that format.
        if (st.inputs.size() != 1 || st.outputs.size() != 1 || !kernels::holds_exactly(dc->format, output_format_))
            return -1;
        channel = st.outputs[0];
    }
    return -1;
}

bool FusedMvau::hand_off_to(FusedMvau& next) {
    // A ReLU the engine does not apply would need the int64 frame.
    if (next.grouper_stage_ >= 0 || (relu_offset_ && !rectified_) || pooled_) return false;
    if (!(next.engine_.config().input == output_format_) && !kernels::holds_exactly(next.engine_.config().input, output_format_))
        return false;
    hands_off_ = engine_.set_output_into(&next.engine_);
    return hands_off_;
}

void FusedMvau::run_prepacked(std::size_t pixels, Frame& out, StageCounters* counters) {
    kernels::MvauCounters m;
    engine_.run_prepacked(pixels, out, &m);
    attribute(m, out, counters);
}

}  // namespace hls4pc::functional
