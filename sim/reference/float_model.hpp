// The float reference of a point-MLP classifier (docs/float-reference.md): the network of
// spec section 9 / docs/model-config.md evaluated in single precision with Eigen GEMMs, from
// the float weights (BN folded) of a weights file. It is the baseline of the fixed-vs-float
// comparison; with `normalization: anchor` it is also PointMLP-Elite's forward (spec 11).
//
//   embed (3 -> E) + ReLU
//   per stage: sample G centers (URS as the hardware: LFSR Fisher-Yates, N-1 steps; or FPS
//              in float), K neighbours by kNN on xyz in float (the model's knn_sort),
//              grouped vector [neighbour part (D), feature(center) (D)], where the neighbour
//              part is feature(neighbour) ('none') or alpha * (f(nbr) - f(center)) / (std +
//              1e-5) + beta ('anchor'); transfer (2D -> W) + ReLU; pre blocks on G*K pixels;
//              max over K; pos blocks on G pixels; next stage's xyz = the centers' xyz
//   a block:   net1 (W -> W*r) + ReLU, net2 (W*r -> W) [+ block input], ReLU
//   global max over the last G; fc1 + ReLU ... fcN -> logits
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graph/model_spec.hpp"
#include "io/weights_file.hpp"
#include "kernels/lfsr.hpp"

namespace hls4pc::reference {

// Per stage of the model: the sampled center indices (G) and the neighbour indices (G*K,
// group-major), indices into that stage's input points.
struct Grouping {
    std::vector<std::int64_t> sampled, neighbours;
};

struct FloatResult {
    std::vector<float> logits;  // classes
    int predicted = -1;         // argmax, first max wins
    std::vector<Grouping> grouping;  // what was used, per stage
    // With keep_layers: every MVAU layer's output (BN folded, BEFORE its ReLU and, for a
    // net2 with skip connections, before the residual add), flat pixel-major channel-minor
    // (pixels of a grouped layer = G*K, group-major, neighbour-minor), by layer name
    // (embed, s1.transfer, s1.pre0.net1, ... fc3).
    std::map<std::string, std::vector<float>> layers;
};

struct FloatOptions {
    // URS: the hardware's LFSR (hw config `lfsr`). Every stage's grouper restarts it from
    // `seed` at the start of the frame. run() is stateless, so LfsrReset::FreeRunning cannot
    // be reproduced (it behaves as the first frame after reset): pass `given` instead.
    kernels::LfsrConfig lfsr;
};

class FloatModel {
public:
    // Uses weight_float/bias_float of every layer. Throws InputError naming the layer if one
    // is absent (or has no float weights), if a shape does not match the topology (the first
    // that does not fit, in network order), if the file has a layer the model does not, or,
    // for 'anchor' normalisation, naming the stage whose geo alpha/beta is absent or not of
    // the stage's input width D.
    FloatModel(const graph::ModelSpec& model, const io::WeightsFile& weights, const FloatOptions& options = {});
    ~FloatModel();
    FloatModel(FloatModel&&) noexcept;
    FloatModel& operator=(FloatModel&&) noexcept;
    FloatModel(const FloatModel&) = delete;
    FloatModel& operator=(const FloatModel&) = delete;

    // points: model.points x 3 floats (x, y, z per point). `given`: use these indices
    // instead of sampling/kNN (one Grouping per stage; the fixed-point run's, so fixed and
    // float see the same groups); else compute them: URS as the hardware (the LFSR of spec
    // section 5, N-1 steps as in the grouper, indices in 16 bits) or FPS (spec 6 in float,
    // from model.fps_start), kNN on xyz in float (spec 7's selection or insertion sort on
    // float distances, as model.knn_sort says). Throws InputError for a wrong-sized or
    // non-finite input or out-of-range `given` indices. Thread-safe (const, no state).
    FloatResult run(const std::vector<float>& points, const std::vector<Grouping>* given = nullptr,
                    bool keep_layers = false) const;

    const graph::ModelSpec& model() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

// The float squared distance used by kNN and FPS: the differences in float, then
// dx*dx + dy*dy + dz*dz summed in double (each product exact, so the value does not depend
// on FMA contraction), so every implementation gets the same neighbours.
inline double float_d2(const float* a, const float* b) {
    const float dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return (double)dx * dx + (double)dy * dy + (double)dz * dz;
}

}  // namespace hls4pc::reference
