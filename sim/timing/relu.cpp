// ReLU (spec section 8): C/SIMD words a pixel, one a cycle at II 1.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class ReluLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"pixel loop: pixels_in trips; word loop: C/SIMD words a pixel at II (latency.ii; \"fold\" = C/SIMD)",
                "pipeline depth (latency.depth) once a frame"};
    }
    FrameSchedule schedule(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::ReluConfig>(n.config);
        const std::uint64_t fold = (std::uint64_t)c.fold();
        return pixelwise_schedule(n.pixels_in, fold * effective_ii(n.latency, fold), 1, 1,
                                  (std::uint64_t)n.latency.depth);
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_relu_latency() { return std::make_unique<ReluLatency>(); }
}  // namespace hls4pc::timing
