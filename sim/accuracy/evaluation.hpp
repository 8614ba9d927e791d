// An accuracy run: the fixed-point pipeline (functional path, all cores) over a data set,
// the float reference beside it on the same sampled groups, and what users choose bit
// widths by — OA/mA of both, top-1 agreement, the largest logit difference, and each
// layer's error (RMS and max) of fixed point against float on the first frames.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "accuracy/metrics.hpp"
#include "functional/functional_run.hpp"
#include "graph/graph.hpp"
#include "graph/model_spec.hpp"
#include "io/weights_file.hpp"
#include "kernels/lfsr.hpp"

namespace hls4pc::accuracy {

struct LabelledClouds {
    std::vector<std::vector<float>> clouds;  // model.points x 3 each
    std::vector<int> labels;                 // empty when unknown
    std::vector<std::string> class_names;
    std::size_t total_clouds = 0;  // the data set's clouds when --pick chose among them (0: it did not)
};

struct LayerError {
    std::string name;
    double rms_error = 0, max_error = 0;
    double rms_float = 0;  // the float activations' RMS, for scale
    std::uint64_t values = 0;
};

struct EvaluationOptions {
    int threads = 2;
    bool with_float = true;          // run the float reference too
    std::size_t compare_frames = 4;  // frames for the per-layer errors
    kernels::LfsrConfig lfsr;        // the float reference's URS (only when it samples itself)
};

struct Evaluation {
    std::vector<functional::FrameResult> fixed;  // every cloud's; their `grouping` dropped (the float reference's)
    std::vector<std::int64_t> fixed_predicted, float_predicted;
    ClassificationMetrics fixed_metrics, float_metrics;  // when labels are known
    bool has_float = false;
    double agreement = 0;       // fraction of clouds where fixed and float agree on top-1
    double max_logit_diff = 0;  // largest |fixed score - float logit| over all clouds
    std::vector<LayerError> layers;
    std::size_t compared_frames = 0;  // the first frames `layers` is over
    std::uint64_t input_overflows = 0;  // coordinates saturated or wrapped by the point format
    double seconds = 0;
};

// Quantizes a cloud (every cloud) into the graph's point format, counting overflows.
kernels::Frame quantize_cloud(const std::vector<float>& cloud, const fx::Format& point, std::uint64_t* overflows);
std::vector<kernels::Frame> quantize_clouds(const std::vector<std::vector<float>>& clouds, const fx::Format& point,
                                            std::uint64_t* overflows);

// A weights file holding the graph's own weights, dequantized, as float weights: the float
// reference of a model that has no float originals (e.g. seeded random weights).
io::WeightsFile dequantized_weights(const graph::Graph& g);

// `weights` must carry float weights (weight_float) for the float reference; pass
// dequantized_weights(g) when it does not.
Evaluation evaluate(const graph::Graph& g, const graph::ModelSpec& model, const io::WeightsFile& weights,
                    const LabelledClouds& data, const EvaluationOptions& options);

}  // namespace hls4pc::accuracy
