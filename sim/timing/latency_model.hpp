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

namespace hls4pc::timing {

constexpr int kMaxPorts = 2;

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

    std::uint64_t busy_cycles() const;  // cycles a frame when never stalled, fill included
    std::uint64_t tokens_read(int port) const;
    std::uint64_t tokens_written(int port) const;
};

class LatencyModel {
public:
    virtual ~LatencyModel() = default;
    virtual FrameSchedule schedule(const graph::StageNode& stage) const = 0;
    // Its loops as a designer reads them (`info KIND`, docs/stages): what repeats, how
    // often, at which II — the prose of schedule().
    virtual std::vector<std::string> loops() const = 0;
};

// The model of a kind ("mvau", "relu", ...: its descriptor's); throws for an unknown kind.
const LatencyModel& latency_model(const std::string& kind);
// Convenience: the schedule of a stage, checked against its channels' token counts.
FrameSchedule stage_schedule(const graph::Graph& g, int stage);
// The input source: N point tokens, one word a cycle (a DMA at full rate).
FrameSchedule source_schedule(const graph::Graph& g);

// Helpers for the models: II as configured (the fold when ii_fold).
std::uint64_t effective_ii(const graph::LatencyParams& l, std::uint64_t fold);
std::uint64_t ceil_div(std::uint64_t a, std::uint64_t b);

}  // namespace hls4pc::timing
