// Label select (the simulator's, as FINN's LabelSelect_Batch): one loop over the
// NumClasses/PE score words, PIPELINE II=1; the running maximum is the loop-carried chain
// (PE compare/selects a word).
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class LabelSelectLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"Loop 1 (the simulator's, FINN's LabelSelect_Batch): NumClasses/PE score words, PIPELINE II=1; the running maximum (PE compare/selects) is carried",
                "then the label word; ideal: the words at latency.ii, latency.depth once a frame"};
    }
    KernelLoops kernel_loops(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::LabelSelectConfig>(n.config);
        KernelLoops k;
        k.function = "LabelSelect (simulator)";
        const std::vector<Op> chain{{"compare", c.input.width, (std::uint32_t)c.pe}, {"select", c.input.width, (std::uint32_t)c.pe}};
        LoopSpec l = pipelined_loop("select", "Loop 1", "simulator stage: for (NumClasses/PE) PIPELINE II=1",
                                    n.pixels_in * (std::uint64_t)c.words_in(), {{"in", 1}}, chain);
        l.recurrence = chain;
        k.loops.push_back(l);
        return k;
    }
    std::uint64_t ideal_ii(const graph::StageNode& n) const override {
        return effective_ii(n.latency, (std::uint64_t)std::get<kernels::LabelSelectConfig>(n.config).words_in());
    }

protected:
    FrameSchedule frame(const graph::StageNode& n, const LoopSchedule& s, bool ideal) const override {
        const auto& c = std::get<kernels::LabelSelectConfig>(n.config);
        return one_loop_frame(n, s, "select", (std::uint64_t)c.words_in(), 1, 1, ideal, ideal_ii(n));
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_label_select_latency() { return std::make_unique<LabelSelectLatency>(); }
}  // namespace hls4pc::timing
