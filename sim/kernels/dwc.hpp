// Data-width converter (FINN StreamingDataWidthConverter, spec section 3 Decision): between a
// producer writing `in_lanes` lanes a word and a consumer reading `out_lanes` lanes a word of
// the same lane format. Values are not touched: on flat frames it is the identity; on packed
// words it regroups lanes, in order, into words of out_lanes.
//
// Supported: any in_lanes and out_lanes that both divide the pixel's channels (equivalently
// lcm(in_lanes, out_lanes) divides channels), so no word spans two pixels — e.g. 4 -> 6 lanes
// with 12 channels: 3 words in, 2 words out a pixel. They need not divide each other. FINN's
// basic converter needs one width to be a multiple of the other; its generalized variant
// handles the rest; the bits are the same. See docs/stages/dwc.md.
#pragma once

#include <cstddef>
#include <string>

#include "fixed/format.hpp"
#include "fixed/packed_stream.hpp"
#include "kernels/arith_common.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

struct DwcConfig {
    int channels = 64;  // NumChannels: values a pixel
    int in_lanes = 1;   // InWidth / lane width: the producer's PECount (or SIMDWidth)
    int out_lanes = 1;  // OutWidth / lane width: the consumer's SIMDWidth
    fx::Format format = library_format(8, 1);  // the lane format (both sides)

    int words_in_per_pixel() const { return channels / in_lanes; }
    int words_out_per_pixel() const { return channels / out_lanes; }
    int in_word_bits() const { return in_lanes * format.width; }    // InWidth
    int out_word_bits() const { return out_lanes * format.width; }  // OutWidth
    int lcm_lanes() const;  // lanes after which input and output word boundaries coincide
    // Throws e.g. "in_lanes 4 does not divide NumChannels 10".
    void validate(const std::string& layer = "") const;
};

// Words of a frame of `pixels` pixels, in and out.
inline std::size_t dwc_words_in(const DwcConfig& cfg, std::size_t pixels) {
    return pixels * (std::size_t)cfg.words_in_per_pixel();
}
inline std::size_t dwc_words_out(const DwcConfig& cfg, std::size_t pixels) {
    return pixels * (std::size_t)cfg.words_out_per_pixel();
}

// Flat frames: the identity, after checking the frame is whole pixels of raws of cfg.format.
Frame dwc(const DwcConfig& cfg, const Frame& in);
// dwc's checks alone (the values pass unchanged); returns the pixels.
std::size_t dwc_check(const DwcConfig& cfg, const Frame& in);
// Packed words: `in` has in_lanes lanes of format.width bits; returns out_lanes-lane words
// holding the same lanes in the same order.
fx::PackedStream dwc_words(const DwcConfig& cfg, const fx::PackedStream& in);

}  // namespace hls4pc::kernels
