#include "session/stage_cycles.hpp"

#include "graph/schedule.hpp"
#include "timing/latency_model.hpp"

namespace hls4pc::session {

std::vector<check::StageCycles> stage_cycles(const graph::Graph& g) {
    std::vector<check::StageCycles> out;
    const timing::FrameSchedule src = timing::source_schedule(g);
    out.push_back({"input", "source", graph::schedule_name(src.source), src.busy_cycles(), src.busy_cycles()});
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const timing::FrameSchedule s = timing::stage_schedule(g, (int)i);
        out.push_back({g.stages[i].name, g.stages[i].kind(), graph::schedule_name(s.source), s.busy_cycles(),
                       s.cycles_ideal});
    }
    return out;
}

}  // namespace hls4pc::session
