// Small helpers shared by the arithmetic stage kernels (mvau, relu, maxpool, add, dwc,
// label_select): the library's default fixed-point type, and the checks every kernel makes
// at its boundary (a divisibility check of folding parameters, raws inside their format).
#pragma once

#include <cstdint>
#include <string>

#include "fixed/format.hpp"
#include "kernels/kernel_common.hpp"
#include "util/error.hpp"

namespace hls4pc::kernels {

// The library's typedefs: ap_fixed<Precision, IntPrecision, AP_RND_ZERO, AP_WRAP> (nn.hpp
// uses these modes for every Input/Bias/Weights/Mul/Acc/Output type; spec section 3).
inline fx::Format library_format(int precision, int int_precision) {
    return fx::Format::make(precision, int_precision, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);
}

// "layer 'x': " or "" — the prefix of every validation message.
inline std::string layer_prefix(const std::string& layer) {
    return layer.empty() ? std::string() : "layer '" + layer + "': ";
}

// "1, 2, 4, 8, 16, 32, 64": what a PE or SIMD of `value` channels may be (the first 24,
// then "..., <value>").
inline std::string divisors_text(long long value) {
    std::string s;
    int shown = 0;
    long long last = 0;
    for (long long d = 1; d <= value && shown < 24; ++d)
        if (value % d == 0) s += (shown++ ? ", " : "") + std::to_string(last = d);
    if (value > 0 && last != value) s += ", ..., " + std::to_string(value);
    return s;
}

// Throws "<layer>PECount 3 does not divide OFMChannels 64 (valid: 1, 2, ...)" unless divisor > 0, value > 0 and
// divisor divides value.
inline void check_divides(const std::string& layer, const char* divisor_key, long long divisor,
                          const char* value_key, long long value) {
    if (value <= 0)
        throw InputError(layer_prefix(layer) + value_key + " " + std::to_string(value) +
                         " must be a positive integer");
    if (divisor <= 0)
        throw InputError(layer_prefix(layer) + divisor_key + " " + std::to_string(divisor) +
                         " must be a positive integer");
    if (value % divisor != 0)
        throw InputError(layer_prefix(layer) + divisor_key + " " + std::to_string(divisor) +
                         " does not divide " + value_key + " " + std::to_string(value) + " (valid: " +
                         divisors_text(value) + ")");
}

// Throws unless every raw of `values` is a raw of `format` (a caller handing a kernel raws
// of the wrong format is an input error, not something to wrap silently).
// True when every v[i] is in [lo, hi]: a min/max reduction, which vectorises (a bool
// accumulation of comparisons does not, with g++ 12).
inline bool raws_within(const std::int64_t* v, std::size_t n, std::int64_t lo, std::int64_t hi) {
    std::int64_t mn = lo, mx = hi;
    for (std::size_t i = 0; i < n; ++i) {
        mn = v[i] < mn ? v[i] : mn;
        mx = v[i] > mx ? v[i] : mx;
    }
    return mn >= lo && mx <= hi;
}

// (A branch-free pass first, which vectorises; the message loop only when one is bad.)
inline void check_raws(const Frame& values, const fx::Format& format, const std::string& what) {
    if (raws_within(values.data(), values.size(), format.min_raw(), format.max_raw())) return;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!format.contains(values[i]))
            throw InputError(what + "[" + std::to_string(i) + "]: raw " + std::to_string(values[i]) +
                             " is not a raw of " + format.str());
}

// True when fx::convert(x, in, out) == x for every raw x of `in`, with nothing counted:
// the same fractional bits (no quantization) and out's unchanged range [lowest, max_raw]
// (lowest = -max_raw for signed SAT_SYM, which moves the most negative raw) covering in's
// [min_raw, max_raw] (no overflow mode acts). Element-wise kernels then copy the raws.
inline bool holds_exactly(const fx::Format& out, const fx::Format& in) {
    const std::int64_t lowest =
        out.overflow == fx::Overflow::SAT_SYM && out.is_signed ? -out.max_raw() : out.min_raw();
    return out.frac_bits() == in.frac_bits() && lowest <= in.min_raw() && out.max_raw() >= in.max_raw();
}

// Throws unless `size` is a whole number of `per_item`-value items.
inline std::size_t items_of(std::size_t size, std::size_t per_item, const std::string& what,
                            const char* item) {
    if (per_item == 0 || size % per_item != 0)
        throw InputError(what + ": " + std::to_string(size) + " values are not a whole number of " + item +
                         "s of " + std::to_string(per_item) + " values");
    return size / per_item;
}

}  // namespace hls4pc::kernels
