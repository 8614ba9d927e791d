// The grouper's `stage` variants: the whole grouper (URS or FPS) and its parts — sampling
// alone, sampling + kNN — on dumped streams (grouper_command.cpp, docs/stage-command.md).
#pragma once

#include <vector>

#include "stages/stage_command.hpp"

namespace hls4pc::stages {

const std::vector<StageCommandVariant>& grouper_stage_variants();

}  // namespace hls4pc::stages
