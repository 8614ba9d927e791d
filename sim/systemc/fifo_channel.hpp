// A FIFO channel between two modules. Data moves in tokens (a pixel, channels/lanes words)
// so that a frame costs a few SystemC events a pixel instead of one a word, while the
// occupancy is still accounted in words against a depth in words: a write waits until the
// token fits. A token larger than the whole depth enters an empty FIFO (the words would
// stream through one by one in hardware): depths are resolved to a token, no finer.
#pragma once

#include <systemc>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "graph/stream_sink.hpp"
#include "kernels/kernel_common.hpp"
#include "systemc/activity.hpp"
#include "systemc/occupancy_profile.hpp"
#include "trace/vcd_writer.hpp"

namespace hls4pc::systemc {

class FifoChannel {
public:
    // depth_words 0 = unbounded.
    FifoChannel(std::string name, int words_per_token, std::uint64_t depth_words);

    // For the SC_METHOD modules, which cannot block: when the token fits, enqueues one token
    // of frame `frame` with the n values at `values` (copied) and returns true; when the FIFO
    // is full, marks the writer stalled on output, makes the calling process wait for a
    // read (next_trigger) and returns false: the process returns and tries again when it
    // is triggered. The same waits, in the same order, as a blocking write in a thread.
    bool try_write(std::uint32_t frame, const std::int64_t* values, std::size_t n, Activity& writer);
    // The same with a token that is all of *values: the buffer itself is queued (no copy)
    // and *values left an empty recycled buffer.
    bool try_write(std::uint32_t frame, kernels::Frame& values, Activity& writer);
    // Likewise: dequeues the oldest token (its values appended to *values_out, dropped when
    // it is nullptr; an empty *values_out takes the token's buffer itself) and returns
    // true; when empty, marks the reader `waiting_state` on this FIFO, waits for a write
    // and returns false.
    bool try_read(Activity& reader, StageState waiting_state, kernels::Frame* values_out);

    const std::string& name() const { return name_; }
    std::uint64_t occupancy() const { return occupancy_; }
    std::uint64_t depth() const { return depth_; }
    std::uint64_t max_occupancy() const { return max_occupancy_; }
    std::uint64_t words_written() const { return words_written_; }
    int words_per_token() const { return words_per_token_; }
    OccupancyTrace occupancy_trace(std::uint64_t end_cycle) { return profile_.finish(end_cycle); }
    // The trace's value at cycle n: the most words the FIFO held during cycle n, as
    // max_occupancy counts them (a token written and read in one cycle shows for that
    // cycle, where the occupancy at the cycle's end is 0), then from the next cycle on
    // what it held at the end. trace_end(): that last step after the last cycle.
    void trace(trace::VcdWriter* vcd, int var) {
        vcd_ = vcd;
        vcd_var_ = var;
        trace_cycle_ = now_cycles();
        trace_peak_ = trace_last_ = occupancy_;
    }
    void trace_end() {
        if (vcd_ && trace_last_ != trace_peak_) vcd_->change(trace_cycle_ + 1, vcd_var_, trace_last_);
    }
    // Hand `sink` a copy of the values of each frame below `frames_kept` (as graph channel
    // `channel`), each once the channel has carried it whole: when the next frame's first
    // token comes, or at flush_tap() after the run. At most one frame's values are held.
    void tap(graph::StreamSink* sink, std::size_t channel, std::uint64_t frames_kept) {
        tap_sink_ = sink;
        tap_channel_ = channel;
        tap_frames_kept_ = frames_kept;
    }
    void flush_tap();

private:
    bool fits() const { return occupancy_ == 0 || depth_ == 0 || occupancy_ + (std::uint64_t)words_per_token_ <= depth_; }
    bool room(Activity& writer);  // fits(), or the writer waits
    void enqueue(std::uint32_t frame, kernels::Frame&& values);
    kernels::Frame spare();       // an empty buffer, recycled when one is
    void traced() {
        const std::uint64_t t = now_cycles();
        profile_.change(t, occupancy_);
        if (!vcd_) return;
        if (t != trace_cycle_) {  // a new cycle: the last one's end value from the cycle after it
            if (trace_last_ != trace_peak_ && trace_cycle_ + 1 < t) vcd_->change(trace_cycle_ + 1, vcd_var_, trace_last_);
            trace_cycle_ = t;
            trace_peak_ = trace_last_;  // what the cycle started with
        }
        trace_peak_ = std::max(trace_peak_, occupancy_);
        trace_last_ = occupancy_;
        vcd_->change(t, vcd_var_, trace_peak_);
    }
    std::string name_;
    int words_per_token_;
    std::uint64_t depth_;
    // The queued tokens' values, oldest first (empty in timing-only runs). A buffer a token,
    // handed on whole where the writer's token is a whole buffer and the reader has no
    // values pending (a pixel-wise stage's step): the values are then never copied. Read
    // tokens' buffers are kept for the next writes (spare_), so a warm channel allocates
    // a buffer only to hold more tokens than it has held before.
    std::deque<kernels::Frame> tokens_;
    std::vector<kernels::Frame> spare_;
    // The writer (reader) waits for a read (write): the events are notified only then (a
    // notification nobody waits for wakes nobody; a process that starts waiting later
    // checks its condition first, so no wake-up is ever lost). One writer, one reader.
    bool writer_waiting_ = false, reader_waiting_ = false;
    std::uint64_t occupancy_ = 0, max_occupancy_ = 0, words_written_ = 0;
    sc_core::sc_event written_, read_;
    OccupancyProfile profile_;
    trace::VcdWriter* vcd_ = nullptr;
    int vcd_var_ = -1;
    std::uint64_t trace_cycle_ = 0, trace_peak_ = 0, trace_last_ = 0;  // traced(): this cycle's peak, its last value
    graph::StreamSink* tap_sink_ = nullptr;
    std::size_t tap_channel_ = 0;
    std::uint64_t tap_frames_kept_ = 0;
    bool tap_open_ = false;  // tap_values_ holds frame tap_frame_
    std::uint32_t tap_frame_ = 0;
    std::uint64_t tap_first_cycle_ = 0, tap_last_cycle_ = 0;  // of tap_frame_'s tokens
    kernels::Frame tap_values_;
};

}  // namespace hls4pc::systemc
