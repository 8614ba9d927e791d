// DuplicateStreams: each input word is written to both outputs in the same cycle.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class SplitLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"pixel loop: pixels_in trips; per pixel C/lanes words, each read once and written to both outputs, II 1",
                "pipeline depth (latency.depth) once a frame"};
    }
    FrameSchedule schedule(const graph::StageNode& n) const override {
        const auto& c = std::get<graph::SplitConfig>(n.config);
        const std::uint64_t words = (std::uint64_t)(c.channels / c.lanes);
        return pixelwise_schedule(n.pixels_in, words * effective_ii(n.latency, words), 1, 2,
                                  (std::uint64_t)n.latency.depth);
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_split_latency() { return std::make_unique<SplitLatency>(); }
}  // namespace hls4pc::timing
