// Internal to sim/kernels (used by mvau_engine.cpp): an exact int16 GEMM on AVX2
// (vpmaddwd), the integer path for CPUs without AVX-512 VNNI. Chosen at run time after a CPU
// check, like the VNNI kernel (kernels/mvau_int8.hpp).
//
// y[p][o] = sum_c x[p][c] * w[o][c] for raws that are int16s (inputs and weights up to 16
// bits signed, 15 unsigned): vpmaddwd multiplies int16 pairs and adds each pair's two
// products into an int32 lane, exactly unless both products are 2^30 (x = w = -32768); the
// lanes then add pair sums in int32. With X = max |x| over the input format's raws, every
// partial sum (a pair sum included, in any order) is at most X * sum_c |w[o][c]| in
// magnitude; the caller checks X * sum_c |w[o][c]| < 2^31 for every o, and then no int32
// step overflows and the result is the exact sum of raw products (the same integer as the
// float GEMM or the reference loop). No input offset is needed: the operands stay signed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hls4pc::kernels::detail {

// True when this CPU runs the kernel (AVX2) and HLS4PC_MAX_CPU_ISA allows it
// (util/cpu_isa.hpp).
bool int16_gemm_supported();

struct Int16Gemm {
    int c_in = 0, c_out = 0;
    int k2 = 0;     // ceil(c_in / 2): pairs of inputs
    int tiles = 0;  // ceil(c_out / 8): tiles of 8 output channels
    std::vector<std::int16_t> w;  // [tile][k2][8 lanes][2], zero padded

    // m: c_out x c_in row-major raws, each an int16.
    void pack(const std::int64_t* m, int c_in, int c_out);
    std::size_t x_stride() const { return (std::size_t)k2 * 2; }  // int16s a pixel of input
    // x: pixels rows of x_stride() int16s (the raws; a padding value may be anything: its
    // weights are 0); y: pixels x c_out int32 (the exact sums).
    void run(const std::int16_t* x, std::size_t pixels, std::int32_t* y) const;
};

}  // namespace hls4pc::kernels::detail
