#include "functional/stage_kernel.hpp"

#include "graph/stage_kind.hpp"

namespace hls4pc::functional {

// Only what happened: a zero count is no entry, so a frame's counters cost nothing where
// nothing overflowed (an accuracy run keeps every cloud's).
void StageCounters::add(const kernels::OverflowCounts& counts) {
    for (const auto& c : counts)
        if (c.count) overflows[c.conversion] += c.count;
}
void StageCounters::add_hazards(const kernels::OverflowCounts& counts) {
    for (const auto& c : counts)
        if (c.count) hazards[c.conversion] += c.count;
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
