// A stream of ap_uint<L*P> words (spec section 2): L lanes of P bits each, lane i in bits
// [i*P, (i+1)*P). Words are stored as little-endian 64-bit limbs, contiguously, so a stream
// of any width (thousands of bits) is one flat allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hls4pc::fx {

class PackedStream {
public:
    PackedStream() = default;
    // Throws InputError unless 1 <= lane_bits <= 64 and lanes >= 1 and L*P <= 1<<20.
    PackedStream(int lanes, int lane_bits);

    int lanes() const { return lanes_; }
    int lane_bits() const { return lane_bits_; }
    int word_bits() const { return lanes_ * lane_bits_; }
    int limbs_per_word() const { return limbs_; }
    std::size_t size() const { return limbs_ ? data_.size() / (std::size_t)limbs_ : 0; }
    bool empty() const { return data_.empty(); }

    // Appends one all-zero word and returns its index.
    std::size_t append_zero_word();
    // Appends a word from its limbs (limbs_per_word() of them); bits above word_bits() must be 0.
    void append_word(const std::uint64_t* limbs);
    // Appends one word packed from `lanes()` raw lane values (each truncated to P bits).
    void append_lanes(const std::int64_t* raws);

    const std::uint64_t* word(std::size_t index) const { return data_.data() + index * limbs_; }
    std::uint64_t* word(std::size_t index) { return data_.data() + index * limbs_; }

    // The P bits of one lane, zero-extended.
    std::uint64_t lane_bits_of(std::size_t word_index, int lane) const;
    // The lane as a raw of a P-bit format: sign-extended when `is_signed`.
    std::int64_t lane(std::size_t word_index, int lane, bool is_signed) const;
    void set_lane(std::size_t word_index, int lane, std::int64_t raw);

    void reserve_words(std::size_t n) { data_.reserve(n * (std::size_t)limbs_); }
    bool operator==(const PackedStream& o) const {
        return lanes_ == o.lanes_ && lane_bits_ == o.lane_bits_ && data_ == o.data_;
    }

private:
    int lanes_ = 0;
    int lane_bits_ = 0;
    int limbs_ = 0;
    std::vector<std::uint64_t> data_;
};

}  // namespace hls4pc::fx
