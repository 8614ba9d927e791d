// FIFO depths: "auto" depths sized by simulation, and the search for the smallest depth of
// each FIFO that keeps the throughput — FINN's approach (simulate with deep FIFOs, take the
// occupancy reached), then one bisection a FIFO. All runs here are timing-only: the latency
// models do not depend on the data, so neither do depths.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "graph/graph.hpp"

namespace hls4pc::systemc {

// Configured depths as given; each auto depth = the occupancy (words, at least one token)
// its FIFO reached in a two-frame timing-only run with the auto FIFOs unbounded.
std::vector<std::uint64_t> resolve_depths(const graph::Graph& g);

struct MinDepthSearch {
    std::vector<std::int64_t> min_depth;  // per channel, words
    double cycles_per_frame = 0;          // the throughput kept (timing-only, `frames` frames)
    // Every FIFO at its minimum at once (one more run): each minimum holds with the others
    // at `depths`, so together they may lose throughput where two FIFOs trade slack.
    bool together_completed = false;
    double together_cycles_per_frame = 0;
    bool together_keeps_throughput() const {
        return together_completed && together_cycles_per_frame <= cycles_per_frame;
    }
    int simulations = 0;
    std::string method;                   // one sentence for the report
    std::uint64_t trial_max_cycles = 0;   // the cycle limit of each trial run (twice the base run's)
};

// For each FIFO that ever held more than one token: bisection over whole tokens between one
// token and the occupancy it reached, the others at `depths`, keeping the steady-state
// cycles a frame of a `frames`-frame run. FIFOs that never held more than one token: one
// token. Then one run with every FIFO at its minimum (MinDepthSearch::together_*).
// `progress(done, total)` is called after each FIFO.
MinDepthSearch search_min_depths(const graph::Graph& g, const std::vector<std::uint64_t>& depths,
                                 std::uint64_t frames,
                                 const std::function<void(std::size_t, std::size_t)>& progress = {});

// Depths that keep the throughput all at once (`run --write-depths`): the minima of `search`
// when together they do; else, FIFO by FIFO in graph order starting from `depths`, each at
// its minimum when that keeps the throughput with the others as they stand by then, else
// the fewest whole tokens that do (bisection). Each step keeps a configuration that ran at
// the search's cycles a frame, so the result does. `search` must come from these `depths`
// and `frames`; when it found nothing (min_depth -1), the result is `depths`.
struct JointDepths {
    std::vector<std::uint64_t> words;  // per channel
    bool minima = false;               // the minima of the search, unchanged
    int simulations = 0;               // beyond the search's
    std::string method;                // one sentence
};
JointDepths joint_min_depths(const graph::Graph& g, const std::vector<std::uint64_t>& depths,
                             const MinDepthSearch& search, std::uint64_t frames,
                             const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace hls4pc::systemc
