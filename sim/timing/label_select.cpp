// Label select: reads the NumClasses/PE score words of a vector, one a cycle, then writes
// the label.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class LabelSelectLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"read loop: NumClasses/PE score words, one a cycle, at II (latency.ii)",
                "then the label word; pipeline depth (latency.depth) once a frame"};
    }
    FrameSchedule schedule(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::LabelSelectConfig>(n.config);
        const std::uint64_t words = (std::uint64_t)c.words_in();
        return pixelwise_schedule(n.pixels_in, words * effective_ii(n.latency, words), 1, 1,
                                  (std::uint64_t)n.latency.depth);
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_label_select_latency() { return std::make_unique<LabelSelectLatency>(); }
}  // namespace hls4pc::timing
