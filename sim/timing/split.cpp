// DuplicateStreams (the simulator's, as FINN's DuplicateStreams_Batch): one loop over pixels
// x C/lanes words, PIPELINE II=1, each word read once and written to both outputs.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class SplitLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"Loop 1 (the simulator's, FINN's DuplicateStreams_Batch): pixels_in x C/lanes words, PIPELINE II=1, each read once and written to both outputs",
                "ideal: the same trips at latency.ii, latency.depth once a frame"};
    }
    KernelLoops kernel_loops(const graph::StageNode& n) const override {
        KernelLoops k;
        k.function = "DuplicateStreams (simulator)";
        k.loops.push_back(pipelined_loop("copy", "Loop 1", "simulator stage: for (pixels x words) PIPELINE II=1",
                                         n.pixels_in * words(n), {{"in", 1}, {"out0", 1}, {"out1", 1}}, {}));
        return k;
    }
    std::uint64_t ideal_ii(const graph::StageNode& n) const override { return effective_ii(n.latency, words(n)); }

protected:
    FrameSchedule frame(const graph::StageNode& n, const LoopSchedule& s, bool ideal) const override {
        return one_loop_frame(n, s, "copy", words(n), 1, 2, ideal, ideal_ii(n));
    }

private:
    static std::uint64_t words(const graph::StageNode& n) {
        const auto& c = std::get<graph::SplitConfig>(n.config);
        return (std::uint64_t)(c.channels / c.lanes);
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_split_latency() { return std::make_unique<SplitLatency>(); }
}  // namespace hls4pc::timing
