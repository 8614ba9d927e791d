// Residual add: one word of each input a cycle, C/SIMD words a pixel.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class AddLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"pixel loop: pixels_in trips; word loop: C/SIMD words, one word of each input a cycle at II (latency.ii)",
                "pipeline depth (latency.depth) once a frame"};
    }
    FrameSchedule schedule(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::AddConfig>(n.config);
        const std::uint64_t fold = (std::uint64_t)c.fold();
        return pixelwise_schedule(n.pixels_in, fold * effective_ii(n.latency, fold), 2, 1,
                                  (std::uint64_t)n.latency.depth);
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_add_latency() { return std::make_unique<AddLatency>(); }
}  // namespace hls4pc::timing
