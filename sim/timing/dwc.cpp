// Data-width converter (the simulator's, as FINN's StreamingDataWidthConverter_Batch): one
// loop of max(words in, words out) a pixel, PIPELINE II=1, reading or writing a word a cycle.
#include <algorithm>

#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class DwcLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"Loop 1 (the simulator's, FINN's StreamingDataWidthConverter_Batch): pixels_in x max(words in, words out), PIPELINE II=1",
                "ideal: the same trips at latency.ii, latency.depth once a frame"};
    }
    KernelLoops kernel_loops(const graph::StageNode& n) const override {
        KernelLoops k;
        k.function = "StreamingDataWidthConverter (simulator)";
        k.loops.push_back(pipelined_loop("convert", "Loop 1", "simulator stage: for (pixels x max(words in, out)) PIPELINE II=1",
                                         n.pixels_in * words(n), {{"in", 1}, {"out", 1}}, {}));
        return k;
    }
    std::uint64_t ideal_ii(const graph::StageNode& n) const override { return effective_ii(n.latency, words(n)); }

protected:
    FrameSchedule frame(const graph::StageNode& n, const LoopSchedule& s, bool ideal) const override {
        return one_loop_frame(n, s, "convert", words(n), 1, 1, ideal, ideal_ii(n));
    }

private:
    static std::uint64_t words(const graph::StageNode& n) {
        const auto& c = std::get<kernels::DwcConfig>(n.config);
        return (std::uint64_t)std::max(c.words_in_per_pixel(), c.words_out_per_pixel());
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_dwc_latency() { return std::make_unique<DwcLatency>(); }
}  // namespace hls4pc::timing
