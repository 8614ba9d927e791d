// Residual add (PointMLP's skip connection, spec section 4; not in the published library):
// two streams of SIMD lanes a word, C/SIMD words a pixel, read in lock step;
// per value out = Q_Out(a + b), the sum exact. See docs/stages/add.md.
#pragma once

#include <cstdint>
#include <string>

#include "fixed/format.hpp"
#include "kernels/arith_common.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

struct AddConfig {
    int channels = 64;  // NumChannels: values a pixel (both inputs and the output)
    int simd = 1;       // SIMDWidth (PECount in FINN's AddStreams): lanes a word, divides channels
    fx::Format input_a = library_format(8, 1);  // In1Precision, In1IntPrecision (the main path)
    fx::Format input_b = library_format(8, 1);  // In2Precision, In2IntPrecision (the bypass)
    fx::Format output = library_format(8, 1);   // OutputPrecision, OutputIntPrecision

    int fold() const { return channels / simd; }  // words a pixel
    void validate(const std::string& layer = "") const;
};

struct AddCounters {
    std::uint64_t output = 0;  // Q_Out(a + b)
    OverflowCounts overflows() const;
};

// a, b: pixels x channels raws of input_a / input_b (same size); out: same shape in output.
Frame residual_add(const AddConfig& cfg, const Frame& a, const Frame& b, AddCounters* counters = nullptr);

}  // namespace hls4pc::kernels
