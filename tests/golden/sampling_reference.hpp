// Golden models of the sampling stages (spec sections 5, 6, 7): the LFSR, URS, FPS, kNN
// (selection and insertion sort) and the grouper, written plainly in the spec's loop order
// with SystemC's sc_fix for every conversion (golden::Target). They never call hls4pc code;
// configurations are plain numbers and mode names.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "golden/sc_fixed_reference.hpp"

namespace golden {

// ---- LFSR: the state as a vector of bits, bit 0 first ----------------------------------------
class LfsrBits {
public:
    LfsrBits(int width, std::vector<int> taps, std::uint64_t seed) : taps_(std::move(taps)), bits_(width) {
        for (int j = 0; j < width; ++j) bits_[j] = (int)((seed >> j) & 1u);
    }
    std::uint64_t step() {
        int b = 0;
        for (int t : taps_) b ^= bits_[t];
        const int w = (int)bits_.size();
        for (int j = 0; j + 1 < w; ++j) bits_[j] = bits_[j + 1];  // s >> 1
        bits_[w - 1] = b;                                          // | b << (W-1)
        return value();
    }
    std::uint64_t value() const {
        std::uint64_t v = 0;
        for (int j = (int)bits_.size() - 1; j >= 0; --j) v = v * 2 + (std::uint64_t)bits_[j];
        return v;
    }

private:
    std::vector<int> taps_;
    std::vector<int> bits_;
};

// ---- URS --------------------------------------------------------------------------------------
// steps = n (stand-alone urs) or n - 1 (grouper / urs+kNN). Indices and offsets are stored in
// index_width bits (ap_uint<INDEX_WIDTH>); *wraps counts values that did not fit.
inline std::vector<std::int64_t> urs(int n, int npoint, int index_width, int steps, LfsrBits& lfsr,
                                     std::uint64_t* wraps = nullptr) {
    const std::uint64_t modulus = std::uint64_t(1) << index_width;
    std::vector<std::uint64_t> idx(n);
    for (int i = 0; i < n; ++i) {
        idx[i] = (std::uint64_t)i % modulus;
        if (wraps && (std::uint64_t)i >= modulus) ++*wraps;
    }
    for (int i = 0; i < steps; ++i) {
        const std::uint64_t s = lfsr.step();
        const std::uint64_t full = s % (std::uint64_t)(n - i);
        const std::uint64_t r = full % modulus;
        if (wraps && r != full) ++*wraps;
        const std::uint64_t t = idx[i];
        idx[i] = idx[i + r];
        idx[i + r] = t;
    }
    std::vector<std::int64_t> out;
    for (int i = 0; i < npoint; ++i) out.push_back((std::int64_t)idx[i]);
    return out;
}

// ---- distances -------------------------------------------------------------------------------
struct DistSpec {
    bool use_double = false;
    int w = 32, i = 22;           // acc = sc_fix<w, i, TRN, WRAP>
    double inf = 1e4;             // INF value ...
    bool inf_max = false;         // ... or the largest raw of acc
    bool centroid_point = false;  // stand-alone fps: centroid stays in the point format
};

struct Counts {
    std::uint64_t coordinate = 0, center = 0, difference = 0, d2 = 0, float_swap = 0, hazard = 0;
    std::uint64_t index = 0, feature = 0;
};

// A distance value: a raw of acc (fixed) or a double.
struct Dist {
    std::int64_t raw = 0;
    double d = 0;
};

class DistanceModel {
public:
    DistanceModel(const DistSpec& spec, int wl, int iwl, const std::vector<std::int64_t>& pts)
        : s_(spec), wl_(wl), iwl_(iwl), pts_(pts), acc_(spec.w, spec.i, true, "TRN", "WRAP") {}

    Dist inf() {
        Dist v;
        if (s_.use_double) {
            v.d = s_.inf_max ? std::numeric_limits<double>::max() : s_.inf;
        } else {
            v.raw = s_.inf_max ? (std::int64_t)((std::uint64_t(1) << (s_.w - 1)) - 1) : acc_.assign(s_.inf);
        }
        return v;
    }
    Dist minus_one() {
        Dist v;
        v.d = -1.0;
        if (!s_.use_double) v.raw = acc_.assign(-1.0);
        return v;
    }
    bool less(const Dist& a, const Dist& b) const { return s_.use_double ? a.d < b.d : a.raw < b.raw; }

    void set_center(int index, Counts& c) {
        for (int k = 0; k < 3; ++k) {
            const std::int64_t raw = pts_[(std::size_t)index * 3 + k];
            center_d_[k] = std::ldexp((double)raw, -(wl_ - iwl_));
            if (s_.use_double) continue;
            if (s_.centroid_point) {
                center_v_[k] = value_of(raw, wl_ - iwl_);
            } else {
                center_v_[k] = value_of(acc_.assign(value_of(raw, wl_ - iwl_)), s_.w - s_.i);
                if (acc_.overflowed()) ++c.center;
            }
        }
    }

    Dist d2(int p, Counts& c) {
        Dist out;
        if (s_.use_double) {
            double sum = 0;
            double dd[3];
            for (int k = 0; k < 3; ++k)
                dd[k] = std::ldexp((double)pts_[(std::size_t)p * 3 + k], -(wl_ - iwl_)) - center_d_[k];
            sum = dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2];
            out.d = sum;
            return out;
        }
        const int fa = s_.w - s_.i;
        sc_dt::sc_fxval diff[3];
        for (int k = 0; k < 3; ++k) {
            const std::int64_t xa = acc_.assign(value_of(pts_[(std::size_t)p * 3 + k], wl_ - iwl_));
            if (acc_.overflowed()) ++c.coordinate;
            const std::int64_t dk = acc_.assign(value_of(xa, fa) - center_v_[k]);
            if (acc_.overflowed()) ++c.difference;
            diff[k] = value_of(dk, fa);
        }
        out.raw = acc_.assign(diff[0] * diff[0] + diff[1] * diff[1] + diff[2] * diff[2]);
        if (acc_.overflowed()) ++c.d2;
        return out;
    }

    // The library grouper_fps's `float temp_dist = dists[k]; ... dists[bidx] = temp_dist;`
    Dist through_float(const Dist& v, Counts& c) {
        if (s_.use_double) return v;
        const float f = (float)value_of(v.raw, s_.w - s_.i).to_double();
        Dist out;
        out.raw = acc_.assign((double)f);
        if (acc_.overflowed()) ++c.float_swap;
        return out;
    }

private:
    DistSpec s_;
    int wl_, iwl_;
    const std::vector<std::int64_t>& pts_;
    Target acc_;
    sc_dt::sc_fxval center_v_[3];
    double center_d_[3] = {0, 0, 0};
};

// ---- FPS --------------------------------------------------------------------------------------
inline std::vector<std::int64_t> fps(const DistSpec& spec, int wl, int iwl, const std::vector<std::int64_t>& pts,
                                     int n, int npoint, int init, Counts& c) {
    DistanceModel m(spec, wl, iwl, pts);
    std::vector<Dist> dist(n, m.inf());
    std::vector<std::int64_t> out;
    int farthest = init;
    for (int s = 0; s < npoint; ++s) {
        out.push_back(farthest);
        m.set_center(farthest, c);
        Dist maxd = m.minus_one();
        int maxidx = 0;
        for (int i = 0; i < n; ++i) {
            const Dist d = m.d2(i, c);
            if (m.less(d, dist[i])) dist[i] = d;
            if (m.less(maxd, dist[i])) {
                maxd = dist[i];
                maxidx = i;
            }
        }
        farthest = maxidx;
    }
    return out;
}

// ---- kNN --------------------------------------------------------------------------------------
// Neighbours of each center (group-major, k per group).
inline std::vector<std::int64_t> knn(const DistSpec& spec, int wl, int iwl, const std::vector<std::int64_t>& pts,
                                     int n, int k_count, bool selection, bool float_swap,
                                     const std::vector<std::int64_t>& centers, Counts& c) {
    DistanceModel m(spec, wl, iwl, pts);
    const Dist inf = m.inf();
    std::vector<std::int64_t> out;
    for (std::int64_t center : centers) {
        m.set_center((int)center, c);
        if (selection) {
            std::vector<Dist> all_dists(n);
            std::vector<std::int64_t> all_indices(n);
            for (int i = 0; i < n; ++i) {
                all_dists[i] = m.d2(i, c);
                all_indices[i] = i;
            }
            for (int k = 0; k < k_count; ++k) {
                Dist min_dist = inf;
                int min_idx = k;
                for (int i = k; i < n; ++i)
                    if (m.less(all_dists[i], min_dist)) {
                        min_dist = all_dists[i];
                        min_idx = i;
                    }
                if (!m.less(min_dist, inf)) ++c.hazard;  // nothing nearer than INF
                const Dist tmp_dist = all_dists[k];
                const std::int64_t tmp_idx = all_indices[k];
                all_dists[k] = all_dists[min_idx];
                all_indices[k] = all_indices[min_idx];
                all_dists[min_idx] = float_swap ? m.through_float(tmp_dist, c) : tmp_dist;
                all_indices[min_idx] = tmp_idx;
            }
            for (int k = 0; k < k_count; ++k) out.push_back(all_indices[k]);
        } else {
            std::vector<Dist> knn_dists(k_count, inf);
            std::vector<std::int64_t> knn_idx(k_count, 0);
            int inserted = 0;
            for (int i = 0; i < n; ++i) {
                const Dist d2 = m.d2(i, c);
                for (int k = 0; k < k_count; ++k) {
                    if (m.less(d2, knn_dists[k])) {
                        for (int j = k_count - 1; j > k; --j) {
                            knn_dists[j] = knn_dists[j - 1];
                            knn_idx[j] = knn_idx[j - 1];
                        }
                        knn_dists[k] = d2;
                        knn_idx[k] = i;
                        ++inserted;
                        break;
                    }
                }
            }
            if (inserted < k_count) c.hazard += (std::uint64_t)(k_count - inserted);
            for (int k = 0; k < k_count; ++k) out.push_back(knn_idx[k]);
        }
    }
    return out;
}

// ---- grouper ----------------------------------------------------------------------------------
struct GrouperOut {
    std::vector<std::int64_t> sampled, neighbours, new_xyz, new_points;
};

// features: n*d raws; out_w/out_i/out_q/out_o: the output feature format (same as the input
// format = no conversion); feature raws are converted with sc_fix only when convert is true.
inline GrouperOut grouper(const std::vector<std::int64_t>& sampled, const std::vector<std::int64_t>& neighbours,
                          const std::vector<std::int64_t>& pts, const std::vector<std::int64_t>& features, int d,
                          int feat_frac, bool convert, Target* out_fmt, Counts& c, int s_count) {
    GrouperOut g;
    g.sampled = sampled;
    g.neighbours = neighbours;
    for (std::size_t s = 0; s < sampled.size(); ++s) {
        for (int k = 0; k < 3; ++k) g.new_xyz.push_back(pts[(std::size_t)sampled[s] * 3 + k]);
        for (int k = 0; k < s_count; ++k) {
            const std::int64_t nb = neighbours[s * (std::size_t)s_count + k];
            for (int half = 0; half < 2; ++half) {
                const std::int64_t which = half == 0 ? nb : sampled[s];
                for (int j = 0; j < d; ++j) {
                    std::int64_t raw = features[(std::size_t)which * d + j];
                    if (convert) {
                        raw = out_fmt->assign(value_of(raw, feat_frac));
                        if (out_fmt->overflowed()) ++c.feature;
                    }
                    g.new_points.push_back(raw);
                }
            }
        }
    }
    return g;
}

}  // namespace golden
