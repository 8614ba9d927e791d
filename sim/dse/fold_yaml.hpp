// The folded hardware config fold writes (fold_yaml.cpp).
#pragma once

#include <string>

#include "dse/fold_problem.hpp"
#include "dse/fold_search.hpp"

namespace hls4pc::dse {

// `base:` the input config (absolute path), `model:` when the model is not the base config's,
// a `layers:` entry for every MVAU layer (pe, simd, relu_simd, res_type, ram_style),
// `knn: {pes}`; comments with the figures.
std::string folded_config_yaml(const FoldProblem& p, const FoldResult& r, const std::string& base_path,
                               const std::string& model_path);

}  // namespace hls4pc::dse
