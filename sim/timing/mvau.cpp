// MVAU. Conv (the library's Conv1D_pointwise_mac, nn.hpp:265): the perfect nest
// loop_ofmChannels / loop_neuronFold / loop_synapseFold, PIPELINE II=1 on the innermost, is
// flattened into one pipelined loop of pixels x NF x SF iterations; each reads PE x SIMD
// weights from weightMem[PE][SIMD][TMEM], which conv1d_pointwise_top passes unpartitioned: one
// memory of 2 ports, so II = ceil(PE*SIMD/2) as written. (Conv1D_pointwise_buffer, its
// DATAFLOW partner, streams the same iterations at II 1 and is never the slower.)
// FC (FCMac, nn.hpp:378): no PIPELINE on loop_dim / loop_ne / loop_pe / loop_simd, weightMem
// partitioned on SIMD only: every MAC is an unpipelined iteration.
// Ideal (section 8): NF*SF iterations a pixel at latency.ii, latency.depth once a frame.
#include <cmath>

#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {


class MvauLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"conv: loop_ofmChannels/loop_neuronFold/loop_synapseFold (nn.hpp:265), PIPELINE II=1, flattened: pixels x NF x SF iterations; "
                "PE*SIMD weight reads an iteration from the unpartitioned weightMem (2 ports): II = ceil(PE*SIMD/2) as written",
                "fc: FCMac (nn.hpp:378): loop_init_ne NF; loop_dim SF x loop_ne NF x loop_pe PE x loop_simd SIMD, none pipelined; loop_output_ne NF, PIPELINE",
                "ideal: NF*SF iterations a pixel at latency.ii (\"fold\" = SF), latency.depth once a frame"};
    }
    KernelLoops kernel_loops(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::MvauConfig>(n.config);
        return c.variant == kernels::MvauVariant::Fc ? fc_loops(n, c) : conv_loops(n, c);
    }
    std::uint64_t ideal_ii(const graph::StageNode& n) const override {
        return effective_ii(n.latency, (std::uint64_t)std::get<kernels::MvauConfig>(n.config).synapse_fold());
    }

protected:
    FrameSchedule frame(const graph::StageNode& n, const LoopSchedule& s, bool ideal) const override {
        const auto& c = std::get<kernels::MvauConfig>(n.config);
        const std::uint64_t iters = (std::uint64_t)c.neuron_fold() * c.synapse_fold();
        if (c.variant != kernels::MvauVariant::Fc)
            return one_loop_frame(n, s, "mac", iters, 1, 1, ideal, ideal_ii(n));
        // FC: its one vector a frame; the steps take the three top-level loops' cycles.
        const std::uint64_t total = column(s, "init", ideal) + column(s, "dim", ideal) + column(s, "output", ideal);
        return pixelwise_schedule(n.pixels_in, n.pixels_in ? total / n.pixels_in : 0, 1, 1, 0);
    }

private:
    static std::string mul_op(const graph::StageNode& n) { return n.res_type == "dsp" ? "mul_dsp" : "mul_lut"; }

    KernelLoops conv_loops(const graph::StageNode& n, const kernels::MvauConfig& c) const {
        KernelLoops k;
        k.function = "Conv1D_pointwise_mac";
        k.arrays = {{"weightMem", Partition::None, 1,
                     "#pragma HLS ARRAY_PARTITION variable=weightMem complete dim=1 and dim=2 (PE x SIMD banks, as FINN's MVAU)"},
                    {"macRegisters", Partition::Complete, 1}};
        const std::uint64_t trips = n.pixels_in * (std::uint64_t)c.neuron_fold() * c.synapse_fold();
        // The SIMD products summed as a balanced tree onto the accumulator (HLS balances
        // integer add chains); the accumulator add is the carried chain.
        LoopSpec l = pipelined_loop("mac", "loop_ofmChannels_loop_neuronFold_loop_synapseFold",
                                    "nn.hpp:265-268 loop_ofmChannels/loop_neuronFold/loop_synapseFold, PIPELINE II=1 (flattened)",
                                    trips, {{"in", 1}, {"out", 1}},
                                    {{mul_op(n), c.input.width}, {"add", c.acc.width, (std::uint32_t)(log2_ceil(c.simd) + 1)}});
        l.line = 267;
        l.flattened = true;
        l.reads = {{"weightMem", (std::uint32_t)(c.pe * c.simd), Index::Consecutive}};
        l.recurrence = {{"add", c.acc.width}};
        k.loops.push_back(l);
        return k;
    }

    KernelLoops fc_loops(const graph::StageNode& n, const kernels::MvauConfig& c) const {
        const std::uint64_t NF = (std::uint64_t)c.neuron_fold(), SF = (std::uint64_t)c.synapse_fold();
        const std::uint64_t vectors = n.pixels_in;
        KernelLoops k;
        k.function = "FCMac";
        // macRegisters[PE][NF] complete on dim 1: a bank per PE; weightMem complete on dim 2
        // (SIMD): a bank per lane, indexed by the rolled loop variable (any bank); biasMem
        // complete on dim 2: a bank per neuron fold, holding its PE biases.
        k.arrays = {{"macRegisters", Partition::Cyclic, (std::uint64_t)c.pe},
                    {"weightMem", Partition::Cyclic, (std::uint64_t)c.simd},
                    {"biasMem", Partition::None, 1, "#pragma HLS ARRAY_PARTITION variable=biasMem complete dim=1"}};
        LoopSpec init = loop_spec("init", "loop_init_ne", 378, "nn.hpp:378 loop_init_ne: for (ne < NF), loop_init_pe UNROLL", {NF * vectors}, {0});
        init.reads = {{"biasMem", (std::uint32_t)c.pe, Index::Consecutive}};
        init.writes = {{"macRegisters", (std::uint32_t)c.pe, Index::Consecutive}};

        LoopSpec simd = loop_spec("simd", "loop_simd", 404, "nn.hpp:404 loop_simd: for (simd < SIMD), no pragma", {(std::uint64_t)c.simd}, {0});
        simd.reads = {{"weightMem", 1, Index::Dynamic}};
        simd.body = {{mul_op(n), c.input.width}, {"add", c.acc.width}};
        simd.recurrence = {{"add", c.acc.width}};

        LoopSpec pe = loop_spec("pe", "loop_pe", 400, "nn.hpp:400 loop_pe: for (pe < PE), no pragma", {(std::uint64_t)c.pe}, {0});
        pe.reads = {{"macRegisters", 1, Index::Dynamic}};
        pe.writes = {{"macRegisters", 1, Index::Dynamic}};
        pe.children = {simd};

        LoopSpec ne = loop_spec("ne", "loop_ne", 398, "nn.hpp:398 loop_ne: for (ne < NF), no pragma", {NF}, {NF});
        ne.children = {pe};

        LoopSpec dim = loop_spec("dim", "loop_dim", 393, "nn.hpp:393 loop_dim: for (sy < SF) { in.read(); loop_ne }, no pragma", {SF * vectors}, {0});
        dim.streams = {{"in", 1}};
        dim.children = {ne};

        LoopSpec out = loop_spec("output", "loop_output_ne", 425, "nn.hpp:425 loop_output_ne: for (ne < NF) PIPELINE", {NF * vectors}, {0});
        out.pipeline_pragma = true;
        out.reads = {{"macRegisters", (std::uint32_t)c.pe, Index::Consecutive}};
        out.streams = {{"out", 1}};
        out.body = {{"select", c.output.width}};
        k.loops = {init, dim, out};
        return k;
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_mvau_latency() { return std::make_unique<MvauLatency>(); }
}  // namespace hls4pc::timing
