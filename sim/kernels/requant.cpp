#include "kernels/requant.hpp"

#include <algorithm>

#include "fixed/quantize.hpp"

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
    for (std::size_t i = 0; i < n; ++i) y[i] = fx::convert(x[i], cfg.input, cfg.output, &cnt.output);
}

Frame requant(const RequantConfig& cfg, const Frame& in, RequantCounters* counters) {
    Frame out;
    requant(cfg, in, out, counters);
    return out;
}

}  // namespace hls4pc::kernels
