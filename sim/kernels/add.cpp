#include "kernels/add.hpp"

#include "fixed/quantize.hpp"

namespace hls4pc::kernels {

void AddConfig::validate(const std::string& layer) const {
    check_divides(layer, "SIMDWidth", simd, "NumChannels", channels);
    // fx::add keeps the exact sum in 127 bits; refuse format pairs it cannot align.
    const int d = input_a.frac_bits() - input_b.frac_bits();
    if (d > 60 || d < -60)
        throw InputError(layer_prefix(layer) + "the binary points of " + input_a.str() + " and " + input_b.str() +
                         " are " + std::to_string(d < 0 ? -d : d) + " bits apart, expected at most 60");
}

OverflowCounts AddCounters::overflows() const { return {{"output", output}}; }

Frame residual_add(const AddConfig& cfg, const Frame& a, const Frame& b, AddCounters* counters) {
    cfg.validate();
    const std::size_t pa = items_of(a.size(), (std::size_t)cfg.channels, "add input a", "pixel");
    const std::size_t pb = items_of(b.size(), (std::size_t)cfg.channels, "add input b", "pixel");
    if (pa != pb)
        throw InputError("add: input a has " + std::to_string(pa) + " pixels, input b " + std::to_string(pb) +
                         ", expected the same number");
    check_raws(a, cfg.input_a, "add input a");
    check_raws(b, cfg.input_b, "add input b");
    AddCounters local;
    AddCounters& cnt = counters ? *counters : local;
    cnt = AddCounters{};
    Frame out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        out[i] = fx::convert(fx::add(fx::exact(a[i], cfg.input_a), fx::exact(b[i], cfg.input_b)), cfg.output,
                             &cnt.output);
    return out;
}

}  // namespace hls4pc::kernels
