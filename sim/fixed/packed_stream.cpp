#include "fixed/packed_stream.hpp"

#include <string>

#include "util/error.hpp"

namespace hls4pc::fx {

namespace {
constexpr int kMaxWordBits = 1 << 20;

inline std::uint64_t low_mask(int bits) {
    return bits >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << bits) - 1;
}
}  // namespace

PackedStream::PackedStream(int lanes, int lane_bits) : lanes_(lanes), lane_bits_(lane_bits) {
    if (lane_bits < 1 || lane_bits > 64)
        throw_bad_value("stream lane width", std::to_string(lane_bits), "1..64 bits");
    if (lanes < 1)
        throw_bad_value("stream lanes", std::to_string(lanes), "at least 1 lane a word");
    if ((long long)lanes * lane_bits > kMaxWordBits)
        throw_bad_value("stream word width (lanes x lane bits)",
                        std::to_string(lanes) + " x " + std::to_string(lane_bits) + " = " +
                            std::to_string((long long)lanes * lane_bits) + " bits",
                        "at most " + std::to_string(kMaxWordBits) + " bits a word");
    limbs_ = (lanes * lane_bits + 63) / 64;
}

std::size_t PackedStream::append_zero_word() {
    data_.resize(data_.size() + (std::size_t)limbs_, 0);
    return size() - 1;
}

void PackedStream::append_word(const std::uint64_t* limbs) {
    data_.insert(data_.end(), limbs, limbs + limbs_);
}

void PackedStream::append_lanes(const std::int64_t* raws) {
    const std::size_t w = append_zero_word();
    for (int l = 0; l < lanes_; ++l) set_lane(w, l, raws[l]);
}

std::uint64_t PackedStream::lane_bits_of(std::size_t word_index, int lane) const {
    const std::uint64_t* limbs = word(word_index);
    const int bit = lane * lane_bits_;
    const int limb = bit / 64, off = bit % 64;
    std::uint64_t v = limbs[limb] >> off;
    if (off + lane_bits_ > 64) v |= limbs[limb + 1] << (64 - off);
    return v & low_mask(lane_bits_);
}

std::int64_t PackedStream::lane(std::size_t word_index, int lane, bool is_signed) const {
    std::uint64_t v = lane_bits_of(word_index, lane);
    if (is_signed && lane_bits_ < 64 && ((v >> (lane_bits_ - 1)) & 1)) v |= ~low_mask(lane_bits_);
    return (std::int64_t)v;
}

void PackedStream::set_lane(std::size_t word_index, int lane, std::int64_t raw) {
    std::uint64_t* limbs = word(word_index);
    const std::uint64_t v = (std::uint64_t)raw & low_mask(lane_bits_);
    const int bit = lane * lane_bits_;
    const int limb = bit / 64, off = bit % 64;
    limbs[limb] = (limbs[limb] & ~(low_mask(lane_bits_) << off)) | (v << off);
    if (off + lane_bits_ > 64) {
        const int spill = off + lane_bits_ - 64;
        limbs[limb + 1] = (limbs[limb + 1] & ~low_mask(spill)) | (v >> (64 - off));
    }
}

}  // namespace hls4pc::fx
