// Where a run hands each channel's values of a frame, once the channel has carried the frame
// whole. Dumps are written as the run goes (check::DumpWriter), so a run of N frames holds
// the frames in flight, never all N (docs/robustness.md, "Memory").
#pragma once

#include <cstddef>
#include <cstdint>

#include "kernels/kernel_common.hpp"

namespace hls4pc::graph {

class StreamSink {
public:
    virtual ~StreamSink() = default;
    // Graph channel `channel`'s values of frame `frame` in stream order, each (frame, channel)
    // once; frames of one channel arrive in order, channels in any order. Called from inside
    // a SystemC process too, so it must not throw: a sink keeps its failure for later.
    virtual void stream_done(std::uint64_t frame, std::size_t channel, kernels::Frame&& values) noexcept = 0;
    // The cycles of the channel's first and last token of the frame (SystemC runs, just
    // before stream_done; a token is written when its pixel's last word is). The functional
    // path has no cycles and never calls it.
    virtual void stream_cycles(std::uint64_t /*frame*/, std::size_t /*channel*/, std::uint64_t /*first*/,
                               std::uint64_t /*last*/) noexcept {}
};

}  // namespace hls4pc::graph
