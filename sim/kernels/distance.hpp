// Squared Euclidean distances of the sampling stages (spec sections 6 and 7), shared by
// fps, knn and grouper.
//
// Fixed-point mode (the hardware): with acc = the distance format,
//   x_a = Q_acc(x)                         ("coordinate" conversion, per point and use)
//   c_a = Q_acc(c)                         ("center" conversion, once per center)
//   dx  = Q_acc(x_a - c_a)                 ("difference"; stand-alone fps subtracts c in
//                                            the point format: dx = Q_acc(x_a - c))
//   d2  = Q_acc(dx*dx + dy*dy + dz*dz)     ("d2"; products and sum exact)
// Distances compare as raws of acc. Double mode: the same formula in plain double
// arithmetic on the coordinates' values (no conversions, nothing counted) — it exists to
// reproduce reference vectors that were made in floating point.
#pragma once

#include <cstdint>
#include <limits>
#include <type_traits>
#include <string>
#include <vector>

#include "fixed/format.hpp"
#include "fixed/quantize.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

// ap_fixed<WL,IWL> (AP_TRN, AP_WRAP): the library's Point<WL,IWL> coordinate type.
fx::Format point_format(int WL, int IWL);

struct DistanceConfig {
    bool use_double = false;  // true: plain double arithmetic instead of `format`
    // The distance type acc_t (knn/grouper/fps+kNN: ap_fixed<32,22>; stand-alone fps:
    // ap_fixed<32,16>), TRN/WRAP.
    fx::Format format = fx::Format::make(32, 22, true);
    double INF = 1e4;           // the "no distance yet" value, converted into `format`
    bool INF_max_raw = false;   // true: INF is the largest raw of `format` (stand-alone fps)
    // true: the centroid's coordinates enter the subtraction in the point format (the
    // stand-alone fps); false: they are converted to `format` first (everything else).
    bool centroid_in_point_format = false;

    // The library's choices: knn, grouper and the fps+kNN composites ...
    static DistanceConfig knn_default();
    // ... and the stand-alone fps (ap_fixed<32,16>, INF = raw 0x7fffffff, centroid in the
    // point format).
    static DistanceConfig fps_default();
    // Plain double arithmetic; INF = +max double when INF_max_raw, else the INF value.
    static DistanceConfig double_precision(bool inf_max_raw = false, double inf = 1e4);

    // Throws InputError ("<where>: ...") for formats whose exact d2 would not fit 127 bits
    // (width > 63) or a non-finite INF.
    void validate(const std::string& where) const;
    std::string str() const;  // "ap_fixed<32,22>" or "double"
    std::int64_t inf_raw() const;
    double inf_double() const;
};

// Overflows of the distance conversions in one frame (each executed conversion counts).
struct DistanceCounts {
    std::uint64_t coordinate = 0;  // point coordinate -> acc (3 per distance evaluation)
    std::uint64_t center = 0;      // center coordinate -> acc (3 per center)
    std::uint64_t difference = 0;  // dx, dy, dz -> acc (3 per distance evaluation)
    std::uint64_t d2 = 0;          // sum of squares -> acc (1 per distance evaluation)
    void append_to(OverflowCounts& out, const std::string& prefix) const;
};

namespace detail {

// Computes d2 of every point to one center, counting as documented above. D is
// std::int64_t (raws of the distance format) or double.
template <class D>
class DistanceUnit {
public:
    DistanceUnit(const DistanceConfig& cfg, const fx::Format& pt, const Frame& points, int n)
        : cfg_(cfg), pt_(pt), points_(points), n_(n) {
        if constexpr (std::is_same_v<D, double>) {
            coord_d_.resize((std::size_t)n * 3);
            for (std::size_t j = 0; j < coord_d_.size(); ++j) coord_d_[j] = pt.to_double(points[j]);
        } else {
            acc_ = cfg.format;
            coord_a_.resize((std::size_t)n * 3);
            coord_ovf_.assign((std::size_t)n, 0);
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < 3; ++c) {
                    std::uint64_t o = 0;
                    coord_a_[(std::size_t)i * 3 + c] = fx::convert(points[(std::size_t)i * 3 + c], pt, acc_, &o);
                    coord_ovf_[(std::size_t)i] += (std::uint8_t)o;
                }
        }
    }

    D inf() const {
        if constexpr (std::is_same_v<D, double>) return cfg_.inf_double();
        else return cfg_.inf_raw();
    }
    // The value -1 in the distance type (FPS's initial maximum; wraps like the library's
    // `acc_t maxd = -1` when the format cannot hold -1).
    D minus_one() const {
        if constexpr (std::is_same_v<D, double>) return -1.0;
        else return fx::from_double(-1.0, acc_);
    }

    // Sets the center to point `index` of the frame.
    void set_center(int index, DistanceCounts& counts) {
        const std::int64_t* c = points_.data() + (std::size_t)index * 3;
        for (int k = 0; k < 3; ++k) {
            if constexpr (std::is_same_v<D, double>) {
                center_d_[k] = pt_.to_double(c[k]);
            } else if (cfg_.centroid_in_point_format) {
                center_raw_[k] = c[k];
            } else {
                center_raw_[k] = fx::convert(c[k], pt_, acc_, &counts.center);
            }
        }
    }

    D d2(int i, DistanceCounts& counts) const {
        if constexpr (std::is_same_v<D, double>) {
            const double* p = coord_d_.data() + (std::size_t)i * 3;
            const double dx = p[0] - center_d_[0], dy = p[1] - center_d_[1], dz = p[2] - center_d_[2];
            return dx * dx + dy * dy + dz * dz;
        } else {
            const std::int64_t* p = coord_a_.data() + (std::size_t)i * 3;
            counts.coordinate += coord_ovf_[(std::size_t)i];
            const fx::Format& cf = cfg_.centroid_in_point_format ? pt_ : acc_;
            std::int64_t d[3];
            for (int k = 0; k < 3; ++k)
                d[k] = fx::convert(fx::sub(fx::exact(p[k], acc_), fx::exact(center_raw_[k], cf)), acc_,
                                   &counts.difference);
            fx::Exact s = fx::mul(d[0], acc_, d[0], acc_);
            s = fx::add(s, fx::mul(d[1], acc_, d[1], acc_));
            s = fx::add(s, fx::mul(d[2], acc_, d[2], acc_));
            return fx::convert(s, acc_, &counts.d2);
        }
    }

    const fx::Format& acc() const { return acc_; }

    // ---- The fast exact path (fixed point only) -------------------------------------------
    // plan_fast() decides, once a frame, whether d2 of every pair of the frame's points can
    // be computed with plain integer arithmetic and no conversion acting; d2_all() then
    // computes all N distances to the current center. Exactness: the centers are points of
    // the same frame and both enter the subtraction as their converted raws a = Q_acc(x)
    // (coord_a_, the very values d2() subtracts), so every difference a_i - a_c lies in
    // [-R, R] with R = max(a) - min(a) over the frame, per axis. When R <= max_raw(acc)
    // the difference is inside acc (lowest raw <= -max_raw <= -R): Q_acc leaves it alone
    // and counts nothing. The exact sum of squares s = dx^2 + dy^2 + dz^2 (2F fractional
    // bits, F = acc's, 0 <= F <= 62) is in [0, S], S = Rx^2 + Ry^2 + Rz^2 < 2^62, so it is
    // exact in int64 (in int32 when S < 2^31); s >= 0, so TRN and TRN_ZERO both give
    // floor(s / 2^F) = s >> F, and s >> F <= S >> F <= max_raw(acc) means no overflow.
    // The coordinate conversions are the same as the generic path's and are counted the
    // same way (coord_ovf_ per evaluation), the center's in set_center().
    bool plan_fast() {
        fast_ = false;
        if constexpr (std::is_same_v<D, double>) {
            return false;
        } else {
            const int F = acc_.frac_bits();
            if (cfg_.centroid_in_point_format || acc_.width > 32 || F < 0 || F > 62 ||
                (acc_.quant != fx::Quant::TRN && acc_.quant != fx::Quant::TRN_ZERO) || n_ < 1)
                return false;
            fx::wide_t S = 0;
            for (int k = 0; k < 3; ++k) {
                std::int64_t lo = coord_a_[(std::size_t)k], hi = lo;
                for (int i = 1; i < n_; ++i) {
                    const std::int64_t v = coord_a_[(std::size_t)i * 3 + k];
                    lo = v < lo ? v : lo;
                    hi = v > hi ? v : hi;
                }
                const fx::wide_t R = (fx::wide_t)hi - lo;
                if (R > acc_.max_raw()) return false;
                S += R * R;
            }
            if (S >= ((fx::wide_t)1 << 62) || (S >> F) > acc_.max_raw()) return false;
            narrow_ = S < ((fx::wide_t)1 << 31) && F < 31;
            xyz32_.resize((std::size_t)n_ * 3);
            coord_ovf_total_ = 0;
            for (int i = 0; i < n_; ++i) coord_ovf_total_ += coord_ovf_[(std::size_t)i];
            for (int k = 0; k < 3; ++k)  // structure of arrays: x..., y..., z... (vectorises)
                for (int i = 0; i < n_; ++i)
                    xyz32_[(std::size_t)k * n_ + i] = (std::int32_t)coord_a_[(std::size_t)i * 3 + k];
            fast_ = true;
            return true;
        }
    }
    bool fast() const { return fast_; }
    // The fast path's d2 of every point to the current center (plan_fast() returned true):
    // the same values and counts as d2(i) for i = 0..N-1.
    void d2_all(std::int32_t* out, DistanceCounts& counts) const {
        counts.coordinate += coord_ovf_total_;
        // Locals, not members, in the loops: a store to out may alias *this (an int32 out
        // and the int n_), which would reload n_ every value and keep the loops scalar.
        const int F = acc_.frac_bits(), n = n_;
        const std::int32_t* xs = xyz32_.data();
        const std::int32_t *ys = xs + n, *zs = ys + n;
        if (narrow_) {
            const std::int32_t cx = (std::int32_t)center_raw_[0], cy = (std::int32_t)center_raw_[1],
                               cz = (std::int32_t)center_raw_[2];
            for (int i = 0; i < n; ++i) {
                const std::int32_t dx = xs[i] - cx, dy = ys[i] - cy, dz = zs[i] - cz;
                out[i] = (dx * dx + dy * dy + dz * dz) >> F;
            }
        } else {
            const std::int64_t cx = center_raw_[0], cy = center_raw_[1], cz = center_raw_[2];
            for (int i = 0; i < n; ++i) {
                const std::int64_t dx = xs[i] - cx, dy = ys[i] - cy, dz = zs[i] - cz;
                out[i] = (std::int32_t)((dx * dx + dy * dy + dz * dz) >> F);
            }
        }
    }

private:
    const DistanceConfig& cfg_;
    fx::Format pt_;
    const Frame& points_;
    int n_;
    fx::Format acc_;
    std::vector<std::int64_t> coord_a_;
    std::vector<std::uint8_t> coord_ovf_;
    std::vector<double> coord_d_;
    std::int64_t center_raw_[3] = {0, 0, 0};
    bool fast_ = false, narrow_ = false;
    std::vector<std::int32_t> xyz32_;
    std::uint64_t coord_ovf_total_ = 0;
    double center_d_[3] = {0, 0, 0};
};

// Throws unless `points` holds 3*n raws of `pt`.
void check_points(const Frame& points, int n, const fx::Format& pt, const std::string& where);

}  // namespace detail
}  // namespace hls4pc::kernels
