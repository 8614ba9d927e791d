#include "util/cpu_isa.hpp"

#include <cstdlib>
#include <fstream>

#include "util/error.hpp"

namespace hls4pc::util {

namespace {

// -1: no cap; 0..1: the highest CpuIsa allowed; -2: "none" (no integer kernel).
int cap_from_env() {
    const char* v = std::getenv("HLS4PC_MAX_CPU_ISA");
    if (!v || !*v) return -1;
    const std::string s = v;
    if (s == "none") return -2;
    if (s == "avx2") return (int)CpuIsa::Avx2;
    if (s == "avx512_vnni") return (int)CpuIsa::Avx512Vnni;
    throw InputError("environment variable HLS4PC_MAX_CPU_ISA: '" + s +
                     "' is not an ISA; expected avx2, avx512_vnni or none (or unset)");
}

int cap() {
    static const int c = cap_from_env();
    return c;
}

std::string model_name() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            const auto k = line.find(':');
            return k == std::string::npos ? line : line.substr(k + 2);
        }
    return "unknown";
}

const char* name(CpuIsa isa) { return isa == CpuIsa::Avx2 ? "avx2" : "avx512_vnni"; }

}  // namespace

bool cpu_has(CpuIsa isa) {
    switch (isa) {
        case CpuIsa::Avx2: return __builtin_cpu_supports("avx2");
        case CpuIsa::Avx512Vnni:
            return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                   __builtin_cpu_supports("avx512vnni");
    }
    return false;
}

bool isa_usable(CpuIsa isa) {
    const int c = cap();
    return cpu_has(isa) && c != -2 && (c == -1 || (int)isa <= c);
}

std::string cpu_summary() {
    std::string s = "cpu " + model_name() + "; has";
    bool any = false;
    for (CpuIsa i : {CpuIsa::Avx2, CpuIsa::Avx512Vnni})
        if (cpu_has(i)) {
            s += std::string(" ") + name(i);
            any = true;
        }
    if (!any) s += " neither avx2 nor avx512_vnni";
    const char* v = std::getenv("HLS4PC_MAX_CPU_ISA");
    s += "; ";
    if (v && *v) s += std::string("HLS4PC_MAX_CPU_ISA=") + v + ", ";
    std::string use = "the float GEMM only";
    for (CpuIsa i : {CpuIsa::Avx2, CpuIsa::Avx512Vnni})
        if (isa_usable(i)) use = name(i);
    return s + "kernels use " + use;
}

}  // namespace hls4pc::util
