#include "kernels/relu.hpp"

#include "fixed/quantize.hpp"

namespace hls4pc::kernels {

void ReluConfig::validate(const std::string& layer) const {
    check_divides(layer, "SIMDWidth", simd, "IFMChannels", channels);
}

OverflowCounts ReluCounters::overflows() const { return {{"output", output}}; }

void relu(const ReluConfig& cfg, const Frame& in, Frame& out, ReluCounters* counters) {
    cfg.validate();
    items_of(in.size(), (std::size_t)cfg.channels, "relu input", "pixel");
    ReluCounters local;
    ReluCounters& cnt = counters ? *counters : local;
    cnt = ReluCounters{};
    out.resize(in.size());  // may be `in` itself: each value is read before it is written
    const std::size_t n = in.size();
    const std::int64_t* x = in.data();
    std::int64_t* y = out.data();
    const std::int64_t lo = cfg.input.min_raw(), hi = cfg.input.max_raw();
    if (holds_exactly(cfg.output, cfg.input) && &in != &out) {  // Q_Out: the identity on Input's raws
        // One pass: the input check (a min/max reduction) and the output together; `in` is
        // checked again for the message only if a raw is bad (then `out` is not used).
        std::int64_t mn = lo, mx = hi;
        for (std::size_t i = 0; i < n; ++i) {
            const std::int64_t v = x[i];
            mn = v < mn ? v : mn;
            mx = v > mx ? v : mx;
            y[i] = v < 0 ? 0 : v;
        }
        if (mn < lo || mx > hi) check_raws(in, cfg.input, "relu input");  // throws
        return;
    }
    check_raws(in, cfg.input, "relu input");
    if (holds_exactly(cfg.output, cfg.input)) {
        for (std::size_t i = 0; i < n; ++i) y[i] = x[i] < 0 ? 0 : x[i];
        return;
    }
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] < 0 ? 0 : fx::convert(x[i], cfg.input, cfg.output, &cnt.output);
}

Frame relu(const ReluConfig& cfg, const Frame& in, ReluCounters* counters) {
    Frame out;
    relu(cfg, in, out, counters);
    return out;
}

}  // namespace hls4pc::kernels
