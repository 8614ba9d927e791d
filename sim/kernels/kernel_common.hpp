// What every stage kernel shares: frames as flat raw arrays, overflow counters, and the
// step between flat frames and packed stream words.
//
// A frame of P pixels x C channels is a flat std::vector<int64_t> in pixel-major,
// channel-minor order. Because lane 0 of a word holds the lowest channel, the words of a
// stream with L lanes (C/L words a pixel) flatten to exactly this order, so kernels never
// see words; pack()/unpack() convert at the boundary (dumps, SystemC tokens).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fixed/format.hpp"
#include "fixed/packed_stream.hpp"

namespace hls4pc::kernels {

using Frame = std::vector<std::int64_t>;

// How many values one conversion of a kernel wrapped or saturated in a frame.
struct OverflowCount {
    std::string conversion;  // e.g. "acc", "output", "mul"
    std::uint64_t count = 0;
};
using OverflowCounts = std::vector<OverflowCount>;

// Flat raws -> words of `lanes` lanes of `format.width` bits. values.size() must be a
// multiple of `lanes`.
fx::PackedStream pack(const Frame& values, int lanes, const fx::Format& format);
// Words -> flat raws (sign-extended when the format is signed).
Frame unpack(const fx::PackedStream& words, const fx::Format& format);

}  // namespace hls4pc::kernels
