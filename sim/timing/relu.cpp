// ReLU (the library's Relu1D, nn.hpp:467): loop_dim over pixels x C/SIMD words, PIPELINE
// II=1, one compare and select a lane. Ideal: section 8, pixels x C/SIMD at latency.ii.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class ReluLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"loop_dim (nn.hpp:467): pixels_in x C/SIMD words, PIPELINE II=1; a word's SIMD lanes compared and selected in parallel",
                "ideal: pixels_in x C/SIMD at latency.ii (\"fold\" = C/SIMD), latency.depth once a frame"};
    }
    KernelLoops kernel_loops(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::ReluConfig>(n.config);
        KernelLoops k;
        k.function = "Relu1D";
        LoopSpec l = pipelined_loop("loop_dim", "loop_dim", "nn.hpp:467 loop_dim: for (i < IFMDim*IFMChannels/SIMD) PIPELINE II=1",
                                    n.pixels_in * (std::uint64_t)c.fold(), {{"in", 1}, {"out", 1}},
                                    {{"compare", c.input.width}, {"select", c.output.width}});
        l.line = 467;
        k.loops.push_back(l);
        return k;
    }
    std::uint64_t ideal_ii(const graph::StageNode& n) const override {
        return effective_ii(n.latency, (std::uint64_t)std::get<kernels::ReluConfig>(n.config).fold());
    }

protected:
    FrameSchedule frame(const graph::StageNode& n, const LoopSchedule& s, bool ideal) const override {
        const auto& c = std::get<kernels::ReluConfig>(n.config);
        return one_loop_frame(n, s, "loop_dim", (std::uint64_t)c.fold(), 1, 1, ideal, ideal_ii(n));
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_relu_latency() { return std::make_unique<ReluLatency>(); }
}  // namespace hls4pc::timing
