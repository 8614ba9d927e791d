#include "systemc/fifo_sizing.hpp"

#include <algorithm>
#include <cstdio>

#include "systemc/pipeline_sim.hpp"

namespace hls4pc::systemc {

namespace {

// Cycles a frame: whole (one interval, or equal ones) without a ".0"; a mean to 0.1.
std::string cycles_text(double cycles) {
    char buf[48];
    std::snprintf(buf, sizeof buf, cycles == (double)(std::uint64_t)cycles ? "%.0f" : "%.1f", cycles);
    return buf;
}

std::string together_text(const MinDepthSearch& s) {
    if (s.together_keeps_throughput()) return "keep the throughput";
    if (s.together_completed)
        return "lose throughput (" + cycles_text(s.together_cycles_per_frame) + " vs " +
               cycles_text(s.cycles_per_frame) + " cycles a frame)";
    return "do not finish within twice the cycles of the run at the depths";
}

}  // namespace

std::vector<std::uint64_t> resolve_depths(const graph::Graph& g) {
    std::vector<std::uint64_t> depths(g.channels.size(), 0);
    bool any_auto = false;
    for (std::size_t i = 0; i < g.channels.size(); ++i) {
        if (g.channels[i].depth) depths[i] = (std::uint64_t)*g.channels[i].depth;
        else any_auto = true;
    }
    if (!any_auto) return depths;
    SimOptions o;
    o.frames = 2;
    const SimResult r = simulate(g, depths, o);
    for (std::size_t i = 0; i < g.channels.size(); ++i)
        if (!g.channels[i].depth)
            depths[i] = std::max<std::uint64_t>(r.fifos[i].max_occupancy, (std::uint64_t)g.channels[i].words_per_token);
    return depths;
}

// The fewest whole tokens in [lo, hi] for channel i, the others at `trial`, that keep
// `cycles_per_frame`; hi is taken to keep it without a run. Leaves trial[i] at the answer.
std::uint64_t fewest_tokens(const graph::Graph& g, std::vector<std::uint64_t>& trial, std::size_t i, std::uint64_t lo,
                            std::uint64_t hi, const SimOptions& o, double cycles_per_frame, int& simulations) {
    const std::uint64_t wpt = (std::uint64_t)g.channels[i].words_per_token;
    while (lo < hi) {
        const std::uint64_t mid = (lo + hi) / 2;
        trial[i] = mid * wpt;
        const SimResult r = simulate(g, trial, o);
        ++simulations;
        if (r.completed && r.cycles_per_frame() <= cycles_per_frame) hi = mid;
        else lo = mid + 1;
    }
    trial[i] = hi * wpt;
    return hi;
}

MinDepthSearch search_min_depths(const graph::Graph& g, const std::vector<std::uint64_t>& depths,
                                 std::uint64_t frames, const std::function<void(std::size_t, std::size_t)>& progress) {
    MinDepthSearch s;
    SimOptions o;
    o.frames = frames;
    const SimResult base = simulate(g, depths, o);
    ++s.simulations;
    s.min_depth.assign(g.channels.size(), -1);
    if (!base.completed) {
        s.method = "not searched: the pipeline does not complete with the configured depths";
        return s;
    }
    s.cycles_per_frame = base.cycles_per_frame();
    o.max_cycles = s.trial_max_cycles = base.end_cycle * 2 + 1000;
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i < g.channels.size(); ++i) {
        const std::uint64_t wpt = (std::uint64_t)g.channels[i].words_per_token;
        if (base.fifos[i].max_occupancy > wpt) candidates.push_back(i);
        else s.min_depth[i] = (std::int64_t)wpt;
    }
    std::vector<std::uint64_t> trial = depths;
    for (std::size_t n = 0; n < candidates.size(); ++n) {
        const std::size_t i = candidates[n];
        const std::uint64_t wpt = (std::uint64_t)g.channels[i].words_per_token;
        const std::uint64_t hi = (base.fifos[i].max_occupancy + wpt - 1) / wpt;  // tokens; hi keeps the throughput
        s.min_depth[i] = (std::int64_t)(fewest_tokens(g, trial, i, 1, hi, o, s.cycles_per_frame, s.simulations) * wpt);
        trial[i] = depths[i];
        if (progress) progress(n + 1, candidates.size());
    }
    for (std::size_t i = 0; i < g.channels.size(); ++i) trial[i] = (std::uint64_t)s.min_depth[i];
    const SimResult together = simulate(g, trial, o);
    ++s.simulations;
    s.together_completed = together.completed;
    s.together_cycles_per_frame = together.completed ? together.cycles_per_frame() : 0;
    s.method = "bisection over whole tokens per FIFO (others at their depths), " + std::to_string(frames) +
               "-frame timing-only SystemC runs, same steady-state cycles a frame; " +
               std::to_string(s.simulations) + " simulations; all FIFOs at their minima at once " +
               together_text(s);
    return s;
}

JointDepths joint_min_depths(const graph::Graph& g, const std::vector<std::uint64_t>& depths,
                             const MinDepthSearch& search, std::uint64_t frames,
                             const std::function<void(std::size_t, std::size_t)>& progress) {
    JointDepths j;
    j.words = depths;
    if (search.min_depth.size() != g.channels.size() ||
        std::any_of(search.min_depth.begin(), search.min_depth.end(), [](std::int64_t d) { return d < 0; })) {
        j.method = "the run's depths: the min-depth search found none";
        return j;
    }
    if (search.together_keeps_throughput()) {
        j.words.assign(search.min_depth.begin(), search.min_depth.end());
        j.minima = true;
        j.method = "the min depths, which together keep the throughput";
        return j;
    }
    SimOptions o;
    o.frames = frames;
    o.max_cycles = search.trial_max_cycles;
    std::vector<std::size_t> reducible;
    for (std::size_t i = 0; i < g.channels.size(); ++i)
        if ((std::uint64_t)search.min_depth[i] < depths[i]) reducible.push_back(i);
    std::size_t at_minimum = 0;
    for (std::size_t n = 0; n < reducible.size(); ++n) {
        const std::size_t i = reducible[n];
        const std::uint64_t wpt = (std::uint64_t)g.channels[i].words_per_token;
        // A depth holds whole tokens (at least one): depths[i] behaves as hi tokens.
        const std::uint64_t lo = (std::uint64_t)search.min_depth[i] / wpt, hi = std::max<std::uint64_t>(1, depths[i] / wpt);
        // Most FIFOs keep their own minimum beside the others': one run says so.
        j.words[i] = lo * wpt;
        const SimResult r = simulate(g, j.words, o);
        ++j.simulations;
        if (r.completed && r.cycles_per_frame() <= search.cycles_per_frame) {
            ++at_minimum;
        } else {
            j.words[i] = depths[i];
            fewest_tokens(g, j.words, i, lo + 1, hi, o, search.cycles_per_frame, j.simulations);
        }
        if (progress) progress(n + 1, reducible.size());
    }
    j.method = "FIFO by FIFO in graph order from the run's depths, each at its min depth when that keeps the "
               "throughput beside the FIFOs reduced before it, else the fewest whole tokens that do (bisection); " +
               std::to_string(at_minimum) + " of " + std::to_string(reducible.size()) + " reducible FIFOs at their "
               "min depths; " + std::to_string(j.simulations) + " more simulations";
    return j;
}

}  // namespace hls4pc::systemc
