// Max-pool over windows of pixels (the neighbour max, window K, and the global max, window
// G). The library's MaxPool1D (nn.hpp:528) pipelines its pixels x SF loop at II = SF: a pixel
// costs SF*SF cycles as written. Ideal: section 8, which by default (latency_defaults: maxpool
// ii: fold) keeps the library's II; `ii: 1` gives the evidently intended SF cycles. The
// output word leaves after the window's last pixel.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class MaxPoolLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"loop_dim (nn.hpp:528): pixels_in x C/SIMD words, PIPELINE II=synapseFold (the library's pragma: SF*SF cycles a pixel)",
                "one output pixel (C/SIMD words) after each window's last pixel",
                "ideal: the words at latency.ii (\"fold\" by default, as the library), latency.depth once a frame"};
    }
    KernelLoops kernel_loops(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::MaxPoolConfig>(n.config);
        KernelLoops k;
        k.function = "MaxPool1D";
        k.arrays = {{"buffer", Partition::None, 1}};
        LoopSpec l = pipelined_loop("loop_dim", "loop_dim",
                                    "nn.hpp:528 loop_dim: for (i < SF*IFMDim) PIPELINE II=synapseFold",
                                    n.pixels_in * (std::uint64_t)c.fold(), {{"in", 1}, {"out", 1}},
                                    {{"compare", c.input.width}, {"select", c.output.width}});
        l.line = 528;
        l.pragma_ii = (std::uint64_t)c.fold();
        l.reads = {{"buffer", 1, Index::Dynamic}};
        l.writes = {{"buffer", 1, Index::Dynamic}};
        k.loops.push_back(l);
        return k;
    }
    std::uint64_t ideal_ii(const graph::StageNode& n) const override {
        return effective_ii(n.latency, (std::uint64_t)std::get<kernels::MaxPoolConfig>(n.config).fold());
    }

protected:
    FrameSchedule frame(const graph::StageNode& n, const LoopSchedule& s, bool ideal) const override {
        const auto& c = std::get<kernels::MaxPoolConfig>(n.config);
        const std::uint64_t fold = (std::uint64_t)c.fold();
        const std::uint64_t per_pixel = fold * cycles_per_iteration(s.loop("loop_dim"), ideal, ideal_ii(n));
        FrameSchedule f;
        Phase ph;
        ph.repeat = n.pixels_in / (std::uint64_t)c.window;
        if (c.window > 1) {
            Step head;
            head.count = (std::uint64_t)c.window - 1;
            head.cycles = per_pixel;
            head.reads[0] = 1;
            ph.body.push_back(head);
        }
        Step last;
        last.cycles = per_pixel;
        last.reads[0] = 1;
        last.writes[0] = 1;
        ph.body.push_back(last);
        f.phases.push_back(ph);
        const bool slow = ideal ? n.latency.ii_fold : true;
        if (slow && fold > 1)
            f.notes.push_back("II = SF = " + std::to_string(fold) +
                              " as the library's MaxPool1D pipelines it (SF*SF cycles a pixel); "
                              "wider lanes (relu_simd) shrink SF, `#pragma HLS PIPELINE II=1` in MaxPool1D "
                              "(latency.maxpool.ii: 1 for the ideal) gives SF cycles a pixel");
        return f;
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_maxpool_latency() { return std::make_unique<MaxPoolLatency>(); }
}  // namespace hls4pc::timing
