// Requantize (the simulator's glue, issue 16): the library's MVAUs convert into Output_t with
// RND_ZERO/WRAP only (spec section 10), so a layer whose output format has other modes
// emits its accumulator and this stage converts: per value out = Q_Out(x), SIMD (= the
// MVAU's PE) lanes a word, channels/SIMD words a pixel. See docs/stages/requant.md.
#pragma once

#include <cstdint>
#include <string>

#include "fixed/format.hpp"
#include "kernels/arith_common.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

struct RequantConfig {
    int channels = 64;  // values a pixel
    int simd = 1;       // lanes a word (the MVAU's PE), divides channels
    fx::Format input;   // the MVAU's accumulator format (RND_ZERO/WRAP)
    fx::Format output;  // the wanted output format, with its own quantization/overflow modes
    int fold() const { return channels / simd; }         // words a pixel
    void validate(const std::string& layer = "") const;  // "SIMDWidth 3 does not divide IFMChannels 64"
};

struct RequantCounters {
    std::uint64_t output = 0;  // Q_Out(x) overflowed
    OverflowCounts overflows() const;
};

// in: pixels x channels raws of cfg.input; out: the same shape in cfg.output.
Frame requant(const RequantConfig& cfg, const Frame& in, RequantCounters* counters = nullptr);
// The same into `out` (resized; its capacity is reused; `out` may be `in`).
void requant(const RequantConfig& cfg, const Frame& in, Frame& out, RequantCounters* counters = nullptr);

}  // namespace hls4pc::kernels
