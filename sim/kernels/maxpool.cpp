#include "kernels/maxpool.hpp"

#include <stdexcept>

#include "fixed/quantize.hpp"

namespace hls4pc::kernels {

void MaxPoolConfig::validate(const std::string& layer) const {
    check_divides(layer, "SIMDWidth", simd, "IFMChannels", channels);
    if (window < 1)
        throw InputError(layer_prefix(layer) + "window " + std::to_string(window) + " must be at least 1");
}

OverflowCounts MaxPoolCounters::overflows() const { return {{"output", output}}; }

Frame maxpool_pairwise(const MaxPoolConfig& cfg, const Frame& in, MaxPoolCounters* counters) {
    cfg.validate();
    const std::size_t C = (std::size_t)cfg.channels;
    const std::size_t pixels = items_of(in.size(), C, "maxpool input", "pixel");
    check_raws(in, cfg.input, "maxpool input");
    MaxPoolCounters local;
    MaxPoolCounters& cnt = counters ? *counters : local;
    cnt = MaxPoolCounters{};
    cnt.unpaired_pixels = pixels % 2;
    Frame out((pixels / 2) * C);
    for (std::size_t j = 0; j < pixels / 2; ++j) {
        const std::int64_t* buffered = in.data() + 2 * j * C;
        const std::int64_t* incoming = buffered + C;
        for (std::size_t c = 0; c < C; ++c) {
            const std::int64_t m = incoming[c] > buffered[c] ? incoming[c] : buffered[c];
            out[j * C + c] = fx::convert(m, cfg.input, cfg.output, &cnt.output);
        }
    }
    return out;
}

Frame maxpool_windowed(const MaxPoolConfig& cfg, const Frame& in, MaxPoolCounters* counters) {
    Frame out;
    maxpool_windowed(cfg, in, out, counters);
    return out;
}

void maxpool_windowed(const MaxPoolConfig& cfg, const Frame& in, Frame& out, MaxPoolCounters* counters) {
    cfg.validate();
    const std::size_t C = (std::size_t)cfg.channels, k = (std::size_t)cfg.window;
    const std::size_t pixels = items_of(in.size(), C, "maxpool input", "pixel");
    if (pixels % k != 0)
        throw InputError("maxpool: " + std::to_string(pixels) + " pixels are not a whole number of windows of " +
                         std::to_string(k));
    check_raws(in, cfg.input, "maxpool input");
    MaxPoolCounters local;
    MaxPoolCounters& cnt = counters ? *counters : local;
    cnt = MaxPoolCounters{};
    if (&out == &in) throw std::logic_error("maxpool_windowed: out must not be in");
    out.resize((pixels / k) * C);
    const bool identity = holds_exactly(cfg.output, cfg.input);  // Q_Out leaves every raw alone
    for (std::size_t j = 0; j < pixels / k; ++j) {
        const std::int64_t* win = in.data() + j * k * C;
        std::int64_t* o = out.data() + j * C;
        // Channel-minor: the window's pixels one after another, every channel at once
        // (the same comparisons per channel as the library's, vectorised across channels).
        for (std::size_t c = 0; c < C; ++c) o[c] = win[c];
        for (std::size_t i = 1; i < k; ++i) {
            const std::int64_t* px = win + i * C;
            for (std::size_t c = 0; c < C; ++c) o[c] = px[c] > o[c] ? px[c] : o[c];
        }
        if (!identity)
            for (std::size_t c = 0; c < C; ++c) o[c] = fx::convert(o[c], cfg.input, cfg.output, &cnt.output);
    }
}

}  // namespace hls4pc::kernels
