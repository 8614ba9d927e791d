// FIFOs (hls::stream channels): HLS binds a FIFO by its depth *and* width (Vitis HLS
// config_storage fifo -impl autosrl, UG1399): a shift register (SRL: ceil(depth / srl_depth)
// SRLC32E LUTs a bit, counted as LUT and LUTRAM) at or below auto_srl_max_depth words or
// auto_srl_max_bits bits, else a memory, which the memory rule (memory_resources, "auto")
// puts in LUTRAM (shallow) or block RAM. Address/count logic 2 * ceil(log2 depth) LUTs
// (FINN's streamingfifo.py lut_estimation); FF: the output register and the counters.
#include <cmath>

#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {

FifoEstimate fifo_resources(const ResourceModel& m, std::uint64_t width_bits, std::uint64_t depth) {
    const auto& k = m.fifo;
    FifoEstimate f;
    if (depth == 0 || width_bits == 0) {
        f.implementation = "none";
        return f;
    }
    const double addr = ceil_log2(depth);
    f.res.lut = k.base_lut + k.ctrl_lut_per_addr_bit * addr;
    f.res.ff = k.base_ff + k.ctrl_ff_per_addr_bit * addr + k.output_ff_per_bit * (double)width_bits;
    const double bits = (double)width_bits * (double)depth;
    if ((double)depth <= k.auto_srl_max_depth || bits <= k.auto_srl_max_bits) {
        f.implementation = "srl";
        const double srl = (double)width_bits * std::ceil((double)depth / k.srl_depth);
        f.res.lut += srl;
        f.res.lutram += srl;
    } else {
        const Resources mem = memory_resources(m.memory, "auto", width_bits, depth);
        f.implementation = mem.bram18 > 0 ? "bram" : "lutram";
        f.res += mem;
    }
    return f;
}

}  // namespace hls4pc::resources
