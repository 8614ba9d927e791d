#include "systemc/fifo_channel.hpp"

#include <algorithm>

namespace hls4pc::systemc {

FifoChannel::FifoChannel(std::string name, int words_per_token, std::uint64_t depth_words)
    : name_(std::move(name)), words_per_token_(words_per_token), depth_(depth_words) {}

bool FifoChannel::try_write(std::uint32_t frame, const std::int64_t* values, std::size_t n, Activity& writer) {
    if (!fits()) {
        if (!writer_waiting_) writer.set(StageState::StallOut, this);
        writer_waiting_ = true;
        sc_core::next_trigger(read_);
        return false;
    }
    writer_waiting_ = false;
    if (tap_ && frame < tap_frames_kept_) {
        if (tap_->size() <= frame) tap_->resize(frame + 1);
        auto& f = (*tap_)[frame];
        f.insert(f.end(), values, values + n);
    }
    values_.push_back(values, n);
    tokens_.push_back(TokenInfo{frame, (std::uint32_t)n});
    occupancy_ += (std::uint64_t)words_per_token_;
    words_written_ += (std::uint64_t)words_per_token_;
    max_occupancy_ = std::max(max_occupancy_, occupancy_);
    traced();
    if (reader_waiting_) written_.notify(sc_core::SC_ZERO_TIME);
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
    const TokenInfo t = tokens_.front();
    tokens_.pop_front(1, nullptr);
    values_.pop_front(t.values, values_out);
    occupancy_ -= (std::uint64_t)words_per_token_;
    traced();
    if (writer_waiting_) read_.notify(sc_core::SC_ZERO_TIME);
    return true;
}

}  // namespace hls4pc::systemc
