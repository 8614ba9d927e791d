// The pipeline's ends: the source streams each cloud's point words (one word a cycle, a
// DMA at full rate, as soon as the first FIFO has room) and the sink takes every output
// word at once, noting when each frame started and finished. SC_METHODs, as the stages
// (stage_module.hpp says why): each call goes on from where the last one waited.
#pragma once

#include <systemc>

#include <vector>

#include "systemc/activity.hpp"
#include "systemc/fifo_channel.hpp"
#include "systemc/schedule_cursor.hpp"
#include "systemc/sim_result.hpp"
#include "timing/latency_model.hpp"

namespace hls4pc::systemc {

class SourceModule : public sc_core::sc_module {
public:
    SC_HAS_PROCESS(SourceModule);
    // clouds: frames of N*3 raws; empty clouds = timing only (`frames` tokens-only frames).
    SourceModule(const sc_core::sc_module_name& name, timing::FrameSchedule schedule, FifoChannel* out,
                 const std::vector<kernels::Frame>* clouds, std::uint64_t frames, std::vector<FrameTiming>* timing);
    Activity& activity() { return activity_; }

private:
    void resume();
    timing::FrameSchedule schedule_;
    ScheduleCursor at_;
    FifoChannel* out_;
    const std::vector<kernels::Frame>* clouds_;
    std::uint64_t frames_;
    std::vector<FrameTiming>* timing_;
    Activity activity_;
    std::uint64_t frame_ = 0;
    std::size_t next_value_ = 0;  // in the frame's cloud
    std::uint64_t written_ = 0;   // tokens of the frame
    bool busy_done_ = false;      // the current step's cycles are over; its write is due
};

class SinkModule : public sc_core::sc_module {
public:
    SC_HAS_PROCESS(SinkModule);
    SinkModule(const sc_core::sc_module_name& name, FifoChannel* in, std::uint64_t tokens_per_frame,
               std::uint64_t frames, std::vector<FrameTiming>* timing);
    Activity& activity() { return activity_; }
    std::uint64_t frames_done() const { return frames_done_; }

private:
    void resume();
    FifoChannel* in_;
    std::uint64_t tokens_per_frame_, frames_;
    std::vector<FrameTiming>* timing_;
    Activity activity_;
    std::uint64_t frames_done_ = 0;
    std::uint64_t token_ = 0;  // of the current frame
    kernels::Frame first_;     // the frame's first token (the predicted label)
};

}  // namespace hls4pc::systemc
