// The options `run` and `estimate` share: which model, which hardware config, which
// weights; and the step from them to a graph.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include <optional>

#include "graph/builder.hpp"
#include "graph/hw_spec.hpp"
#include "graph/model_spec.hpp"
#include "io/weights_file.hpp"
#include "report/resources_report.hpp"

namespace hls4pc::app {

struct PipelineOptions {
    std::string model;  // "" = the hw config's model, else models/pointmlp_lite.yaml
    std::string hw;     // "" = hw_config/zc706_pointmlp_lite.yaml
    std::string weights;  // a weights file (docs/weights-format.md); "" = seeded random
    std::uint64_t weight_seed = 1;
    bool skip_connections = false;
    std::string resource_model;  // "" = hw_config/resource_model.yaml
    std::string devices;         // "" = hw_config/devices.yaml
};

void add_pipeline_options(CLI::App* cmd, PipelineOptions& o);

// The configs, the weights file (when given) and the graph built from them.
struct Pipeline {
    graph::HwSpec hw;
    graph::ModelSpec model;
    std::optional<io::WeightsFile> weights;
};
Pipeline load_pipeline(const PipelineOptions& o);
// A file of the source tree (bundled data, weights, configs).
std::string bundled_path(const std::string& relative);
// The weights trained on the bundled data (data/procedural40/pointmlp_lite_w8a8.h5) when no
// --weights was given and the model is PointMLP-Lite; true when it loaded them.
bool use_bundled_weights(Pipeline& p);
graph::Graph build_graph(const Pipeline& p, const PipelineOptions& o, const io::WeightsFile* override_weights = nullptr);
graph::Graph build_pipeline(const PipelineOptions& o);

// The resource estimate of a graph with these FIFO depths, on the hw config's device, with
// the roofline and the published figures; `samples_per_second` is this folding's.
report::ResourceReport resource_report(const PipelineOptions& o, const graph::Graph& g,
                                       const std::vector<std::uint64_t>& fifo_depths, double samples_per_second);

}  // namespace hls4pc::app
