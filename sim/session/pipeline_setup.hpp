// The step every pipeline command takes first: which model, which hardware config, which
// weights (paths, "" = the bundled defaults), the configs and weights loaded, and the graph
// built from them; and the resource report of a graph. A library API: `run`, `estimate`,
// `export-hls`, `fold` and `sweep` declare these options on the command line
// (app/pipeline_options.hpp), an embedding program fills them in.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "graph/builder.hpp"
#include "graph/hw_spec.hpp"
#include "graph/model_spec.hpp"
#include "io/weights_file.hpp"
#include "report/resources_report.hpp"

namespace hls4pc::session {

struct PipelineOptions {
    std::string model;  // "" = the hw config's model, else models/pointmlp_lite.yaml
    std::string hw;     // "" = hw_config/zc706_pointmlp_lite.yaml
    std::string weights;  // a weights file (docs/weights-format.md); "" = seeded random
    std::uint64_t weight_seed = 1;
    bool skip_connections = false;
    std::string resource_model;  // "" = hw_config/resource_model.yaml
    std::string devices;         // "" = hw_config/devices.yaml
    std::string schedule;        // "" = the hw config's; ideal | as-written | report (every stage)
    std::string hls_tool;        // "" = the hw config's; vivado-hls-2019.2 | vitis-hls-2022.2
    bool library_strict = false;  // --library-strict: the hw config's `library: strict` (docs/library-compat.md)
    bool float_weights = true;    // false: the weights' float originals are not read (io::WeightsReadOptions)
};

// The configs and the weights file (when given).
struct Pipeline {
    graph::HwSpec hw;
    graph::ModelSpec model;
    std::optional<io::WeightsFile> weights;
};
Pipeline load_pipeline(const PipelineOptions& o);
// A file of the source tree (bundled data, weights, configs).
std::string bundled_path(const std::string& relative);
// The weights trained on the bundled data (data/procedural40/pointmlp_lite_w8a8.h5) when no
// weights file was given and the model is PointMLP-Lite; true when it loaded them.
// float_weights false: without their float originals (io::WeightsReadOptions).
bool use_bundled_weights(Pipeline& p, bool float_weights = true);
// Under `library: strict` an InputError names every stage the library cannot build as written.
graph::Graph build_graph(const Pipeline& p, const PipelineOptions& o, const io::WeightsFile* override_weights = nullptr);
graph::Graph build_pipeline(const PipelineOptions& o);

// The resource estimate of a graph with these FIFO depths, on the hw config's device, with
// the roofline and the published figures; `samples_per_second` is this folding's.
report::ResourceReport resource_report(const PipelineOptions& o, const graph::Graph& g,
                                       const std::vector<std::uint64_t>& fifo_depths, double samples_per_second);

}  // namespace hls4pc::session
