#include "kernels/requant.hpp"

#include <algorithm>

#include "fixed/convert_bulk.hpp"

namespace hls4pc::kernels {

void RequantConfig::validate(const std::string& layer) const {
    check_divides(layer, "SIMDWidth", simd, "IFMChannels", channels);
}

OverflowCounts RequantCounters::overflows() const { return {{"output", output}}; }

void requant(const RequantConfig& cfg, const Frame& in, Frame& out, RequantCounters* counters) {
    cfg.validate();
    items_of(in.size(), (std::size_t)cfg.channels, "requant input", "pixel");
    check_raws(in, cfg.input, "requant input");
    RequantCounters local;
    RequantCounters& cnt = counters ? *counters : local;
    cnt = RequantCounters{};
    out.resize(in.size());  // may be `in` itself: each value is read before it is written
    const std::size_t n = in.size();
    const std::int64_t* x = in.data();
    std::int64_t* y = out.data();
    if (holds_exactly(cfg.output, cfg.input)) {  // Q_Out: the identity on Input's raws
        if (&in != &out) std::copy(x, x + n, y);
        return;
    }
    // fx::convert's bits in 32-bit lanes when both formats' raws fit them (the default
    // models' 32-bit accumulators), else 64-bit (fixed/convert_bulk.hpp).
    const int frac = cfg.input.frac_bits();
    if (fx::raws_fit_int32(cfg.input) && fx::raws_fit_int32(cfg.output))
        cnt.output += fx::convert_rows<std::int32_t>(
            1, n, [x](std::size_t, std::size_t i) { return (std::int32_t)x[i]; }, frac, cfg.output, y);
    else
        cnt.output += fx::convert_rows<std::int64_t>(
            1, n, [x](std::size_t, std::size_t i) { return x[i]; }, frac, cfg.output, y);
}

Frame requant(const RequantConfig& cfg, const Frame& in, RequantCounters* counters) {
    Frame out;
    requant(cfg, in, out, counters);
    return out;
}

}  // namespace hls4pc::kernels
