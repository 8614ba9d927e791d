#include "kernels/mvau_engine.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "fixed/convert_bulk.hpp"
#include "fixed/quantize.hpp"
#include "kernels/arith_common.hpp"
#include "kernels/mvau_core.hpp"
#include "kernels/mvau_int8.hpp"
#include "util/error.hpp"

namespace hls4pc::kernels {

namespace {

using fx::lowest_unchanged;
using fx::uwide_t;
using fx::wide_t;

// v * 2^shift exactly, when it lies in [lo, hi] (both inside int64); false otherwise
// (including when it would not even fit 127 bits). shift >= 0.
bool shifted_within(wide_t v, int shift, wide_t lo, wide_t hi, wide_t* result = nullptr) {
    wide_t s = 0;
    if (v != 0) {
        if (shift > 126) return false;
        const wide_t top = v >> (126 - shift);
        if (top != 0 && top != -1) return false;
        s = (wide_t)((uwide_t)v << shift);
    }
    if (s < lo || s > hi) return false;
    if (result) *result = s;
    return true;
}

std::string to_str(wide_t v) {
    if (v == 0) return "0";
    const bool neg = v < 0;
    uwide_t u = neg ? (uwide_t)0 - (uwide_t)v : (uwide_t)v;
    std::string s;
    while (u) {
        s.push_back(char('0' + (int)(u % 10)));
        u /= 10;
    }
    if (neg) s.push_back('-');
    std::reverse(s.begin(), s.end());
    return s;
}

constexpr wide_t kFloatExact = (wide_t)1 << 24;   // every integer of magnitude <= 2^24 is a float
constexpr wide_t kDoubleExact = (wide_t)1 << 53;  // ... <= 2^53 a double

}  // namespace

MvauEngine::MvauEngine(const MvauConfig& cfg, const MvauWeights& w, const Options& options)
    : cfg_(cfg), options_(options) {
    cfg_.validate();
    detail::check_mvau_weights(cfg_, w);
    if (!plan_fast_path(w)) {
        path_ = Path::Reference;
        ref_weights_ = w;
        bias_acc_.clear();
        bias_overflows_per_pixel_ = 0;
    }
}

bool MvauEngine::plan_fast_path(const MvauWeights& w) {
    const int C_in = cfg_.in_channels, C_out = cfg_.out_channels;
    const int in_frac = cfg_.input.frac_bits(), w_frac = cfg_.weight.frac_bits();
    const int prod_frac = in_frac + w_frac, mul_frac = cfg_.mul.frac_bits(), acc_frac = cfg_.acc.frac_bits();

    auto fallback = [&](const std::string& why) {
        reason_ = "reference loop: " + why;
        return false;
    };

    // 1. Q_Mul(x*w) never rounds...
    if (mul_frac < prod_frac)
        return fallback("Mul " + cfg_.mul.str() + " keeps " + std::to_string(mul_frac) +
                        " fractional bits, the Input*Weight product has " + std::to_string(prod_frac) +
                        " (products round)");
    // 2. ... nor do the adds into Acc ...
    if (acc_frac < mul_frac)
        return fallback("Acc " + cfg_.acc.str() + " keeps " + std::to_string(acc_frac) +
                        " fractional bits, Mul has " + std::to_string(mul_frac) + " (the adds round)");
    // (Acc's overflow mode does not matter: step 4 proves no partial sum ever leaves Acc's
    // range, so neither wrapping nor saturation ever acts; SAT_SYM's most negative raw is
    // excluded from that range by lowest_unchanged.)

    // The C_out x C_in matrix and the biases in matrix order.
    // (weight_mem in its own order, [pe][simd][nf][sf] = matrix (nf*PE+pe, sf*SIMD+simd),
    // as mvau_weight_index; no divisions.)
    std::vector<std::int64_t> m((std::size_t)C_in * C_out), bias_raw((std::size_t)C_out);
    std::int64_t w_min = 0, w_max = 0;
    {
        const int PE = cfg_.pe, SIMD = cfg_.simd, NF = cfg_.neuron_fold(), SF = cfg_.synapse_fold();
        const std::int64_t* src = w.weight_mem.data();
        for (int pe = 0; pe < PE; ++pe)
            for (int simd = 0; simd < SIMD; ++simd)
                for (int nf = 0; nf < NF; ++nf) {
                    std::int64_t* row = m.data() + (std::size_t)(nf * PE + pe) * C_in + simd;
                    for (int sf = 0; sf < SF; ++sf) {
                        const std::int64_t v = *src++;
                        row[(std::size_t)sf * SIMD] = v;
                        w_min = std::min(w_min, v);
                        w_max = std::max(w_max, v);
                    }
                }
        for (int o = 0; o < C_out; ++o) bias_raw[(std::size_t)o] = w.bias_mem[mvau_bias_index(cfg_, o)];
    }

    // 3. Q_Mul(x*w) never overflows: the extreme products of the input format's extreme raws
    // and the actual weights' extremes (x*w is bilinear, so the corners bound it) fit Mul.
    const wide_t x_lo = cfg_.input.min_raw(), x_hi = cfg_.input.max_raw();
    const int mul_shift = mul_frac - prod_frac;
    for (wide_t xv : {x_lo, x_hi})
        for (wide_t wv : {(wide_t)w_min, (wide_t)w_max})
            if (!shifted_within(xv * wv, mul_shift, lowest_unchanged(cfg_.mul), cfg_.mul.max_raw()))
                return fallback("the product " + to_str(xv) + " * " + to_str(wv) +
                                " (input and weight raws) overflows Mul " + cfg_.mul.str());

    // Q_Acc(bias) per output, as the reference computes it (once per pixel and output).
    bias_acc_.resize((std::size_t)C_out);
    std::uint64_t bias_ovf = 0;
    for (int o = 0; o < C_out; ++o)
        bias_acc_[(std::size_t)o] = fx::convert(bias_raw[(std::size_t)o], cfg_.bias, cfg_.acc, &bias_ovf);
    bias_overflows_per_pixel_ = bias_ovf;

    // 4. No partial sum overflows Acc. For row o every partial sum of products (in the
    // reference's order or any other) lies in [neg_o, pos_o], the sums of the negative and
    // positive parts of the products' ranges, and the reference's accumulators are those
    // partial sums, plus Q_Acc(bias) for FC from the start, for conv at the end. abs_o bounds
    // every partial sum's magnitude for the GEMM's exactness.
    const int acc_shift = acc_frac - prod_frac;
    const wide_t acc_lo = lowest_unchanged(cfg_.acc), acc_hi = cfg_.acc.max_raw();
    wide_t abs_max = 0;
    // The same sums in int64 when the raws are narrow (|products| < 2^62; a sum that would
    // overflow int64 sends the row to the 128-bit loop): identical values, faster.
    const bool narrow_raws = x_lo > -((wide_t)1 << 31) && x_hi < ((wide_t)1 << 31) && w_min > -(1LL << 31) &&
                             w_max < (1LL << 31);
    // And when no sum of C_in products can leave int64 (C_in * |x|max * |w|max < 2^62), the
    // same sums without overflow checks, which vectorise (a frame's pipelines plan every
    // MVAU: this loop was most of a pipeline's 20 ms build).
    const wide_t x_abs_max = std::max(-x_lo, x_hi), w_abs_max = std::max(-(wide_t)w_min, (wide_t)w_max);
    const bool no_int64_overflow = narrow_raws && (wide_t)C_in * x_abs_max * w_abs_max < ((wide_t)1 << 62);
    for (int o = 0; o < C_out; ++o) {
        wide_t pos = 0, neg = 0, abs = 0;
        bool too_big = false, done = false;
        if (no_int64_overflow) {
            const std::int64_t xl = (std::int64_t)x_lo, xh = (std::int64_t)x_hi;
            std::int64_t p64 = 0, n64 = 0, a64 = 0;
            const std::int64_t* row = m.data() + (std::size_t)o * C_in;
            for (int c = 0; c < C_in; ++c) {
                const std::int64_t a = xl * row[c], b = xh * row[c];
                const std::int64_t hi = a > b ? a : b, lo = a < b ? a : b;
                p64 += hi > 0 ? hi : 0;
                n64 += lo < 0 ? lo : 0;
                a64 += hi > -lo ? hi : -lo;
            }
            pos = p64, neg = n64, abs = a64;
            done = true;
        } else if (narrow_raws) {
            const std::int64_t xl = (std::int64_t)x_lo, xh = (std::int64_t)x_hi;
            std::int64_t p64 = 0, n64 = 0, a64 = 0;
            bool ovf = false;
            for (int c = 0; c < C_in; ++c) {
                const std::int64_t wv = m[(std::size_t)o * C_in + c];
                const std::int64_t a = xl * wv, b = xh * wv;
                const std::int64_t hi = std::max(a, b), lo = std::min(a, b);
                ovf |= __builtin_add_overflow(p64, std::max(hi, (std::int64_t)0), &p64);
                ovf |= __builtin_add_overflow(n64, std::min(lo, (std::int64_t)0), &n64);
                ovf |= __builtin_add_overflow(a64, std::max(hi, -lo), &a64);
            }
            if (!ovf) {
                pos = p64, neg = n64, abs = a64;
                done = true;
            }
        }
        for (int c = 0; c < C_in && !too_big && !done; ++c) {
            const wide_t wv = m[(std::size_t)o * C_in + c];
            const wide_t a = x_lo * wv, b = x_hi * wv;  // |a|, |b| <= 2^126
            const wide_t hi = std::max(a, b), lo = std::min(a, b);
            too_big = __builtin_add_overflow(pos, std::max(hi, (wide_t)0), &pos) ||
                      __builtin_add_overflow(neg, std::min(lo, (wide_t)0), &neg) ||
                      __builtin_add_overflow(abs, std::max(hi, -lo), &abs);
        }
        const wide_t b = bias_acc_[(std::size_t)o];
        wide_t pos_acc = 0, neg_acc = 0;
        if (too_big || !shifted_within(pos, acc_shift, 0, acc_hi, &pos_acc) ||
            !shifted_within(neg, acc_shift, acc_lo, 0, &neg_acc) || pos_acc + std::max(b, (wide_t)0) > acc_hi ||
            neg_acc + std::min(b, (wide_t)0) < acc_lo)
            return fallback("a partial sum of output channel " + std::to_string(o) + " can reach " +
                            (too_big ? std::string("beyond 2^127 raw products")
                                     : "[" + to_str(neg) + ", " + to_str(pos) + "] raw products plus Q_Acc(bias) " +
                                           to_str(b)) +
                            ", which Acc " + cfg_.acc.str() + " cannot hold (the overflow counters need the loop)");
        abs_max = std::max(abs_max, abs);
    }

    // 5. The GEMM of the raw integers is exact when every partial sum is an integer the
    // floating type holds exactly — or when an integer kernel's int32 partial sums cannot
    // overflow: for 8-bit raws on a CPU with AVX-512 VNNI (kernels/mvau_int8.hpp: inputs as
    // bytes u = x + 128 (signed) or x (unsigned), in [0, 255]; |every partial sum of u*w|
    // <= 255 * sum_c |w[o][c]| < 2^31, and the bias correction 128 * sum_c w[o][c] is
    // smaller still), or for int16 raws on a CPU with AVX2 (kernels/mvau_int16.hpp: |every
    // partial sum, pair sums included| <= X * sum_c |w[o][c]| < 2^31, X the largest |raw|
    // of Input). Either way the int32 result is the exact sum of raw products, the same
    // integer the float GEMM gives. VNNI first (4 products an instruction and lane), then
    // AVX2 (2), then float.
    // The largest sum_c |w[o][c]| over o (|w| < 2^31 here and C_in <= 2^31: no int64 overflow).
    auto max_abs_row = [&]() {
        std::int64_t best = 0;
        for (int o = 0; o < C_out; ++o) {
            std::int64_t a = 0;
            for (int c = 0; c < C_in; ++c) {
                const std::int64_t v = m[(std::size_t)o * C_in + c];
                a += v < 0 ? -v : v;
            }
            best = std::max(best, a);
        }
        return (wide_t)best;
    };
    std::string kind, bound;
    const bool in8 = cfg_.input.width <= 8;  // signed raws in [-128, 127], unsigned in [0, 255]
    const bool in16 = cfg_.input.is_signed ? cfg_.input.width <= 16 : cfg_.input.width <= 15;
    const bool w16 = w_min >= -32768 && w_max <= 32767;
    const wide_t x_abs = std::max(-x_lo, x_hi);
    wide_t row_abs = -1;  // computed once, when an integer kernel is a candidate
    if (options_.int8_kernel && in8 && w_min >= -128 && w_max <= 127 && detail::int8_gemm_supported()) {
        row_abs = max_abs_row();
        if (255 * row_abs < ((wide_t)1 << 31)) {
            path_ = Path::Int8Gemm;
            kind = "int8 (AVX-512 VNNI)";
            bound = "8-bit raws, int32 partial sums <= " + to_str(255 * row_abs) + " < 2^31";
        }
    }
    if (path_ != Path::Int8Gemm && options_.int16_kernel && in16 && w16 && detail::int16_gemm_supported()) {
        if (row_abs < 0) row_abs = max_abs_row();
        if (x_abs * row_abs < ((wide_t)1 << 31)) {
            path_ = Path::Int16Gemm;
            kind = "int16 (AVX2)";
            bound = "int16 raws, int32 partial sums <= " + to_str(x_abs) + " * " + to_str(row_abs) + " = " +
                    to_str(x_abs * row_abs) + " < 2^31";
        }
    }
    const bool integer_kernel = path_ == Path::Int8Gemm || path_ == Path::Int16Gemm;
    if (!integer_kernel && abs_max < kFloatExact) {
        path_ = Path::FloatGemm;
        kind = "float";
    } else if (!integer_kernel && abs_max < kDoubleExact) {
        path_ = Path::DoubleGemm;
        kind = "double";
    } else if (!integer_kernel) {
        return fallback("partial sums up to " + to_str(abs_max) +
                        " raw products exceed the exact integers of a double (2^53)");
    }
    // With a non-zero weight check 4 bounds the shift by Acc's width - 2; with none every
    // sum is 0 and any shift would do.
    acc_shift_ = w_min == 0 && w_max == 0 ? 0 : acc_shift;
    if (integer_kernel) {
        // The halves for run_shared_halves: each a C_out x C_in/2 matrix.
        halves_ = C_in % 2 == 0;
        std::array<std::vector<std::int64_t>, 2> half;
        if (halves_) {
            const int H = C_in / 2;
            for (int h = 0; h < 2; ++h) {
                half[h].resize((std::size_t)C_out * H);
                for (int o = 0; o < C_out; ++o)
                    std::copy_n(m.data() + (std::size_t)o * C_in + (std::size_t)h * H, H,
                                half[h].data() + (std::size_t)o * H);
            }
        }
        if (path_ == Path::Int8Gemm) {
            int8_.pack(m.data(), C_in, C_out, cfg_.input.is_signed);
            x_u8_.resize(int8_.x_stride());
            for (int h = 0; h < 2 && halves_; ++h) int8_half_[h].pack(half[h].data(), C_in / 2, C_out, cfg_.input.is_signed);
        } else {
            int16_.pack(m.data(), C_in, C_out);
            x_i16_.resize(int16_.x_stride());
            for (int h = 0; h < 2 && halves_; ++h) int16_half_[h].pack(half[h].data(), C_in / 2, C_out);
        }
        y_i32_.resize((std::size_t)C_out);
        reason_ = "exact " + kind + " GEMM: Mul " + cfg_.mul.str() + " holds every product and Acc " +
                  cfg_.acc.str() + " every partial sum exactly; " + bound;
        return true;
    }
    if (path_ == Path::FloatGemm) {
        wt_float_.assign(m.begin(), m.end());
        x_float_.resize((std::size_t)C_in);  // the pipeline's 1-pixel calls then never allocate
        y_float_.resize((std::size_t)C_out);
    } else {
        wt_double_.assign(m.begin(), m.end());
        x_double_.resize((std::size_t)C_in);
        y_double_.resize((std::size_t)C_out);
    }
    reason_ = "exact " + kind + " GEMM: Mul " + cfg_.mul.str() + " holds every product and Acc " + cfg_.acc.str() +
              " every partial sum exactly (|partial sum| <= " + to_str(abs_max) + " raw products < 2^" +
              (path_ == Path::FloatGemm ? "24" : "53") + ")";
    return true;
}

void MvauEngine::throw_bad_raw(const std::int64_t* in, std::size_t i) const {
    // mvau_layer checks the replicated stream for conv: report the index it would.
    const std::size_t C = (std::size_t)cfg_.in_channels;
    const bool fc = cfg_.variant == MvauVariant::Fc;
    const std::size_t index = fc ? i : (i / C) * (std::size_t)cfg_.neuron_fold() * C + i % C;
    throw InputError(std::string(fc ? "mvau fc input" : "mvau mac input") + "[" + std::to_string(index) +
                     "]: raw " + std::to_string(in[i]) + " is not a raw of " + cfg_.input.str());
}

void MvauEngine::check_input(const std::int64_t* in, std::size_t n) const {
    const std::int64_t lo = cfg_.input.min_raw(), hi = cfg_.input.max_raw();
    if (raws_within(in, n, lo, hi)) return;
    for (std::size_t i = 0; i < n; ++i)
        if (in[i] < lo || in[i] > hi) throw_bad_raw(in, i);
}

template <class T>
void MvauEngine::run_gemm(const std::int64_t* in, std::size_t pixels, std::int64_t* out, std::vector<T>& x,
                          std::vector<T>& y, const std::vector<T>& wt, MvauCounters& cnt) {
    using RowMajor = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    using ColMajor = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;
    const Eigen::Index C_in = cfg_.in_channels, C_out = cfg_.out_channels, P = (Eigen::Index)pixels;
    const std::size_t n_in = pixels * (std::size_t)C_in, n_out = pixels * (std::size_t)C_out;
    if (x.size() < n_in) x.resize(n_in);
    if (y.size() < n_out) y.resize(n_out);
    const std::int64_t lo = cfg_.input.min_raw(), hi = cfg_.input.max_raw();
    std::int64_t mn = lo, mx = hi;  // a min/max reduction vectorises, a bool one does not
    for (std::size_t i = 0; i < n_in; ++i) {
        const std::int64_t v = in[i];
        mn = v < mn ? v : mn;
        mx = v > mx ? v : mx;
        x[i] = (T)v;
    }
    if (mn < lo || mx > hi) check_input(in, n_in);  // throws with the first bad raw

    Eigen::Map<const RowMajor> X(x.data(), P, C_in);
    Eigen::Map<const ColMajor> Wt(wt.data(), C_in, C_out);
    Eigen::Map<RowMajor> Y(y.data(), P, C_out);
    Y.noalias() = X * Wt;

    // Every partial sum was an exactly held integer: Y is the exact sum of raw products.
    finish_outputs(y.data(), 0, pixels, out, cnt);
}

template <class T, class Kernel>
void MvauEngine::run_integer(const Kernel& k, std::vector<T>& x, std::int64_t offset, const std::int64_t* in,
                             std::size_t pixels, std::int64_t* out, MvauCounters& cnt) {
    const std::size_t C_in = (std::size_t)cfg_.in_channels, xs = k.x_stride();
    const std::size_t n_in = pixels * C_in;
    if (x.size() < pixels * xs) x.resize(pixels * xs);
    const std::int64_t lo = cfg_.input.min_raw(), hi = cfg_.input.max_raw();
    std::int64_t mn = lo, mx = hi;
    for (std::size_t p = 0; in && p < pixels; ++p) {
        const std::int64_t* xp = in + p * C_in;
        T* t = x.data() + p * xs;
        for (std::size_t c = 0; c < C_in; ++c) {
            const std::int64_t v = xp[c];
            mn = v < mn ? v : mn;
            mx = v > mx ? v : mx;
            // Exact for every raw of Input: bytes x + 128 or x (int8 kernel), int16s (int16).
            t[c] = (T)(v + offset);
        }
    }
    if (mn < lo || mx > hi) check_input(in, n_in);  // throws with the first bad raw
    // A chunk of rows at a time: its sums are converted while they are still in L1.
    const std::size_t chunk = chunk_rows();
    if (y_i32_.size() < chunk * (std::size_t)cfg_.out_channels) y_i32_.resize(chunk * (std::size_t)cfg_.out_channels);
    for (std::size_t p0 = 0; p0 < pixels; p0 += chunk) {
        const std::size_t n = std::min(chunk, pixels - p0);
        k.run(x.data() + p0 * xs, n, y_i32_.data());
        finish_outputs(y_i32_.data(), p0, n, out, cnt);
    }
}

std::size_t MvauEngine::chunk_rows() const {
    // About 16 KiB of int32 sums (half of a 32 KiB L1), whole 4-row blocks of the kernels.
    const std::size_t rows = 4096 / (std::size_t)std::max(1, cfg_.out_channels);
    return std::max<std::size_t>(4, rows & ~(std::size_t)3);
}

template <class T>
void MvauEngine::finish_outputs(const T* y, std::size_t row0, std::size_t pixels, std::int64_t* out,
                                MvauCounters& cnt) {
    // The accumulator of (pixel p, channel o) is exact and inside Acc's range (constructor,
    // check 4), so inside I: 32-bit arithmetic (twice the SIMD lanes) when Acc and Out fit
    // it, else 64-bit (every format fits 64 bits: signed W <= 64, unsigned W <= 63).
    const std::size_t C_out = (std::size_t)cfg_.out_channels;
    const int shift = acc_shift_, acc_frac = cfg_.acc.frac_bits();
    const std::int64_t* bias = bias_acc_.data();
    auto outputs = [&](auto int_type) {
        using I = decltype(int_type);
        using U = std::make_unsigned_t<I>;
        auto acc_of = [y, C_out, shift, bias](std::size_t p, std::size_t o) {
            return (I)((U)(I)y[p * C_out + o] << shift) + (I)bias[o];
        };
        if constexpr (std::is_same_v<T, std::int32_t>) {
            if (into_) {  // the next engine's packed input (set_output_into: every raw fits)
                const PackedInput L = into_->packed_input();
                auto to = [&](auto* dst) {
                    dst += row0 * L.stride;
                    return rectify_ ? fx::convert_rows_into<I, true>(pixels, C_out, acc_of, acc_frac, cfg_.output,
                                                                     dst, L.stride, L.offset)
                                    : fx::convert_rows_into<I, false>(pixels, C_out, acc_of, acc_frac, cfg_.output,
                                                                      dst, L.stride, L.offset);
                };
                return L.bytes == 1 ? to((std::uint8_t*)into_->packed_data()) : to((std::int16_t*)into_->packed_data());
            }
            if (window_) {  // the chunk's rows into scratch, then into their windows' maxima
                auto& rows = window_rows_;
                if (rows.size() < pixels * C_out) rows.resize(pixels * C_out);
                const std::uint64_t n =
                    rectify_ ? fx::convert_rows<I, true>(pixels, C_out, acc_of, acc_frac, cfg_.output, rows.data())
                             : fx::convert_rows<I, false>(pixels, C_out, acc_of, acc_frac, cfg_.output, rows.data());
                for (std::size_t r = 0; r < pixels; ++r) {
                    const std::size_t R = row0 + r;
                    const std::int64_t* v = rows.data() + r * C_out;
                    std::int64_t* m = out + (R / window_) * C_out;
                    if (R % window_ == 0)
                        std::copy_n(v, C_out, m);
                    else
                        for (std::size_t c = 0; c < C_out; ++c) m[c] = v[c] > m[c] ? v[c] : m[c];
                }
                return n;
            }
        }
        std::int64_t* o = out + row0 * C_out;
        return rectify_ ? fx::convert_rows<I, true>(pixels, C_out, acc_of, acc_frac, cfg_.output, o)
                        : fx::convert_rows<I, false>(pixels, C_out, acc_of, acc_frac, cfg_.output, o);
    };
    const bool narrow = fx::raws_fit_int32(cfg_.acc) && fx::raws_fit_int32(cfg_.output);
    cnt.output += narrow ? outputs(std::int32_t{}) : outputs(std::int64_t{});
    cnt.bias += bias_overflows_per_pixel_ * pixels;
    // Mul and Acc overflows are provably 0 (constructor, checks 3 and 4).
}

void MvauEngine::run(const std::int64_t* in, std::size_t pixels, Frame& out, MvauCounters* counters) {
    const std::size_t n_out = pixels * (std::size_t)cfg_.out_channels;
    MvauCounters local;
    switch (path_) {
        case Path::Reference:
            check_input(in, pixels * (std::size_t)cfg_.in_channels);
            out.resize(n_out);
            detail::mvau_mac_core(cfg_, ref_weights_, in, pixels, (std::size_t)cfg_.in_channels, 0,
                                  cfg_.variant == MvauVariant::Fc, out.data(), local);
            break;
        case Path::Int8Gemm:
        case Path::Int16Gemm: {
            std::int64_t* o = output_rows(out, pixels);
            if (pixels == 0) break;
            if (path_ == Path::Int8Gemm)
                run_integer(int8_, x_u8_, int8_.x_bias, in, pixels, o, local);
            else
                run_integer(int16_, x_i16_, 0, in, pixels, o, local);
            break;
        }
        case Path::FloatGemm:
        case Path::DoubleGemm:
            if (pixels == 0) {
                out.clear();
                break;
            }
            out.resize(n_out);
            if (path_ == Path::FloatGemm)
                run_gemm(in, pixels, out.data(), x_float_, y_float_, wt_float_, local);
            else
                run_gemm(in, pixels, out.data(), x_double_, y_double_, wt_double_, local);
            break;
    }
    add_counters(local, counters);
}

void MvauEngine::run(const Frame& in, Frame& out, MvauCounters* counters) {
    const bool fc = cfg_.variant == MvauVariant::Fc;
    const std::size_t pixels = items_of(in.size(), (std::size_t)cfg_.in_channels,
                                        fc ? "mvau fc input" : "mvau conv buffer input", fc ? "vector" : "pixel");
    if (&in == &out) {
        in_copy_.assign(in.begin(), in.end());
        run(in_copy_.data(), pixels, out, counters);
    } else {
        run(in.data(), pixels, out, counters);
    }
}

void MvauEngine::add_counters(const MvauCounters& run, MvauCounters* total) {
    if (!total) return;
    total->mul += run.mul;
    total->acc += run.acc;
    total->bias += run.bias;
    total->output += run.output;
}

std::int64_t* MvauEngine::output_rows(Frame& out, std::size_t pixels) {
    if (into_) {  // out is not touched (a pooled buffer keeps its size)
        into_->packed_rows(pixels);
        return nullptr;
    }
    if (window_) {
        if (pixels % window_ != 0)
            throw std::logic_error("mvau window max: " + std::to_string(pixels) + " rows are not whole windows of " +
                                   std::to_string(window_));
        out.resize(pixels / window_ * (std::size_t)cfg_.out_channels);
        return out.data();
    }
    out.resize(pixels * (std::size_t)cfg_.out_channels);
    return out.data();
}

MvauEngine::PackedInput MvauEngine::packed_input() const {
    if (path_ == Path::Int8Gemm) return {1, int8_.x_stride(), int8_.x_bias};
    if (path_ == Path::Int16Gemm) return {2, int16_.x_stride(), 0};
    return {};
}

void* MvauEngine::packed_data() {
    return path_ == Path::Int8Gemm ? (void*)x_u8_.data() : (void*)x_i16_.data();
}

void* MvauEngine::packed_rows(std::size_t pixels) {
    prepacked_pixels_ = pixels;
    if (path_ == Path::Int8Gemm) {
        if (x_u8_.size() < pixels * int8_.x_stride()) x_u8_.resize(pixels * int8_.x_stride());
        return x_u8_.data();
    }
    if (x_i16_.size() < pixels * int16_.x_stride()) x_i16_.resize(pixels * int16_.x_stride());
    return x_i16_.data();
}

bool MvauEngine::set_output_into(MvauEngine* next) {
    if (!next) {
        into_ = nullptr;
        return true;
    }
    const bool integer = path_ == Path::Int8Gemm || path_ == Path::Int16Gemm;
    if (!integer || window_ || next == this || next->packed_input().bytes == 0 ||
        next->cfg_.in_channels != cfg_.out_channels || !holds_exactly(next->cfg_.input, cfg_.output))
        return false;
    into_ = next;
    return true;
}

bool MvauEngine::set_output_window_max(std::size_t window) {
    if (window > 0 && (into_ || (path_ != Path::Int8Gemm && path_ != Path::Int16Gemm))) return false;
    window_ = window;
    return true;
}

void MvauEngine::run_prepacked(std::size_t pixels, Frame& out, MvauCounters* counters) {
    if (pixels != prepacked_pixels_ || packed_input().bytes == 0)
        throw std::logic_error("mvau run_prepacked: " + std::to_string(pixels) + " pixels asked, " +
                               std::to_string(prepacked_pixels_) + " packed by the producer");
    MvauCounters local;
    std::int64_t* o = output_rows(out, pixels);
    if (pixels > 0) {
        if (path_ == Path::Int8Gemm)
            run_integer(int8_, x_u8_, int8_.x_bias, nullptr, pixels, o, local);
        else
            run_integer(int16_, x_i16_, 0, nullptr, pixels, o, local);
    }
    add_counters(local, counters);
}

// For the shared halves (mvau_engine_halves.cpp).
template void MvauEngine::finish_outputs<std::int32_t>(const std::int32_t*, std::size_t, std::size_t,
                                                       std::int64_t*, MvauCounters&);

}  // namespace hls4pc::kernels
