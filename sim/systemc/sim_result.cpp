#include "systemc/sim_result.hpp"

namespace hls4pc::systemc {

const char* to_string(StageState s) {
    switch (s) {
        case StageState::Idle: return "idle";
        case StageState::Busy: return "busy";
        case StageState::StallIn: return "stalled on input";
        case StageState::StallOut: return "stalled on output";
        case StageState::Done: return "done";
    }
    return "?";
}

double SimResult::cycles_per_frame() const {
    if (frames.empty()) return 0;
    if (frames.size() == 1) return (double)(frames[0].last_out - frames[0].first_in);
    if (frames.size() == 2) return (double)(frames[1].last_out - frames[0].last_out);
    // Skip the first interval: the pipeline starts empty, so it can differ from the rest.
    return (double)(frames.back().last_out - frames[1].last_out) / (double)(frames.size() - 2);
}

const std::vector<StageStatistic>& stage_statistics() {
    static const std::vector<StageStatistic> s = {
        {"busy_cycles", "cycles", "computing (the latency model's steps); busy + stalls + idle = the run", &StageStats::busy},
        {"stall_in_cycles", "cycles", "waiting on an empty input FIFO mid-frame", &StageStats::stall_in},
        {"stall_out_cycles", "cycles", "waiting on a full output FIFO", &StageStats::stall_out},
        {"idle_cycles", "cycles", "waiting for a frame's first token, or finished", &StageStats::idle},
        {"words_in", "words", "words read, all input ports", &StageStats::words_in},
        {"words_out", "words", "words written, all output ports", &StageStats::words_out},
    };
    return s;
}

const std::vector<FifoStatistic>& fifo_statistics() {
    static const std::vector<FifoStatistic> s = {
        {"depth", "words", "the FIFO's depth (0 = unbounded)", &FifoStats::depth},
        {"max_occupancy", "words", "the most words it held at once", &FifoStats::max_occupancy},
        {"words", "words", "words written in the run", &FifoStats::words},
    };
    return s;
}

}  // namespace hls4pc::systemc
