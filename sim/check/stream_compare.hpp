// Word-by-word, lane-by-lane comparison of two dumped streams: the core of `crosscheck`.
// Lanes are compared as raw bits (bit-exact means identical bits); the lane format is used
// only to show values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fixed/packed_stream.hpp"

namespace hls4pc::check {

struct LaneMismatch {
    std::size_t word = 0;
    int lane = 0;
    std::uint64_t expected_bits = 0;
    std::uint64_t actual_bits = 0;
};

struct StreamComparison {
    std::size_t expected_words = 0;
    std::size_t actual_words = 0;
    std::size_t words_compared = 0;        // min of the two lengths
    std::uint64_t lanes_compared = 0;
    std::uint64_t mismatching_lanes = 0;
    std::uint64_t mismatching_words = 0;
    std::vector<LaneMismatch> first;       // the first `keep` mismatches, in stream order

    bool length_differs() const { return expected_words != actual_words; }
    bool identical() const { return mismatching_lanes == 0 && !length_differs(); }
};

// Both streams must have the same lane count and width (the caller reads them so).
StreamComparison compare_streams(const fx::PackedStream& expected, const fx::PackedStream& actual,
                                 std::size_t keep = 10);

}  // namespace hls4pc::check
