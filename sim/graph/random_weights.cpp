#include "graph/random_weights.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "util/splitmix.hpp"

namespace hls4pc::graph {

namespace {

// The layer name's share of the seed: FNV-1a, the same on every machine.
std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}

}  // namespace

WeightsProvider seeded_random_weights(std::uint64_t seed) {
    return [seed](const std::string& layer, const kernels::MvauConfig& c) {
        SplitMix64 rng{seed ^ fnv1a(layer)};
        // Clamped to the weight format's range: a WRAP format would turn +1.0 into -1.0.
        const double top = std::ldexp((double)((1LL << (c.weight.width - (c.weight.is_signed ? 1 : 0))) - 1),
                                      -c.weight.frac_bits());
        const double a = std::min(std::sqrt(3.0 / c.in_channels), top);
        std::vector<double> w((std::size_t)c.in_channels * c.out_channels), b((std::size_t)c.out_channels);
        for (auto& v : w) v = rng.uniform(-a, a);
        for (auto& v : b) v = rng.uniform(-0.1, 0.1);
        return std::make_shared<const kernels::MvauWeights>(kernels::mvau_quantize_weights(c, w, b));
    };
}

}  // namespace hls4pc::graph
