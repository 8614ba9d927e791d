// Farthest point sampling (spec section 6).
//
//   dist[i] = INF for all i;  far = init_farthest
//   for s = 0..NPOINT-1:
//     emit far;  center = point[far]
//     maxd = -1, maxidx = 0
//     for i = 0..N-1:  d = d2(i, center)                    (kernels/distance.hpp)
//                      if d < dist[i]: dist[i] = d          (strict)
//                      if dist[i] > maxd: maxd = dist[i], maxidx = i   (strict, first max wins)
//     far = maxidx
//
// Input: N point words (3 x ap_fixed<WL,IWL>, x in the low bits). Output: NPOINT index words
// ap_uint<16>. The stand-alone `fps` uses DistanceConfig::fps_default() (ap_fixed<32,16>,
// INF = raw 0x7fffffff, centroid in the point format); the fps+kNN kinds and grouper_fps
// use DistanceConfig::knn_default() (ap_fixed<32,22>, INF 1e4, centroid converted).
#pragma once

#include <cstdint>
#include <vector>

#include "kernels/distance.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

struct FpsConfig {
    int WL = 32;             // point coordinate bits
    int IWL = 16;            // point coordinate integer bits
    int N = 512;             // points a frame, 1..65536 (indices are ap_uint<16>)
    int NPOINT = 256;        // samples emitted
    int UF = 4;              // distance PEs (unroll factor); timing only, no effect on bits
    int init_farthest = 0;   // first sample (S1 vectors: 505), 0..N-1
    DistanceConfig distance = DistanceConfig::fps_default();

    void validate() const;  // throws InputError naming the field
    fx::Format point() const { return point_format(WL, IWL); }
    // Default loop model: N (read) + N (dist init) + NPOINT * ceil(N/UF).
};

using FpsCounters = DistanceCounts;
inline OverflowCounts overflows_of(const FpsCounters& c) {
    OverflowCounts out;
    c.append_to(out, "");
    return out;
}

// `points`: 3*N raws of ap_fixed<WL,IWL> (x, y, z per point). Returns the NPOINT indices.
std::vector<std::int64_t> fps_sample(const FpsConfig& config, const Frame& points, FpsCounters* counters = nullptr);

}  // namespace hls4pc::kernels
