// The one fixed-point conversion of the simulator: an exact value (a wide raw integer and
// its number of fractional bits) is quantized to the target's fractional bits with the
// target's quantization mode, then fitted into the target's width with its overflow mode —
// exactly as Vivado HLS ap_fixed and SystemC sc_fixed assign (spec section 1).
//
// Everything is plain integer arithmetic on __int128 so that exact products of two 64-bit
// raws and sums of a few of them never allocate; kernels call convert() in their inner
// loops, so it is inline here.
#pragma once

#include <cmath>
#include <cstdint>

#include "fixed/format.hpp"
#include "util/error.hpp"

namespace hls4pc::fx {

using wide_t = __int128;
using uwide_t = unsigned __int128;

// An exact intermediate value: raw * 2^-frac. Products and sums of raws are exact until they
// are converted into a Format.
struct Exact {
    wide_t raw = 0;
    int frac = 0;
};

namespace detail {

// Quantize raw * 2^-src_frac to dst_frac fractional bits. Returns the quantized raw, or
// sets `huge` when the exact result cannot be held in 127 bits (then `low_bits` carries it
// modulo 2^128, which is all that wrapping into <= 64 bits needs, and `negative` its sign).
struct Quantized {
    wide_t raw = 0;
    uwide_t low_bits = 0;
    bool huge = false;
    bool negative = false;
};

inline Quantized quantize(wide_t src, int src_frac, int dst_frac, Quant q) {
    Quantized out;
    out.negative = src < 0;
    const int drop = src_frac - dst_frac;  // fractional bits to drop (>0) or add (<0)
    if (drop <= 0) {
        const int shift = -drop;
        if (shift == 0 || src == 0) {
            out.raw = src;
            return out;
        }
        // Exact when the shifted value still fits in 127 bits of magnitude.
        if (shift <= 126) {
            const wide_t top = src >> (126 - shift);
            if (top == 0 || top == -1) {
                out.raw = (wide_t)((uwide_t)src << shift);  // shifting a negative signed value is UB in C++17
                return out;
            }
        }
        out.huge = true;
        out.low_bits = shift < 128 ? (uwide_t)src << shift : 0;
        return out;
    }
    if (drop >= 128) {
        // |src| < 2^127 <= 2^(drop-1): the value is strictly inside (-half, +half) of one
        // target step, so no tie is possible and nearest rounding gives 0.
        const bool floor_is_minus_one = src < 0;
        switch (q) {
            case Quant::TRN: out.raw = floor_is_minus_one ? -1 : 0; break;
            default: out.raw = 0; break;
        }
        return out;
    }
    const wide_t floor_val = src >> drop;  // arithmetic shift: floor toward -inf
    const uwide_t mask = drop == 127 ? ~(uwide_t)0 >> 1 : (((uwide_t)1 << drop) - 1);
    const uwide_t rem = (uwide_t)src & mask;  // src - floor*2^drop, in [0, 2^drop)
    const uwide_t half = (uwide_t)1 << (drop - 1);
    bool up = false;
    switch (q) {
        case Quant::TRN: up = false; break;
        case Quant::TRN_ZERO: up = src < 0 && rem != 0; break;
        case Quant::RND: up = rem >= half; break;
        case Quant::RND_ZERO: up = rem > half || (rem == half && src < 0); break;
        case Quant::RND_MIN_INF: up = rem > half; break;
        case Quant::RND_INF: up = rem > half || (rem == half && src >= 0); break;
        case Quant::RND_CONV: up = rem > half || (rem == half && (floor_val & 1) != 0); break;
    }
    out.raw = floor_val + (up ? 1 : 0);
    return out;
}

inline std::int64_t wrap_bits(uwide_t bits, const Format& dst) {
    const int w = dst.width;
    std::uint64_t low = (std::uint64_t)bits;
    if (w < 64) low &= (std::uint64_t(1) << w) - 1;
    if (dst.is_signed && w < 64 && ((low >> (w - 1)) & 1)) low |= ~std::uint64_t(0) << w;
    return (std::int64_t)low;
}

}  // namespace detail

// Converts the exact value src * 2^-src_frac into `dst`. When the overflow mode had to act
// (the quantized value was outside dst's range), *overflow_count is incremented.
inline std::int64_t convert(wide_t src, int src_frac, const Format& dst,
                            std::uint64_t* overflow_count = nullptr) {
    const detail::Quantized qv = detail::quantize(src, src_frac, dst.frac_bits(), dst.quant);
    // SystemC's symmetric saturation also moves the most negative raw to -max (measured:
    // sc_fix<4,4,SC_TRN,SC_SAT_SYM> = -8 gives -7), so its in-range set is [-max, max].
    const std::int64_t lowest = dst.overflow == Overflow::SAT_SYM && dst.is_signed ? -dst.max_raw()
                                                                                 : dst.min_raw();
    if (!qv.huge && qv.raw >= lowest && qv.raw <= dst.max_raw()) return (std::int64_t)qv.raw;
    if (overflow_count) ++*overflow_count;
    const uwide_t bits = qv.huge ? qv.low_bits : (uwide_t)qv.raw;
    switch (dst.overflow) {
        case Overflow::WRAP: return detail::wrap_bits(bits, dst);
        case Overflow::SAT: return qv.negative ? dst.min_raw() : dst.max_raw();
        case Overflow::SAT_ZERO: return 0;
        case Overflow::SAT_SYM:
            if (!dst.is_signed) return qv.negative ? 0 : dst.max_raw();
            return qv.negative ? -dst.max_raw() : dst.max_raw();
        case Overflow::WRAP_SM: {
            // SystemC's sign-magnitude wrap (n_bits = 0): when the bit above the format's
            // MSB differs from the MSB, the value is one's-complemented before wrapping.
            const int w = dst.width;
            const bool above = (bits >> w) & 1;
            const bool msb = (bits >> (w - 1)) & 1;
            return detail::wrap_bits(above != msb ? ~bits : bits, dst);
        }
    }
    return 0;  // unreachable: every mode is handled above
}

inline std::int64_t convert(const Exact& v, const Format& dst,
                            std::uint64_t* overflow_count = nullptr) {
    return convert(v.raw, v.frac, dst, overflow_count);
}

// Re-types a raw of format `src` into `dst`.
inline std::int64_t convert(std::int64_t raw, const Format& src, const Format& dst,
                            std::uint64_t* overflow_count = nullptr) {
    return convert((wide_t)raw, src.frac_bits(), dst, overflow_count);
}

// Exact product of two raws (the result type of ap_fixed '*').
inline Exact mul(std::int64_t a, const Format& fa, std::int64_t b, const Format& fb) {
    return Exact{(wide_t)a * (wide_t)b, fa.frac_bits() + fb.frac_bits()};
}

inline Exact exact(std::int64_t raw, const Format& f) { return Exact{(wide_t)raw, f.frac_bits()}; }

// Exact sum (the result type of ap_fixed '+'). Throws InputError when aligning the binary
// points would need more than 127 bits (formats whose scales lie >60 bits apart).
inline Exact add(const Exact& a, const Exact& b) {
    const Exact& fine = a.frac >= b.frac ? a : b;
    const Exact& coarse = a.frac >= b.frac ? b : a;
    const int shift = fine.frac - coarse.frac;
    wide_t aligned = coarse.raw;
    if (shift > 0 && aligned != 0) {
        const wide_t top = shift <= 125 ? aligned >> (125 - shift) : 1;
        if (shift > 125 || (top != 0 && top != -1))
            throw InputError("fixed-point sum: aligning binary points " + std::to_string(shift) +
                             " bits apart needs more than 127 bits");
        aligned = (wide_t)((uwide_t)aligned << shift);
    }
    wide_t sum = 0;
    if (__builtin_add_overflow(fine.raw, aligned, &sum))
        throw InputError("fixed-point sum: the exact result needs more than 127 bits");
    return Exact{sum, fine.frac};
}
inline Exact sub(const Exact& a, const Exact& b) { return add(a, Exact{-b.raw, b.frac}); }

// Converts a double (exactly, as sc_fixed does) into `dst`. NaN and Inf are rejected with
// InputError naming `where` (spec section 1, Decision).
inline std::int64_t from_double(double v, const Format& dst, std::uint64_t* overflow_count = nullptr,
                                const char* where = "value") {
    if (!std::isfinite(v))
        throw InputError(std::string(where) + ": got a non-finite value, expected a finite number for " +
                         dst.str());
    if (v == 0.0) return 0;
    int exp2 = 0;
    const double m = std::frexp(v, &exp2);  // v = m * 2^exp2, 0.5 <= |m| < 1
    const auto mant = (std::int64_t)std::ldexp(m, 53);  // exact: 53 significant bits
    return convert((wide_t)mant, 53 - exp2, dst, overflow_count);
}

}  // namespace hls4pc::fx
