#include "kernels/relu.hpp"

#include "fixed/quantize.hpp"

namespace hls4pc::kernels {

void ReluConfig::validate(const std::string& layer) const {
    check_divides(layer, "SIMDWidth", simd, "IFMChannels", channels);
}

OverflowCounts ReluCounters::overflows() const { return {{"output", output}}; }

Frame relu(const ReluConfig& cfg, const Frame& in, ReluCounters* counters) {
    cfg.validate();
    items_of(in.size(), (std::size_t)cfg.channels, "relu input", "pixel");
    check_raws(in, cfg.input, "relu input");
    ReluCounters local;
    ReluCounters& cnt = counters ? *counters : local;
    cnt = ReluCounters{};
    Frame out(in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
        out[i] = in[i] < 0 ? 0 : fx::convert(in[i], cfg.input, cfg.output, &cnt.output);
    return out;
}

}  // namespace hls4pc::kernels
