// A kind's resource model, found through its descriptor (graph/stage_kind.hpp).
#include "graph/stage_kind.hpp"
#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {

const ResourceModelOf& resource_model_of(const std::string& kind) { return *graph::stage_kind(kind).resources; }

}  // namespace hls4pc::resources
