// The grouper (spec section 7) and the "sampling plus kNN" composite kinds.
//
// grouper-urs / grouper-fps (library grouper_urs / grouper_fps):
//   inputs : N point words (3 x ap_fixed<WL,IWL>, x low) and N feature words (D lanes of
//            the feature format, channel 0 low)
//   sampling: URS (N-1 LFSR steps) or FPS (ap_fixed<32,22>, INF 1e4, from init_farthest)
//   kNN    : selection sort (S neighbours) around each sampled point
//   outputs: new-xyz stream: G point words (the centers, in sample order);
//            new-points stream: G*S words of 2D lanes, group-major, neighbour-minor:
//            lanes 0..D-1 = feature(idx[k]), lanes D..2D-1 = feature(center)
// urs-knn-selection/-insertion, fps-knn-selection/-insertion (library urs_knn_* /
// fps_knn_*): input N point words; output NPOINT*K point words, the neighbours of each
// sampled point in kNN order (no centers, no features).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "kernels/distance.hpp"
#include "kernels/fps.hpp"
#include "kernels/kernel_common.hpp"
#include "kernels/knn.hpp"
#include "kernels/lfsr.hpp"
#include "kernels/urs.hpp"

namespace hls4pc::kernels {

enum class Sampling : std::uint8_t { URS, FPS };
std::string_view to_string(Sampling s);
Sampling parse_sampling(std::string_view text);  // "urs" / "fps" (either case)

// What the sampling + kNN kinds count in one frame.
struct SamplingKnnCounters {
    UrsCounters urs;         // URS sampling (index wraps)
    DistanceCounts fps;      // FPS sampling distances
    KnnCounters knn;         // kNN distances, float swap, INF hazard
    std::uint64_t feature = 0;  // grouper only: feature -> output feature format
    // "urs.index", "fps.coordinate", ..., "knn.d2", "knn.float_swap", "feature".
    OverflowCounts overflows() const;
    OverflowCounts hazards() const { return {{"knn.inf_hazard", knn.inf_hazard}}; }
};

// ---- urs-knn-* / fps-knn-* ---------------------------------------------------------------

struct SampleKnnConfig {
    Sampling sampling = Sampling::URS;
    KnnSort sort = KnnSort::Selection;
    int WL = 32;            // point coordinate bits
    int IWL = 16;           // point coordinate integer bits
    int N = 512;            // points a frame, 1..65536
    int NPOINT = 256;       // sampled centers
    int K = 16;             // neighbours a center
    int PEs = 4;            // distance PEs; timing only
    LfsrConfig lfsr;        // URS: SEED_WIDTH (16), taps, seed 42, reset policy
    int init_farthest = 0;  // FPS: first sample
    // Distances of both the FPS and the kNN (library: ap_fixed<32,22>, INF 1e4).
    DistanceConfig distance = DistanceConfig::knn_default();

    void validate() const;
    fx::Format point() const { return point_format(WL, IWL); }
    std::string kind() const;  // "urs-knn-selection", ...
};

struct SampleKnnResult {
    std::vector<std::int64_t> sampled;     // NPOINT center indices
    std::vector<std::int64_t> neighbours;  // NPOINT*K indices, group-major
    Frame grouped;                         // NPOINT*K points (3 raws each): the output stream
    SamplingKnnCounters counters;
};

class SampleKnnKernel {
public:
    explicit SampleKnnKernel(const SampleKnnConfig& config);  // validates
    // `points`: 3*N raws of ap_fixed<WL,IWL>.
    SampleKnnResult run_frame(const Frame& points);
    const SampleKnnConfig& config() const { return config_; }

private:
    SampleKnnConfig config_;
    Lfsr lfsr_;
};

// ---- grouper-urs / grouper-fps -------------------------------------------------------------

struct GrouperConfig {
    Sampling sampling = Sampling::URS;
    KnnSort sort = KnnSort::Selection;  // the library's grouper uses selection sort
    int WL = 32;            // point coordinate bits
    int IWL = 16;           // point coordinate integer bits
    int N = 512;            // points a frame, 1..65536
    int G = 256;            // groups (sampled centers), 0..N
    int S = 16;             // neighbours a group
    int PEs = 4;            // distance PEs X; timing only
    int D = 32;             // feature channels
    LfsrConfig lfsr;        // URS: SEED_WIDTH (16), taps, seed 42, reset policy
    int init_farthest = 0;  // FPS: first sample
    // Feature format of the input words (library Embedding<D>: ap_fixed<32,16>; the
    // PointMLP-Lite pipeline passes the preceding layer's 8-bit output format).
    fx::Format feature = fx::Format::make(32, 16, true);
    // Format of the output vectors; nullopt = the feature format (no conversion, the
    // library). When set, every output value is converted (counted as "feature").
    std::optional<fx::Format> output_feature;
    DistanceConfig distance = DistanceConfig::knn_default();  // FPS and kNN distances
    bool fps_float_swap = true;  // grouper_fps's float temporary in the selection swap

    void validate() const;
    fx::Format point() const { return point_format(WL, IWL); }
    fx::Format output_format() const { return output_feature ? *output_feature : feature; }
    std::string kind() const;  // "grouper-urs" / "grouper-fps"
    // Loop model (spec section 8): N read + sampling + G * (kNN per group).
};

struct GrouperResult {
    std::vector<std::int64_t> sampled;     // G center indices
    std::vector<std::int64_t> neighbours;  // G*S indices, group-major
    Frame new_xyz;                         // G points (3 raws each)
    Frame new_points;                      // G*S vectors of 2D raws: neighbour then center
    SamplingKnnCounters counters;
};

class GrouperKernel {
public:
    explicit GrouperKernel(const GrouperConfig& config);  // validates
    // `points`: 3*N raws of ap_fixed<WL,IWL>; `features`: N*D raws of the feature format.
    GrouperResult run_frame(const Frame& points, const Frame& features);
    // The same into `r` (every field replaced; the buffers' capacity is reused).
    void run_frame(const Frame& points, const Frame& features, GrouperResult& r);
    const GrouperConfig& config() const { return config_; }

private:
    GrouperConfig config_;
    Lfsr lfsr_;
};

}  // namespace hls4pc::kernels
