#include "functional/stage_kernel.hpp"

#include "graph/stage_kind.hpp"

namespace hls4pc::functional {

void StageCounters::add(const kernels::OverflowCounts& counts) {
    for (const auto& c : counts) overflows[c.conversion] += c.count;
}
void StageCounters::add_hazards(const kernels::OverflowCounts& counts) {
    for (const auto& c : counts) hazards[c.conversion] += c.count;
}
void StageCounters::add(const StageCounters& other) {
    for (const auto& [k, v] : other.overflows) overflows[k] += v;
    for (const auto& [k, v] : other.hazards) hazards[k] += v;
}
std::uint64_t StageCounters::total_overflows() const {
    std::uint64_t t = 0;
    for (const auto& [k, v] : overflows) t += v;
    return t;
}

std::unique_ptr<StageKernel> make_stage_kernel(const graph::StageNode& n) {
    return graph::stage_kind_of(n.config).make_kernel(n);
}

}  // namespace hls4pc::functional
