// The functional path: a graph run frame by frame without timing, each stage's kernel on
// whole frames (the fast accuracy path). Same kernels, hence the same bits, as the SystemC
// run (a test checks it).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "functional/fused_mvau.hpp"
#include "functional/stage_kernel.hpp"
#include "graph/graph.hpp"

namespace hls4pc::functional {

struct Grouping {
    std::vector<std::int64_t> sampled, neighbours;  // per grouper, in stage order
};

struct FrameResult {
    std::int64_t predicted = -1;
    std::vector<Grouping> grouping;       // what each grouper sampled and gathered
    Frame scores;                        // the classifier's output raws (label select input)
    std::vector<StageCounters> counters;  // per stage, this frame
};

class FunctionalPipeline {
public:
    // fuse: run each MVAU with the requant (and ReLU) after it in one pass where that gives
    // the same bits (functional/fused_mvau.hpp); frames asked for their streams never fuse.
    // narrow: fused chains hand their outputs to the next chain's MVAU as bytes / int16s
    // where that gives the same bits (fused_mvau.hpp), not as int64 frames.
    explicit FunctionalPipeline(const graph::Graph& g, bool fuse = true, bool narrow = true);
    // Fused chains point at each other's engines: not copyable (moving keeps them in place).
    FunctionalPipeline(const FunctionalPipeline&) = delete;
    FunctionalPipeline& operator=(const FunctionalPipeline&) = delete;
    FunctionalPipeline(FunctionalPipeline&&) = default;
    // points: N x 3 raws of the point format. `streams`, when given, receives every
    // channel's values of this frame (index = channel id; for dumps).
    FrameResult run_frame(const Frame& points, std::vector<Frame>* streams = nullptr);

    std::size_t fused_chains() const { return fused_count_; }
    std::size_t narrow_handoffs() const { return handoff_count_; }  // chains handing off narrow
    std::size_t pooled_chains() const {  // chains that apply the max-pool after them
        std::size_t n = 0;
        for (const auto& f : fused_) n += f && f->pooled();
        return n;
    }
    // Fused chains whose MVAU reads a grouper's rows (and shares their halves).
    std::size_t grouped_chains() const {
        std::size_t n = 0;
        for (const auto& f : fused_) n += f && f->grouper_stage() >= 0;
        return n;
    }

private:
    Frame take_buffer(int channel);  // a pooled buffer for `channel`'s values, or an empty one
    StageKernel& kernel(std::size_t stage);  // made on first use

    const graph::Graph& g_;
    std::vector<std::unique_ptr<StageKernel>> kernels_;
    std::vector<std::optional<FusedMvau>> fused_;  // by first stage index
    std::size_t fused_count_ = 0;
    std::vector<int> handoff_to_;   // by first stage: the reader chain's first stage, or -1
    std::vector<bool> prepacked_;   // by first stage: its input comes by a narrow hand-off
    std::size_t handoff_count_ = 0;
    int last_grouper_ = -1;  // the stage whose grouping r.grouping.back() is, this frame
    std::vector<Frame> values_;  // the streams of the frame being run, by channel id
    std::vector<Frame> pool_;    // spare buffers (capacity kept), reused by later stages
};

// All clouds, over `threads` worker threads (one FunctionalPipeline each); results in order.
std::vector<FrameResult> run_functional(const graph::Graph& g, const std::vector<Frame>& clouds, int threads);

}  // namespace hls4pc::functional
