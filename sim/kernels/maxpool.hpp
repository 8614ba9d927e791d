// Max-pooling over pixels (spec section 4), SIMD lanes a word, C/SIMD words a pixel.
//
// (a) maxpool_pairwise: the library's MaxPool1D (kernel 2, stride 2; the library ignores its
//     KernelDim/Stride parameters). Pixels are taken in pairs (2j, 2j+1): the first pixel's
//     words are buffered, the second's compared lane by lane, out = (new > buffered) ? new :
//     buffered, converted to the output format. The output uses the intended lane packing
//     (lane i at i*OutputPrecision); the library packs at input-width offsets when the
//     precisions differ (spec section 10). An odd trailing pixel is buffered and never
//     emitted, as in the library (reported in `unpaired_pixels`).
// (b) maxpool_windowed: max over each run of `window` consecutive pixels (neighbour
//     reduction with window = K, global max with window = number of pixels), same
//     comparison: m = first pixel; m = (new > m) ? new : m; out = Q_Out(m).
// A chain of m pairwise pools equals one windowed pool of window 2^m when the intermediate
// pools keep the input format (or more generally when every conversion is monotone, i.e.
// does not wrap), because max commutes with monotone conversions. See docs/stages/maxpool.md.
#pragma once

#include <cstdint>
#include <string>

#include "fixed/format.hpp"
#include "kernels/arith_common.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

struct MaxPoolConfig {
    int channels = 64;  // IFMChannels: values a pixel (= OFMChannels)
    int simd = 1;       // SIMDWidth: lanes a word, divides channels
    int window = 2;     // pixels reduced into one (maxpool_windowed only; MaxPool1D is always 2)
    fx::Format input = library_format(8, 1);   // InputPrecision, InputIntPrecision
    fx::Format output = library_format(8, 1);  // OutputPrecision, OutputIntPrecision

    int fold() const { return channels / simd; }  // words a pixel
    void validate(const std::string& layer = "") const;
};

struct MaxPoolCounters {
    std::uint64_t output = 0;           // Q_Out(max)
    std::uint64_t unpaired_pixels = 0;  // pairwise: a trailing odd pixel that was dropped
    OverflowCounts overflows() const;   // the conversions only ("output")
};

// in: pixels x channels raws of cfg.input; out: pixels/2 (rounded down) x channels.
Frame maxpool_pairwise(const MaxPoolConfig& cfg, const Frame& in, MaxPoolCounters* counters = nullptr);
// in: pixels x channels, pixels a multiple of cfg.window; out: pixels/window x channels.
Frame maxpool_windowed(const MaxPoolConfig& cfg, const Frame& in, MaxPoolCounters* counters = nullptr);
// The same into `out` (resized, capacity reused; must not be `in`).
void maxpool_windowed(const MaxPoolConfig& cfg, const Frame& in, Frame& out, MaxPoolCounters* counters = nullptr);

}  // namespace hls4pc::kernels
