// fx::convert over many values at once, for the hot loops (the MVAU engine's outputs, the
// requant stage): the same bits and the same overflow count as calling fx::convert on each
// value, in 32- or 64-bit integer arithmetic that vectorises instead of fx::convert's
// 128-bit one.
//
// convert_rows<I>(rows, cols, src, src_frac, dst, out): out[r*cols + c] = Q_dst(src(r, c) *
// 2^-src_frac) for every r < rows, c < cols; returns how many of them overflowed. The caller
// promises that every src(r, c) is an I (int32_t or int64_t) and that dst's raws fit I
// (signed width <= bits(I), unsigned < bits(I)); rows of a matrix let a caller add a
// per-column term (the MVAU's bias) without a division per value. src should capture by
// value (it is copied; captures by reference are reloaded after every store to out).
// convert_rows_into stores each result plus an offset into a narrower type and a row stride
// (an integer GEMM's packed input, kernels/mvau_engine.hpp), the caller promising it fits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "fixed/format.hpp"
#include "fixed/quantize.hpp"

namespace hls4pc::fx {

// The lowest raw that fx::convert leaves alone (SAT_SYM excludes the most negative raw).
inline wide_t lowest_unchanged(const Format& f) {
    return f.overflow == Overflow::SAT_SYM && f.is_signed ? -(wide_t)f.max_raw() : (wide_t)f.min_raw();
}

namespace bulk_detail {

// detail::quantize for a source in the integer type I and 0 <= drop <= bits(I) - 2
// fractional bits dropped: the same rules in I's arithmetic (no overflow: |src >> drop| <=
// 2^(bits(I) - 2)).
template <Quant Q, class I>
inline I quantize_int(I src, int drop) {
    using U = std::make_unsigned_t<I>;
    if (drop == 0) return src;
    const I floor_val = src >> drop;  // arithmetic shift: floor toward -inf
    const U rem = (U)src & (U)((U(1) << drop) - 1);
    const U half = U(1) << (drop - 1);
    bool up = false;
    switch (Q) {
        case Quant::TRN: up = false; break;
        case Quant::TRN_ZERO: up = src < 0 && rem != 0; break;
        case Quant::RND: up = rem >= half; break;
        case Quant::RND_ZERO: up = rem > half || (rem == half && src < 0); break;
        case Quant::RND_MIN_INF: up = rem > half; break;
        case Quant::RND_INF: up = rem > half || (rem == half && src >= 0); break;
        case Quant::RND_CONV: up = rem > half || (rem == half && (floor_val & 1) != 0); break;
    }
    return floor_val + (I)up;
}

// Row r of the results, stored as O with an offset added.
template <class O>
struct RowSink {
    O* base;
    std::size_t stride;
    std::int64_t offset;
};

template <Quant Q, bool Wrap, bool Rectify, class I, class Source, class O>
std::uint64_t convert_rows_q(std::size_t rows, std::size_t cols, const Source& source, int src_frac,
                             const Format& of, const RowSink<O> sink) {
    // A local copy: the stores to out cannot alias its captures then, so the loops vectorise
    // (through the caller's object every capture is reloaded after every store).
    const Source src = source;
    using U = std::make_unsigned_t<I>;
    constexpr int kBits = (int)sizeof(I) * 8;
    const int drop = src_frac - of.frac_bits();
    const std::size_t stride = sink.stride;
    const I off = (I)sink.offset;  // every result + off fits O (the caller's promise)
    std::uint64_t ovf = 0;
    if (drop < 0 || drop > kBits - 2) {  // unusual shapes: fx::convert as it is
        for (std::size_t r = 0; r < rows; ++r)
            for (std::size_t c = 0; c < cols; ++c) {
                const std::int64_t v = convert((wide_t)src(r, c), src_frac, of, &ovf);
                sink.base[r * stride + c] = (O)((Rectify && v < 0 ? 0 : v) + sink.offset);
            }
        return ovf;
    }
    if (Wrap) {
        // WRAP keeps the low W bits; that changes the value (an overflow) exactly when the
        // quantized value is outside the format, as fx::convert counts. Branch-free.
        const int up = kBits - of.width;  // signed: sign-extend from bit W-1
        const U mask = of.width >= kBits ? ~U(0) : (U)((U(1) << of.width) - 1);  // unsigned
        std::uint64_t changed = 0;
        for (std::size_t r = 0; r < rows; ++r) {
            O* orow = sink.base + r * stride;
            if (of.is_signed) {
                for (std::size_t c = 0; c < cols; ++c) {
                    const I q = quantize_int<Q, I>(src(r, c), drop);
                    const I v = (I)((U)q << up) >> up;
                    changed += v != q;
                    orow[c] = (O)((Rectify && v < 0 ? 0 : v) + off);
                }
            } else {
                for (std::size_t c = 0; c < cols; ++c) {
                    const I q = quantize_int<Q, I>(src(r, c), drop);
                    const I v = (I)((U)q & mask);
                    changed += v != q;
                    orow[c] = (O)((Rectify && v < 0 ? 0 : v) + off);
                }
            }
        }
        return changed;
    }
    // Saturating modes. fx::convert keeps a quantized value q inside [lo, hi] (lo the lowest
    // raw it leaves alone) and otherwise counts an overflow and returns, for SAT, min_raw
    // when the source is negative and max_raw otherwise; for SAT_SYM -max_raw / max_raw
    // (0 / max_raw unsigned); for SAT_ZERO 0. A q below lo has a negative source and a q
    // above hi a non-negative one (quantizing moves a value by less than one target step
    // and lo <= 0 <= hi), so SAT and SAT_SYM are exactly clamp(q, lo, hi) — lo is min_raw
    // for SAT, -max_raw (0 unsigned) for SAT_SYM — and SAT_ZERO is "in range ? q : 0";
    // branch-free, an overflow wherever the result differs from q. WRAP_SM goes through
    // fx::convert for the values out of range.
    const I lo = (I)lowest_unchanged(of), hi = (I)of.max_raw();
    if (of.overflow == Overflow::SAT || of.overflow == Overflow::SAT_SYM || of.overflow == Overflow::SAT_ZERO) {
        const bool zero = of.overflow == Overflow::SAT_ZERO;
        std::uint64_t changed = 0;
        for (std::size_t r = 0; r < rows; ++r) {
            O* orow = sink.base + r * stride;
            if (zero) {
                for (std::size_t c = 0; c < cols; ++c) {
                    const I q = quantize_int<Q, I>(src(r, c), drop);
                    const bool in = q >= lo && q <= hi;
                    changed += !in;
                    orow[c] = (O)((in && !(Rectify && q < 0) ? q : 0) + off);
                }
            } else {
                for (std::size_t c = 0; c < cols; ++c) {
                    const I q = quantize_int<Q, I>(src(r, c), drop);
                    const I v = q < lo ? lo : (q > hi ? hi : q);
                    changed += v != q;
                    orow[c] = (O)((Rectify && v < 0 ? 0 : v) + off);
                }
            }
        }
        return changed;
    }
    for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t c = 0; c < cols; ++c) {
            const I s = src(r, c);
            const I q = quantize_int<Q, I>(s, drop);
            const std::int64_t v = q >= lo && q <= hi ? q : convert((wide_t)s, src_frac, of, &ovf);
            sink.base[r * stride + c] = (O)((Rectify && v < 0 ? 0 : v) + sink.offset);
        }
    return ovf;
}

}  // namespace bulk_detail

// True when every raw of `f` is an int32_t (convert_rows<std::int32_t> may take it).
inline bool raws_fit_int32(const Format& f) { return f.is_signed ? f.width <= 32 : f.width < 32; }

// Rectify: every result then goes through max(result, 0) (a ReLU fused after the conversion:
// the count is still the conversion's).
template <class I, bool Rectify = false, class Source, class O>
std::uint64_t convert_rows_into(std::size_t rows, std::size_t cols, const Source& src, int src_frac,
                                const Format& dst, O* out, std::size_t out_stride, std::int64_t out_offset) {
    static_assert(std::is_same_v<I, std::int32_t> || std::is_same_v<I, std::int64_t>, "I: int32_t or int64_t");
    static_assert(sizeof(O) <= sizeof(I) || std::is_same_v<O, std::int64_t>, "O: no wider than I, or int64_t");
    const bool wrap = dst.overflow == Overflow::WRAP;
    const bulk_detail::RowSink<O> sink{out, out_stride, out_offset};
    auto run = [&](auto quant) {
        constexpr Quant Q = decltype(quant)::value;
        return wrap ? bulk_detail::convert_rows_q<Q, true, Rectify, I>(rows, cols, src, src_frac, dst, sink)
                    : bulk_detail::convert_rows_q<Q, false, Rectify, I>(rows, cols, src, src_frac, dst, sink);
    };
    switch (dst.quant) {
        case Quant::TRN: return run(std::integral_constant<Quant, Quant::TRN>{});
        case Quant::TRN_ZERO: return run(std::integral_constant<Quant, Quant::TRN_ZERO>{});
        case Quant::RND: return run(std::integral_constant<Quant, Quant::RND>{});
        case Quant::RND_ZERO: return run(std::integral_constant<Quant, Quant::RND_ZERO>{});
        case Quant::RND_MIN_INF: return run(std::integral_constant<Quant, Quant::RND_MIN_INF>{});
        case Quant::RND_INF: return run(std::integral_constant<Quant, Quant::RND_INF>{});
        case Quant::RND_CONV: return run(std::integral_constant<Quant, Quant::RND_CONV>{});
    }
    return 0;  // unreachable: every mode is handled above
}

template <class I, bool Rectify = false, class Source>
std::uint64_t convert_rows(std::size_t rows, std::size_t cols, const Source& src, int src_frac, const Format& dst,
                           std::int64_t* out) {
    return convert_rows_into<I, Rectify>(rows, cols, src, src_frac, dst, out, cols, 0);
}

}  // namespace hls4pc::fx
