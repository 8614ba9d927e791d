// Shared helpers of the sampling-stage tests: random point clouds (with duplicate points and
// coarse coordinates, so that distance ties happen) and the translation of a kernel
// DistanceConfig into the golden models' plain description.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "golden/sampling_reference.hpp"
#include "kernels/distance.hpp"
#include "support/random_ints.hpp"

namespace sampling_test {

using testsupport::uniform;

// 3*n raws of ap_fixed<wl,iwl>: a mix of full-range raws, raws from a small set of levels
// (ties) and copies of earlier points (duplicates).
inline std::vector<std::int64_t> random_points(std::mt19937_64& rng, int n, int wl) {
    const std::int64_t lo = -(std::int64_t(1) << (wl - 1)), hi = (std::int64_t(1) << (wl - 1)) - 1;
    std::vector<std::int64_t> p;
    p.reserve((std::size_t)n * 3);
    const int style = uniform(rng, 0, 2);
    for (int i = 0; i < n; ++i) {
        if (i > 0 && rng() % 5 == 0) {  // duplicate of an earlier point
            const int j = uniform(rng, 0, i - 1);
            for (int c = 0; c < 3; ++c) p.push_back(p[(std::size_t)j * 3 + c]);
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            std::int64_t v;
            if (style == 0) {
                v = lo + (std::int64_t)(rng() % (std::uint64_t)(hi - lo + 1));
            } else if (style == 1) {  // few levels: many equal distances
                v = std::min<std::int64_t>(hi, std::max<std::int64_t>(lo, (std::int64_t)uniform(rng, -3, 3) * (std::int64_t(1) << (wl / 3))));
            } else {  // small values (no wrap), moderately dense
                const std::int64_t span = std::min<std::int64_t>(hi, 1 << std::min(wl - 1, 10));
                v = -span + (std::int64_t)(rng() % (std::uint64_t)(2 * span + 1));
                v = std::max(lo, std::min(hi, v));
            }
            p.push_back(v);
        }
    }
    return p;
}

inline golden::DistSpec spec_of(const hls4pc::kernels::DistanceConfig& d) {
    golden::DistSpec s;
    s.use_double = d.use_double;
    s.w = d.format.width;
    s.i = d.format.int_bits;
    s.inf = d.INF;
    s.inf_max = d.INF_max_raw;
    s.centroid_point = d.centroid_in_point_format;
    return s;
}

// A random distance config: the library's, a random (often narrow, wrapping) ap_fixed, or
// double precision.
inline hls4pc::kernels::DistanceConfig random_distance(std::mt19937_64& rng, int point_frac) {
    hls4pc::kernels::DistanceConfig d;
    switch (uniform(rng, 0, 4)) {
        case 0: break;  // ap_fixed<32,22>, INF 1e4
        case 1: d.format = hls4pc::fx::Format::make(32, 16, true); break;
        case 2: d.use_double = true; break;
        default: {
            const int w = uniform(rng, 4, 40);
            int i = uniform(rng, -2, w + 2);
            // keep the binary points of point and acc formats within 60 bits
            if (std::abs((w - i) - point_frac) > 50) i = w - point_frac;
            d.format = hls4pc::fx::Format::make(w, i, true);
        }
    }
    d.INF_max_raw = rng() % 4 == 0;
    if (rng() % 3 == 0) d.INF = std::ldexp(1.0, uniform(rng, -4, 12)) * (1 + (rng() % 8) / 8.0);
    return d;
}

}  // namespace sampling_test
