#include "systemc/fifo_channel.hpp"

#include <algorithm>

namespace hls4pc::systemc {

FifoChannel::FifoChannel(std::string name, int words_per_token, std::uint64_t depth_words)
    : name_(std::move(name)), words_per_token_(words_per_token), depth_(depth_words) {}

bool FifoChannel::room(Activity& writer) {
    if (fits()) {
        writer_waiting_ = false;
        return true;
    }
    if (!writer_waiting_) writer.set(StageState::StallOut, this);
    writer_waiting_ = true;
    sc_core::next_trigger(read_);
    return false;
}

kernels::Frame FifoChannel::spare() {
    if (spare_.empty()) return {};
    kernels::Frame f = std::move(spare_.back());
    spare_.pop_back();
    return f;
}

void FifoChannel::flush_tap() {
    if (!tap_open_) return;
    tap_open_ = false;
    tap_sink_->stream_cycles(tap_frame_, tap_channel_, tap_first_cycle_, tap_last_cycle_);
    tap_sink_->stream_done(tap_frame_, tap_channel_, std::move(tap_values_));
    tap_values_ = kernels::Frame();
}

void FifoChannel::enqueue(std::uint32_t frame, kernels::Frame&& values) {
    if (tap_sink_) {
        if (tap_open_ && frame != tap_frame_) flush_tap();
        if (frame < tap_frames_kept_) {
            if (!tap_open_) tap_first_cycle_ = now_cycles();
            tap_last_cycle_ = now_cycles();
            tap_open_ = true;
            tap_frame_ = frame;
            tap_values_.insert(tap_values_.end(), values.begin(), values.end());
        }
    }
    tokens_.push_back(std::move(values));
    occupancy_ += (std::uint64_t)words_per_token_;
    words_written_ += (std::uint64_t)words_per_token_;
    max_occupancy_ = std::max(max_occupancy_, occupancy_);
    traced();
    if (reader_waiting_) written_.notify(sc_core::SC_ZERO_TIME);
}

bool FifoChannel::try_write(std::uint32_t frame, const std::int64_t* values, std::size_t n, Activity& writer) {
    if (!room(writer)) return false;
    kernels::Frame f = spare();
    f.assign(values, values + n);
    enqueue(frame, std::move(f));
    return true;
}

bool FifoChannel::try_write(std::uint32_t frame, kernels::Frame& values, Activity& writer) {
    if (!room(writer)) return false;
    kernels::Frame f = spare();
    f.swap(values);
    enqueue(frame, std::move(f));
    return true;
}

bool FifoChannel::try_read(Activity& reader, StageState waiting_state, kernels::Frame* values_out) {
    if (tokens_.empty()) {
        if (!reader_waiting_) reader.set(waiting_state, this);
        reader_waiting_ = true;
        sc_core::next_trigger(written_);
        return false;
    }
    reader_waiting_ = false;
    kernels::Frame& t = tokens_.front();
    if (values_out && values_out->empty()) t.swap(*values_out);
    else if (values_out) values_out->insert(values_out->end(), t.begin(), t.end());
    t.clear();
    spare_.push_back(std::move(t));
    tokens_.pop_front();
    occupancy_ -= (std::uint64_t)words_per_token_;
    traced();
    if (writer_waiting_) read_.notify(sc_core::SC_ZERO_TIME);
    return true;
}

}  // namespace hls4pc::systemc
