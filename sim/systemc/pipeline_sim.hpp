// One SystemC simulation of a graph: builds the modules and FIFOs, streams the frames back
// to back, and returns what it measured. Each call elaborates in a fresh SystemC context,
// so a process can simulate many times (FIFO sizing runs several timing-only simulations).
#pragma once

#include <cstdint>
#include <vector>

#include "graph/graph.hpp"
#include "graph/stream_sink.hpp"
#include "systemc/sim_result.hpp"
#include "trace/vcd_writer.hpp"

namespace hls4pc::systemc {

struct SimOptions {
    std::uint64_t frames = 1;
    // Clouds (N*3 point raws each, at least `frames`); nullptr = timing only: tokens carry
    // no values and no kernel runs (the latency models do not depend on the data).
    const std::vector<kernels::Frame>* clouds = nullptr;
    trace::VcdWriter* vcd = nullptr;  // FIFO occupancy and stage states
    // Every channel's values of the first `stream_frames` frames, each handed over once the
    // channel has carried the frame whole (dumps written as the run goes); with clouds only.
    graph::StreamSink* stream_sink = nullptr;
    std::uint64_t stream_frames = 0;
    std::uint64_t max_cycles = 0;      // 0 = until done or stuck
};

// depths: per channel, in words; 0 = unbounded.
SimResult simulate(const graph::Graph& g, const std::vector<std::uint64_t>& depths, const SimOptions& options);

}  // namespace hls4pc::systemc
