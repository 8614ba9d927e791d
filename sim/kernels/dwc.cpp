#include "kernels/dwc.hpp"

#include <numeric>
#include <vector>

namespace hls4pc::kernels {

int DwcConfig::lcm_lanes() const { return std::lcm(in_lanes, out_lanes); }

void DwcConfig::validate(const std::string& layer) const {
    check_divides(layer, "in_lanes", in_lanes, "NumChannels", channels);
    check_divides(layer, "out_lanes", out_lanes, "NumChannels", channels);
}

std::size_t dwc_check(const DwcConfig& cfg, const Frame& in) {
    cfg.validate();
    const std::size_t pixels = items_of(in.size(), (std::size_t)cfg.channels, "dwc input", "pixel");
    check_raws(in, cfg.format, "dwc input");
    return pixels;
}

Frame dwc(const DwcConfig& cfg, const Frame& in) {
    dwc_check(cfg, in);
    return in;
}

fx::PackedStream dwc_words(const DwcConfig& cfg, const fx::PackedStream& in) {
    cfg.validate();
    if (in.lanes() != cfg.in_lanes || in.lane_bits() != cfg.format.width)
        throw InputError("dwc input: words of " + std::to_string(in.lanes()) + " lanes of " +
                         std::to_string(in.lane_bits()) + " bits, expected " + std::to_string(cfg.in_lanes) +
                         " lanes of " + std::to_string(cfg.format.width) + " bits");
    const std::size_t wpp = (std::size_t)cfg.words_in_per_pixel();
    if (in.size() % wpp != 0)
        throw InputError("dwc input: " + std::to_string(in.size()) + " words are not a whole number of pixels of " +
                         std::to_string(wpp) + " words");
    fx::PackedStream out(cfg.out_lanes, cfg.format.width);
    out.reserve_words(in.size() / wpp * (std::size_t)cfg.words_out_per_pixel());
    std::vector<std::int64_t> lanes((std::size_t)cfg.out_lanes);
    std::size_t fill = 0;
    for (std::size_t w = 0; w < in.size(); ++w)
        for (int l = 0; l < cfg.in_lanes; ++l) {
            lanes[fill++] = (std::int64_t)in.lane_bits_of(w, l);
            if (fill == lanes.size()) {
                out.append_lanes(lanes.data());
                fill = 0;
            }
        }
    return out;  // fill == 0 here: out_lanes divides the pixel, and the input is whole pixels
}

}  // namespace hls4pc::kernels
