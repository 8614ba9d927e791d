// A stage's bit-exact computation, bound to its kernel (sim/kernels/<kind>): the one
// implementation that both the SystemC module (a few pixels a call, as tokens arrive) and
// the functional runner (a whole frame a call) use.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "graph/graph.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::functional {

using kernels::Frame;

// Overflow and hazard counts of a stage, by conversion name (kernels' names).
struct StageCounters {
    std::map<std::string, std::uint64_t> overflows;
    std::map<std::string, std::uint64_t> hazards;
    void add(const kernels::OverflowCounts& counts);
    void add_hazards(const kernels::OverflowCounts& counts);
    void add(const StageCounters& other);
    std::uint64_t total_overflows() const;
};

class StageKernel {
public:
    virtual ~StageKernel() = default;
    // in[p]: whole pixels read on input port p since the last call (nullptr for an unused
    // port); fills out[p] with the pixels this produces. Pixel-wise kinds accept any number
    // of pixels; windowed kinds whole windows; the grouper a whole frame.
    // out[p] may arrive holding a recycled buffer: kernels resize/overwrite it (reusing its
    // capacity, so that a warm pipeline allocates nothing a frame), never append to it.
    virtual void run(const std::array<const Frame*, 2>& in, std::array<Frame, 2>& out, StageCounters& counters) = 0;
    // The same when the caller gives up the inputs (it reads them no more): kinds that pass
    // values through unchanged (split, dwc) move them instead of copying. Same bits.
    virtual void run_owned(std::array<Frame, 2>& in, std::array<Frame, 2>& out, StageCounters& counters) {
        run({&in[0], &in[1]}, out, counters);
    }
    // Groupers: the sampled centers and neighbours of the last frame (for the float
    // reference, which must see the same groups). Others: false.
    virtual bool last_grouping(std::vector<std::int64_t>& sampled, std::vector<std::int64_t>& neighbours) const {
        (void)sampled, (void)neighbours;
        return false;
    }
};

// The kernel of the stage's kind (its descriptor's, sim/stages/<kind>.cpp).
std::unique_ptr<StageKernel> make_stage_kernel(const graph::StageNode& stage);

}  // namespace hls4pc::functional
