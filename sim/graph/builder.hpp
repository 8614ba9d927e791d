// Model + hardware config -> the graph of stages and channels. Every check of a config
// against the model happens here, and every error names the layer (or stage, or channel)
// and the values: PE not dividing C_out, SIMD not dividing C_in, a format that cannot hold
// the data, a folding or FIFO entry for a layer that does not exist.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "graph/graph.hpp"
#include "graph/random_weights.hpp"
#include "io/weights_file.hpp"

namespace hls4pc::graph {

struct BuildOptions {
    // A trained model's weights file: its raws, weight/bias formats and (when present) the
    // layer's other formats and point format win over the hardware config's defaults
    // (docs/weights-format.md). Unset: `weights`, else seeded random weights.
    const io::WeightsFile* weights_file = nullptr;
    WeightsProvider weights;       // unset = seeded_random_weights(seed)
    std::uint64_t seed = 1;
    std::string weights_source;    // for the report; "" = derived from the above
    std::optional<bool> skip_connections;  // override the model's flag
    // false: no weights at all (stages' `weights` stay null) — for timing and resource
    // estimates only (sweeps, fold), where generating weights would dominate the cost.
    bool with_weights = true;
};

Graph build_graph(const ModelSpec& model, const HwSpec& hw, const BuildOptions& options = {});

}  // namespace hls4pc::graph
