#include "systemc/fifo_channel.hpp"

#include <algorithm>

namespace hls4pc::systemc {

FifoChannel::FifoChannel(std::string name, int words_per_token, std::uint64_t depth_words)
    : name_(std::move(name)), words_per_token_(words_per_token), depth_(depth_words) {}

void FifoChannel::write(std::uint32_t frame, const std::int64_t* values, std::size_t n, Activity& writer) {
    if (!fits()) {
        writer.set(StageState::StallOut, this);
        ++writers_waiting_;
        while (!fits()) sc_core::wait(read_);
        --writers_waiting_;
    }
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
    if (readers_waiting_) written_.notify(sc_core::SC_ZERO_TIME);
}

TokenInfo FifoChannel::read(Activity& reader, StageState waiting_state, kernels::Frame* values_out) {
    if (tokens_.empty()) {
        reader.set(waiting_state, this);
        ++readers_waiting_;
        while (tokens_.empty()) sc_core::wait(written_);
        --readers_waiting_;
    }
    const TokenInfo t = tokens_.front();
    tokens_.pop_front(1, nullptr);
    values_.pop_front(t.values, values_out);
    occupancy_ -= (std::uint64_t)words_per_token_;
    traced();
    if (writers_waiting_) read_.notify(sc_core::SC_ZERO_TIME);
    return t;
}

}  // namespace hls4pc::systemc
