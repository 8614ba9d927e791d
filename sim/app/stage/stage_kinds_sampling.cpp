// Registration of the sampling stage kinds (filled in when the kernels land).
#include "app/stage/stage_kind.hpp"

namespace hls4pc::app::stage {

void add_sampling_stage_kinds(std::vector<StageKind>& kinds) {}

}  // namespace hls4pc::app::stage
