// The functional path's fusion of an MVAU with the requant (and ReLU) stages that follow it:
// one MVAU engine pass writes the requantized (and rectified) values, instead of three
// kernels each reading and writing the frame. Only where the bits are provably those of the
// three stages run one by one:
//  - the MVAU's output format holds its accumulator exactly (holds_exactly(Output, Acc):
//    Q_Output is the identity, never counts), as the requant glue builds it (issue 16), and
//    the requant's input format is that output format; then Q_Req(Q_Output(acc)) =
//    Q_Req(acc), which is what an engine with Output := the requant's output computes;
//  - the ReLU (optional, directly after the requant or after one DWC, which moves values
//    unchanged and counts nothing) converts nothing (holds_exactly(ReLU out, ReLU in), its input the
//    requant's output): it is max(x, 0) and counts nothing.
// A windowed max-pool reading the chain's output, with an identity Q_Out and an input format
// holding every raw the chain writes, is applied by the engine too: the maximum of each
// window of rows, taken as the rows are converted (MvauEngine::set_output_window_max).
// When the MVAU reads a grouper's [neighbour | center] rows (through DWCs, which move values
// unchanged), the fused pass shares their halves (MvauEngine::run_shared_halves): each
// point's and each center's products are summed once, not once per row they appear in.
// Between two chains, when the second's MVAU is the only reader of the first's output
// (through DWCs only, which move values unchanged and count nothing), both on integer GEMM
// paths and every raw of the first's output a raw of the second's input: the first writes
// straight into the second's packed input (bytes or int16s, not an int64 frame; a narrow
// hand-off, MvauEngine::set_output_into) and the DWCs between them are not run.
// The counters are given back to the stages they belong to: the MVAU its mul/acc/bias (and
// output = 0), the requant the output overflows, the ReLU 0. The SystemC modules and runs
// that keep every stream (dumps) use the stages one by one.
#pragma once

#include <array>
#include <optional>

#include "functional/stage_kernel.hpp"
#include "graph/graph.hpp"
#include "kernels/mvau_engine.hpp"

namespace hls4pc::functional {

class FusedMvau {
public:
    // The chain starting at stage `first` of g (an MVAU, then its requant, then maybe its
    // ReLU), or nothing when the stages there do not fuse exactly.
    static std::optional<FusedMvau> at(const graph::Graph& g, std::size_t first);

    std::size_t stages() const { return stage_count_; }  // graph stages it stands for
    int output_channel() const { return output_channel_; }
    // The grouper stage whose rows the MVAU reads (its grouping names the shared halves), or -1.
    int grouper_stage() const { return grouper_stage_; }
    // in: the MVAU's input; out: the last fused stage's output; counters[k] for stage first+k.
    // neighbours (G*S indices into the grouper's N points, group-major), when given, are the
    // grouper_stage()'s of this frame.
    void run(const Frame& in, Frame& out, StageCounters* counters, const std::vector<std::int64_t>* neighbours = nullptr);

    // The stage (first of a chain) that alone reads this chain's output through DWCs whose
    // lane format holds every raw of it, or -1: where a narrow hand-off may go.
    int narrow_reader(const graph::Graph& g) const;
    // Outputs into next's packed input from now on (next reads them with run_prepacked);
    // false (nothing changes) where that would not give the same bits.
    bool hand_off_to(FusedMvau& next);
    bool hands_off() const { return hands_off_; }
    bool pooled() const { return pooled_; }  // the chain ends with a max-pool
    // run() on the `pixels` rows the chain handing off to this one wrote (its `in` is unused).
    void run_prepacked(std::size_t pixels, Frame& out, StageCounters* counters);

private:
    FusedMvau(const kernels::MvauConfig& cfg, const kernels::MvauWeights& w, std::size_t stage_count,
              int output_channel)
        : engine_(cfg, w), stage_count_(stage_count), output_channel_(output_channel) {}
    // The MVAU's counters (and the fused ReLU's pass, when the engine did not apply it) given
    // to the stages they belong to.
    void attribute(kernels::MvauCounters m, Frame& out, StageCounters* counters) const;

    kernels::MvauEngine engine_;
    std::size_t stage_count_;  // 2: MVAU, requant; 3: + ReLU; 4: + DWC, ReLU; +1 a max-pool
    std::size_t relu_offset_ = 0;  // the ReLU's stage (from the first), 0: none
    int output_channel_;
    bool rectified_ = false;  // the engine applies the ReLU (else a pass after it)
    bool hands_off_ = false;  // hand_off_to: outputs go to the next chain's packed input
    bool pooled_ = false;     // the last stage is a max-pool the engine applies
    fx::Format output_format_;  // the last fused stage's output
    int grouper_stage_ = -1;
    int grouper_points_ = 0, grouper_neighbours_ = 0;  // the grouper's N and S
    std::vector<std::uint32_t> left_key_, right_key_;
};

}  // namespace hls4pc::functional
