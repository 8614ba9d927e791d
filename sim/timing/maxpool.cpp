// Max-pool over windows of pixels (the neighbour max, window K, and the global max, window
// G). The library's MaxPool1D pipelines its pixels*SF loop at II = SF (spec section 8), so
// by default (latency_defaults: maxpool ii: fold) a pixel costs SF*SF cycles; `ii: 1` gives
// the evidently intended SF cycles. The output word leaves after the window's last pixel.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class MaxPoolLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"window loop: pixels_in/window trips; pixel loop: window pixels, each C/SIMD words at II (the library pipelines at II = SF: latency.ii \"fold\")",
                "one output pixel (C/SIMD words) after the window's last pixel",
                "pipeline depth (latency.depth) once a frame"};
    }
    FrameSchedule schedule(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::MaxPoolConfig>(n.config);
        const std::uint64_t fold = (std::uint64_t)c.fold();
        const std::uint64_t per_pixel = fold * effective_ii(n.latency, fold);
        FrameSchedule f;
        Phase ph;
        ph.repeat = n.pixels_in / (std::uint64_t)c.window;
        if (c.window > 1) {
            Step head;
            head.count = (std::uint64_t)c.window - 1;
            head.cycles = per_pixel;
            head.reads[0] = 1;
            ph.body.push_back(head);
        }
        Step last;
        last.cycles = per_pixel;
        last.reads[0] = 1;
        last.writes[0] = 1;
        ph.body.push_back(last);
        f.phases.push_back(ph);
        f.fill_cycles = (std::uint64_t)n.latency.depth;
        if (n.latency.ii_fold && fold > 1)
            f.notes.push_back("II = SF = " + std::to_string(fold) +
                              " as the library's MaxPool1D pipelines it (SF*SF cycles a pixel); "
                              "latency.maxpool.ii: 1 models the intended II 1");
        return f;
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_maxpool_latency() { return std::make_unique<MaxPoolLatency>(); }
}  // namespace hls4pc::timing
