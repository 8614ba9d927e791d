// k nearest neighbours (spec section 7) of a center among the N points of a frame.
//
// Selection sort (the paper's):
//   dist[i] = d2(i, center), idx[i] = i                         (kernels/distance.hpp)
//   for k = 0..K-1:  best = INF, b = k
//                    for i = k..N-1: if dist[i] < best: best = dist[i], b = i
//                    swap entries k and b of dist and idx;  neighbour k = idx[k]
// Insertion sort: K (dist, idx) slots start as (INF, 0); each point i in order goes before
//   the first slot with d2 < slot.dist (strict), the later slots shift down.
// Ties keep the earlier position. A distance >= INF is never chosen: when fewer than K
// points are nearer than INF, the slot keeps whatever sits there (selection: idx[k] of the
// current array; insertion: index 0). Each such slot is counted as an "INF hazard".
//
// grouper_fps stores the swapped-out distance through a `float` (library quirk): with
// float_swap the value written to dist[b] is Q_acc((float)dist[k]) — it differs from the
// raw only for |d2| >= 2^(24 - F) and, near the top of the range, can wrap negative.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "kernels/distance.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

enum class KnnSort : std::uint8_t { Selection, Insertion };
std::string_view to_string(KnnSort s);
KnnSort parse_knn_sort(std::string_view text);  // "selection" / "insertion" (also *_sort)

struct KnnConfig {
    int N = 512;   // points a frame, 1..65536 (indices are ap_uint<16>)
    int K = 16;    // neighbours a center, 1..N
    int PEs = 4;   // distance PEs X; timing only, no effect on bits
    KnnSort sort = KnnSort::Selection;
    DistanceConfig distance = DistanceConfig::knn_default();
    bool float_swap = false;  // grouper_fps's float temporary in the selection swap

    void validate() const;  // throws InputError naming the field
    // Loop model of spec section 8 for `centers` centers, after the N-cycle read:
    // selection: centers * (ceil(N/X) + sum_k ceil((N-k)/X) + K);
    // insertion: centers * (ceil(N/X) + K).
};

struct KnnCounters {
    DistanceCounts distance;
    std::uint64_t float_swap = 0;  // Q_acc((float)d) wrapped (float_swap only)
    std::uint64_t inf_hazard = 0;  // neighbour slots left unfilled (no point nearer than INF)
    OverflowCounts overflows() const;  // coordinate, center, difference, d2, float_swap
    OverflowCounts hazards() const;    // {"inf_hazard", n}
};

// The reusable engine: binds a frame of points (3*N raws of `point`) once, then finds the
// K neighbours of any point of it as center. Not thread-safe.
class KnnEngine {
public:
    KnnEngine(const KnnConfig& config, const fx::Format& point, const Frame& points);  // validates
    ~KnnEngine();
    KnnEngine(const KnnEngine&) = delete;
    KnnEngine& operator=(const KnnEngine&) = delete;
    // `points` must outlive the engine (it is read, not copied).
    // Appends the K neighbour indices of center point `center_index` to `out`.
    void neighbours(int center_index, std::vector<std::int64_t>& out, KnnCounters& counters);
    // True when this frame's distances take the exact integer fast path
    // (kernels/distance.hpp, DistanceUnit::plan_fast), false for the general conversions.
    bool fast_path() const;

    struct Impl;  // the fixed-point or double engine (knn.cpp)

private:
    Impl* impl_;
};

// All centers at once: returns centers.size() * K neighbour indices, group-major.
std::vector<std::int64_t> knn_neighbours(const KnnConfig& config, const fx::Format& point, const Frame& points,
                                         const std::vector<std::int64_t>& centers,
                                         KnnCounters* counters = nullptr);

// The grouped points: for each neighbour index, the 3 raws of that point (x, y, z).
Frame gather_points(const Frame& points, const std::vector<std::int64_t>& indices);

}  // namespace hls4pc::kernels
