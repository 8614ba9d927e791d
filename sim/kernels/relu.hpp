// ReLU (library Relu1D, spec section 4): SIMD lanes a word, C/SIMD words a pixel;
// per value out = x < 0 ? 0 : Q_Out(x). See docs/stages/relu.md.
#pragma once

#include <cstdint>
#include <string>

#include "fixed/format.hpp"
#include "kernels/arith_common.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

struct ReluConfig {
    int channels = 64;  // IFMChannels: values a pixel
    int simd = 1;       // SIMDWidth: lanes a word, divides channels
    fx::Format input = library_format(8, 1);   // InputPrecision, InputIntPrecision
    fx::Format output = library_format(8, 1);  // OutputPrecision, OutputIntPrecision

    int fold() const { return channels / simd; }  // words a pixel
    void validate(const std::string& layer = "") const;  // "SIMDWidth 3 does not divide IFMChannels 64"
};

struct ReluCounters {
    std::uint64_t output = 0;  // Q_Out(x) for x >= 0
    OverflowCounts overflows() const;
};

// in: pixels x channels raws of cfg.input; out: the same shape in cfg.output.
Frame relu(const ReluConfig& cfg, const Frame& in, ReluCounters* counters = nullptr);
// The same into `out` (resized; its capacity is reused; `out` may be `in`).
void relu(const ReluConfig& cfg, const Frame& in, Frame& out, ReluCounters* counters = nullptr);

}  // namespace hls4pc::kernels
