// Internal to sim/kernels (used by mvau_engine.cpp): an exact int8 GEMM on AVX-512 VNNI,
// chosen at run time when the CPU has it (the library is built for x86-64-v3, so the
// kernel is compiled with a target attribute and called only after a CPU check).
//
// y[p][o] = sum_c x[p][c] * w[o][c] for 8-bit raws: the inputs travel as bytes u = x + bias
// (bias 128 for signed inputs, 0 for unsigned ones, so u is in [0, 255]), the weights as
// signed bytes; vpdpbusd adds four u*w products into each int32 lane, and the result is
// sum u*w - bias * sum_c w[o][c]. Every step is exact integer arithmetic as long as no
// int32 partial sum overflows: the caller checks that 255 * sum_c |w[o][c]| < 2^31 for
// every o (then every partial sum of u*w, in any order, is below 2^31 in magnitude, and so
// is the correction bias * sum w), which makes the result the exact sum of raw products.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hls4pc::kernels::detail {

// True when this CPU runs the kernel (AVX-512 F, BW and VNNI) and HLS4PC_MAX_CPU_ISA allows
// it (util/cpu_isa.hpp).
bool int8_gemm_supported();

struct Int8Gemm {
    int c_in = 0, c_out = 0;
    int k4 = 0;        // ceil(c_in / 4): groups of 4 input bytes
    int tiles = 0;     // ceil(c_out / 16): tiles of 16 output channels
    int x_bias = 0;    // 128 for signed inputs, 0 for unsigned
    std::vector<std::int8_t> w;        // [tile][k4][16 lanes][4 bytes], zero padded
    std::vector<std::int32_t> corr;    // x_bias * sum_c w[o][c], per o (tiles*16, padded 0)

    // m: c_out x c_in row-major raws, each in [-128, 127].
    void pack(const std::int64_t* m, int c_in, int c_out, bool signed_input);
    std::size_t x_stride() const { return (std::size_t)k4 * 4; }  // bytes a pixel of packed input
    // x: pixels rows of x_stride() bytes (u = raw + x_bias; the padding bytes may hold
    // anything: their weights are 0); y: pixels x c_out int32 (the exact sums).
    void run(const std::uint8_t* x, std::size_t pixels, std::int32_t* y) const;
};

}  // namespace hls4pc::kernels::detail
