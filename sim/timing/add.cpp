// Residual add (the simulator's, as FINN's AddStreams_Batch): one loop over pixels x C/SIMD
// words, PIPELINE II=1, a word of each input a cycle, SIMD adders in parallel.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class AddLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"Loop 1 (the simulator's, FINN's AddStreams_Batch): pixels_in x C/SIMD words, PIPELINE II=1, one word of each input a cycle",
                "ideal: the same trips at latency.ii, latency.depth once a frame"};
    }
    KernelLoops kernel_loops(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::AddConfig>(n.config);
        KernelLoops k;
        k.function = "AddStreams (simulator)";
        k.loops.push_back(pipelined_loop("add", "Loop 1", "simulator stage: for (pixels x C/SIMD) PIPELINE II=1",
                                         n.pixels_in * (std::uint64_t)c.fold(), {{"in0", 1}, {"in1", 1}, {"out", 1}},
                                         {{"add", c.output.width}}));
        return k;
    }
    std::uint64_t ideal_ii(const graph::StageNode& n) const override {
        return effective_ii(n.latency, (std::uint64_t)std::get<kernels::AddConfig>(n.config).fold());
    }

protected:
    FrameSchedule frame(const graph::StageNode& n, const LoopSchedule& s, bool ideal) const override {
        const auto& c = std::get<kernels::AddConfig>(n.config);
        return one_loop_frame(n, s, "add", (std::uint64_t)c.fold(), 2, 1, ideal, ideal_ii(n));
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_add_latency() { return std::make_unique<AddLatency>(); }
}  // namespace hls4pc::timing
