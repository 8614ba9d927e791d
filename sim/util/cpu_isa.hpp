// Which instruction-set extensions the simulator's exact integer kernels may use: what the
// CPU has (cpuid), capped by the environment variable HLS4PC_MAX_CPU_ISA (as oneDNN's
// ONEDNN_MAX_CPU_ISA), so that one machine can run, and a user can measure, the path another
// CPU kind would take. The rest of the library is compiled for x86-64-v3 (AVX2).
#pragma once

#include <string>

namespace hls4pc::util {

enum class CpuIsa {
    Avx2 = 0,        // the build's baseline: the int16 MVAU kernel (vpmaddwd)
    Avx512Vnni = 1,  // AVX-512 F + BW + VNNI: the int8 MVAU kernel (vpdpbusd)
};

// HLS4PC_MAX_CPU_ISA values: "avx2", "avx512_vnni"; unset or empty: no cap. "none" turns
// the integer kernels off (the float GEMM paths).
// True when kernels may use `isa`: the CPU has it and the cap allows it. An unknown value of
// HLS4PC_MAX_CPU_ISA is an InputError naming it and the values expected.
bool isa_usable(CpuIsa isa);
// True when the CPU itself has `isa` (cap ignored).
bool cpu_has(CpuIsa isa);
// For reports: "cpu AMD EPYC; has avx2 avx512_vnni; kernels use avx512_vnni" (with the cap
// when set: "...; HLS4PC_MAX_CPU_ISA=avx2, kernels use avx2").
std::string cpu_summary();

}  // namespace hls4pc::util
