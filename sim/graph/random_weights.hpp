// Where the builder gets an MVAU layer's weights from when no weights file gives them
// (WeightsProvider), and the default provider: seeded random weights (random_weights.cpp).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "kernels/mvau.hpp"

namespace hls4pc::graph {

// The weights of one MVAU layer (folded BN included), in the layer's formats.
using WeightsProvider =
    std::function<std::shared_ptr<const kernels::MvauWeights>(const std::string& layer, const kernels::MvauConfig&)>;

// Deterministic seeded random weights: uniform in +-sqrt(3/C_in) (unit-variance outputs for
// unit-variance inputs), biases in +-0.1, quantized into the configured formats. The same
// seed and layer name give the same weights on every machine.
WeightsProvider seeded_random_weights(std::uint64_t seed);

}  // namespace hls4pc::graph
