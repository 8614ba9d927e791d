// `estimate`: throughput and latency from the latency models alone — no data, no SystemC.
// Steady state: HLS DATAFLOW stages run concurrently, so a frame costs the cycles of the
// slowest stage's schedule. Latency: one frame through unbounded FIFOs, token by token
// (each step starts when its tokens have arrived and the stage is free). docs/estimate.md
// explains where the SystemC run differs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "timing/loop_nest.hpp"

namespace hls4pc::timing {

struct StageEstimate {
    std::string name, kind;
    std::uint64_t cycles_per_frame = 0;  // its schedule: busy when never stalled
    std::uint64_t first_out = 0;         // cycle of its first output token (one frame alone)
    std::uint64_t last_out = 0;          // cycle of its last output token
    double macs_per_frame = 0;
    std::vector<std::string> notes;
    graph::ScheduleSource schedule = graph::ScheduleSource::Ideal;  // where cycles_per_frame comes from
    std::uint64_t cycles_ideal = 0;  // the same stage under the ideal schedule
    LoopSchedule loops;              // its kernel's loops, timed
    double ratio() const { return cycles_ideal ? (double)cycles_per_frame / (double)cycles_ideal : 1.0; }
};

struct Estimate {
    std::vector<StageEstimate> stages;
    std::uint64_t cycles_per_frame = 0;  // the bottleneck's
    std::string bottleneck;
    std::uint64_t cycles_per_frame_ideal = 0;  // the same under the ideal schedule (every stage)
    std::string bottleneck_ideal;
    std::uint64_t latency_cycles = 0;    // first input word to last output word, one frame
    double clock_mhz = 0;
    double macs_per_frame = 0;
    // Per channel: the configured depth, or for auto FIFOs the most words the channel held
    // with one frame through unbounded FIFOs (at least one token) — what the resource
    // estimate charges. A `run` sizes auto FIFOs over two frames, so its depths can be larger.
    std::vector<std::uint64_t> fifo_depths;
    std::vector<std::uint64_t> fifo_occupancy;  // the one-frame occupancy, words
    double samples_per_second() const { return cycles_per_frame ? clock_mhz * 1e6 / (double)cycles_per_frame : 0; }
    double samples_per_second_ideal() const {
        return cycles_per_frame_ideal ? clock_mhz * 1e6 / (double)cycles_per_frame_ideal : 0;
    }
    double gops() const { return macs_per_frame * samples_per_second() / 1e9; }  // one op a MAC, as the paper
};

Estimate estimate(const graph::Graph& g);

// The same estimate with every token of the frame played one by one (~90 k tokens on the
// default model): the plain definition `estimate` computes faster by arithmetic runs (a
// sweep estimates thousands of graphs). Tests check the two agree field for field.
Estimate estimate_reference(const graph::Graph& g);

}  // namespace hls4pc::timing
