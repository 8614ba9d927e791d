// Requantize (the simulator's glue for the library's RND_ZERO/WRAP-only MVAU outputs): one
// loop over pixels x C/SIMD words, PIPELINE II=1, a word's SIMD lanes converted in parallel.
// A lane's conversion: a rounding adder on the kept bits where it rounds (AP_TRN is wiring),
// a range compare and a saturating select where it overflows under a SAT mode (AP_WRAP is
// wiring).
#include <algorithm>

#include "fixed/library_modes.hpp"
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {

// The operator chain of one lane's Q_Out(x).
std::vector<Op> conversion_chain(const kernels::RequantConfig& c) {
    std::vector<Op> ops;
    const int dropped = c.input.frac_bits() - c.output.frac_bits();
    const int kept = std::max(1, c.input.width - std::max(0, dropped));
    if (fx::conversion_rounds(c.input, c.output) && c.output.quant != fx::Quant::TRN) ops.push_back({"add", kept});
    if (fx::conversion_overflows(c.input, c.output) && c.output.overflow != fx::Overflow::WRAP) {
        ops.push_back({"compare", kept});
        ops.push_back({"select", c.output.width});
    }
    return ops;
}

class RequantLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"Loop 1 (the simulator's glue): pixels_in x C/SIMD words, PIPELINE II=1; a word's SIMD lanes converted "
                "in parallel (rounding adder where it rounds, compare + select where it saturates)",
                "ideal: pixels_in x C/SIMD at latency.ii (\"fold\" = C/SIMD), latency.depth once a frame"};
    }
    KernelLoops kernel_loops(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::RequantConfig>(n.config);
        KernelLoops k;
        k.function = "Requant (simulator glue)";
        k.loops.push_back(pipelined_loop("requant", "Loop 1", "simulator glue: for (pixels x C/SIMD) PIPELINE II=1",
                                         n.pixels_in * (std::uint64_t)c.fold(), {{"in", 1}, {"out", 1}},
                                         conversion_chain(c)));
        return k;
    }
    std::uint64_t ideal_ii(const graph::StageNode& n) const override {
        return effective_ii(n.latency, (std::uint64_t)std::get<kernels::RequantConfig>(n.config).fold());
    }

protected:
    FrameSchedule frame(const graph::StageNode& n, const LoopSchedule& s, bool ideal) const override {
        const auto& c = std::get<kernels::RequantConfig>(n.config);
        return one_loop_frame(n, s, "requant", (std::uint64_t)c.fold(), 1, 1, ideal, ideal_ii(n));
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_requant_latency() { return std::make_unique<RequantLatency>(); }
}  // namespace hls4pc::timing
