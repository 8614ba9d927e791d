// What a SystemC pipeline run measured: plain structs the report layer reads (no SystemC
// types here). Cycles are clock cycles of the configured clock.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "functional/stage_kernel.hpp"

namespace hls4pc::systemc {

enum class StageState : std::uint8_t { Idle = 0, Busy = 1, StallIn = 2, StallOut = 3, Done = 4 };
const char* to_string(StageState s);

// When a stage worked on one frame: from its first read (or first busy step, for a stage
// whose first step reads nothing) to the end of its last write. The HTML report's Gantt chart.
struct FrameSpan {
    std::uint64_t start = 0, end = 0;  // cycles
};

// A FIFO's occupancy over the run at a fixed resolution: the most words it held in each of
// `max_words.size()` equal spans of `bin_cycles` cycles from cycle 0. Kept at a bounded
// size whatever the run's length (systemc/occupancy_profile.hpp), for the HTML report.
struct OccupancyTrace {
    std::uint64_t bin_cycles = 1;
    std::vector<std::uint64_t> max_words;
};

struct StageStats {
    std::string name, kind;
    std::uint64_t busy = 0, stall_in = 0, stall_out = 0, idle = 0;  // cycles; they sum to the run's cycles
    std::uint64_t words_in = 0, words_out = 0, tokens_in = 0, tokens_out = 0;
    std::uint64_t frames_done = 0;
    std::uint64_t schedule_cycles = 0;  // the latency model's cycles a frame (busy when never stalled)
    std::vector<std::string> notes;     // the latency model's notes
    functional::StageCounters counters; // overflows and hazards, all frames
    std::vector<FrameSpan> frames;      // one a frame the stage finished
};

struct FifoStats {
    std::string name;
    int width_bits = 0;
    int words_per_token = 1;
    std::uint64_t depth = 0;          // words; 0 = unbounded
    bool depth_auto = false;          // sized by the simulator (hw config: auto)
    std::uint64_t max_occupancy = 0;  // words
    std::uint64_t words = 0;          // written in the run
    std::int64_t min_depth = -1;      // smallest depth with the same throughput, -1 = not searched
    OccupancyTrace occupancy;
};

// The statistics every stage and FIFO of a SystemC run keeps, declared once: the run
// report's JSON keys and text columns and `info` read them from here. A kind's own
// counters (overflows, hazards) are its descriptor's (graph/stage_kind.hpp).
struct StageStatistic {
    const char* key;   // the run report's JSON key
    const char* unit;  // "cycles", "words"
    const char* doc;
    std::uint64_t StageStats::*member;
};
const std::vector<StageStatistic>& stage_statistics();

struct FifoStatistic {
    const char* key;
    const char* unit;
    const char* doc;
    std::uint64_t FifoStats::*member;
};
const std::vector<FifoStatistic>& fifo_statistics();

struct FrameTiming {
    std::uint64_t first_in = 0;  // cycle the frame's first input word entered the pipeline
    std::uint64_t last_out = 0;  // cycle its last output word left
    std::int64_t predicted = -1;
    std::vector<std::int64_t> scores;
    std::uint64_t overflows = 0;  // all stages, this frame
    std::uint64_t hazards = 0;    // kNN INF hazards, this frame
};

struct SimResult {
    bool completed = false;     // every frame left the pipeline
    std::string diagnosis;      // when not: who waits on what, at which cycle
    std::uint64_t end_cycle = 0;
    std::vector<StageStats> stages;
    std::vector<FifoStats> fifos;
    std::vector<FrameTiming> frames;

    // Steady-state cycles between frame completions (the mean interval after the first
    // frame; the latency when only one frame ran).
    double cycles_per_frame() const;
};

}  // namespace hls4pc::systemc
