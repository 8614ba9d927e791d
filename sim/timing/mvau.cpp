// MVAU (spec section 8): per pixel NF*SF iterations at II (the conv buffer re-emits the SF
// input words once per neuron fold, so the MAC is busy NF*SF cycles a pixel); the pipeline
// depth once a frame. The FC layer is the same loop over its one vector.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class MvauLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"pixel loop: pixels_in trips (FC: one vector a frame)",
                "fold loop: NF*SF trips a pixel (the conv buffer re-emits the SF input words once per neuron fold), at II (latency.ii; \"fold\" = SF)",
                "pipeline depth (latency.depth) once a frame"};
    }
    FrameSchedule schedule(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::MvauConfig>(n.config);
        const std::uint64_t iters = (std::uint64_t)c.neuron_fold() * c.synapse_fold();
        return pixelwise_schedule(n.pixels_in, iters * effective_ii(n.latency, (std::uint64_t)c.synapse_fold()), 1, 1,
                                  (std::uint64_t)n.latency.depth);
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_mvau_latency() { return std::make_unique<MvauLatency>(); }
}  // namespace hls4pc::timing
