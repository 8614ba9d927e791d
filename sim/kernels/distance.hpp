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
    double center_d_[3] = {0, 0, 0};
};

// Throws unless `points` holds 3*n raws of `pt`.
void check_points(const Frame& points, int n, const fx::Format& pt, const std::string& where);

}  // namespace detail
}  // namespace hls4pc::kernels
