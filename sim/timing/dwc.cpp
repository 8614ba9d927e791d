// Data-width converter (FINN's StreamingDataWidthConverter): a pixel takes as many cycles
// as the wider side has words (it reads one input word or writes one output word a cycle).
#include "timing/models.hpp"

#include <algorithm>

namespace hls4pc::timing {
namespace {
class DwcLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"pixel loop: pixels_in trips; per pixel max(words in, words out) cycles (one input word read or one output word written a cycle)",
                "pipeline depth (latency.depth) once a frame"};
    }
    FrameSchedule schedule(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::DwcConfig>(n.config);
        const std::uint64_t words =
            (std::uint64_t)std::max(c.words_in_per_pixel(), c.words_out_per_pixel());
        return pixelwise_schedule(n.pixels_in, words * effective_ii(n.latency, words), 1, 1,
                                  (std::uint64_t)n.latency.depth);
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_dwc_latency() { return std::make_unique<DwcLatency>(); }
}  // namespace hls4pc::timing
