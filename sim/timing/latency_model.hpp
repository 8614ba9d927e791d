// The latency model of a stage kind (spec section 8): the token-level schedule of one
// frame. The SystemC module plays it (read tokens, wait the cycles, write tokens) and
// `estimate` sums it; nothing else computes cycles.
//
// A token is one pixel of a channel (channels/lanes words). A step reads `reads[p]` tokens
// on input port p, is busy `cycles`, then writes `writes[p]` tokens on output port p; the
// pipeline depth (`fill_cycles`) is paid once a frame, before the frame's first write.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "timing/loop_nest.hpp"

namespace hls4pc::timing {

constexpr int kMaxPorts = 2;

// Helpers for the models: II as configured (the fold when ii_fold).
std::uint64_t effective_ii(const graph::LatencyParams& l, std::uint64_t fold);
std::uint64_t ceil_div(std::uint64_t a, std::uint64_t b);

struct Step {
    std::uint64_t count = 1;  // identical steps in a row
    std::uint64_t cycles = 0;
    std::array<std::uint32_t, kMaxPorts> reads{};
    std::array<std::uint32_t, kMaxPorts> writes{};
};

struct Phase {
    std::uint64_t repeat = 1;  // the body, this many times
    std::vector<Step> body;
};

struct FrameSchedule {
    std::vector<Phase> phases;
    std::uint64_t fill_cycles = 0;
    std::vector<std::string> notes;  // modelling choices worth a line in the report
    graph::ScheduleSource source = graph::ScheduleSource::Ideal;  // where these cycles come from
    LoopSchedule loops;              // the kernel's loops, timed (ideal column beside)
    std::uint64_t cycles_ideal = 0;  // busy cycles under the ideal schedule

    std::uint64_t busy_cycles() const;  // cycles a frame when never stalled, fill included
    std::uint64_t tokens_read(int port) const;
    std::uint64_t tokens_written(int port) const;
};

// A kind's model is its kernel's loop nest (kernel_loops: one description) and the map from
// timed loops to token steps (frame). schedule() times the nest under the stage's schedule
// source and builds the frame; the ideal frame's cycles ride along (cycles_ideal).
class LatencyModel {
public:
    virtual ~LatencyModel() = default;
    FrameSchedule schedule(const graph::StageNode& stage) const;
    // Its loops as a designer reads them (`info KIND`, docs/stages): what repeats, how
    // often, at which II — the prose of kernel_loops().
    virtual std::vector<std::string> loops() const = 0;
    // The kernel's loops as the library writes them (the simulator's own stages: as we
    // would write them, one pipelined loop).
    virtual KernelLoops kernel_loops(const graph::StageNode& stage) const = 0;
    // The II of each of section 8's iterations: latency.ii, or the stage's fold.
    virtual std::uint64_t ideal_ii(const graph::StageNode& stage) const { return effective_ii(stage.latency, 1); }

protected:
    // Token steps from the timed loops, in the ideal column or the chosen one; cycles beyond
    // the steps' go to fill_cycles (finish_frame).
    virtual FrameSchedule frame(const graph::StageNode& stage, const LoopSchedule& loops, bool ideal) const = 0;
};

// The model of a kind ("mvau", "relu", ...: its descriptor's); throws for an unknown kind.
const LatencyModel& latency_model(const std::string& kind);
// Convenience: the schedule of a stage, checked against its channels' token counts.
FrameSchedule stage_schedule(const graph::Graph& g, int stage);
// The input source: N point tokens, one word a cycle (a DMA at full rate).
FrameSchedule source_schedule(const graph::Graph& g);



}  // namespace hls4pc::timing
