#include "dse/sweep.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "check/library_compat.hpp"
#include "graph/builder.hpp"
#include "resources/resource_estimate.hpp"
#include "systemc/fifo_sizing.hpp"
#include "systemc/pipeline_sim.hpp"
#include "timing/estimate.hpp"
#include "util/error.hpp"

namespace hls4pc::dse {

SweepRow evaluate_config(const SweepSetup& setup, const ParameterSpace& space, std::size_t index) {
    SweepRow row;
    row.config = index;
    row.values = space.values(index);
    try {
        graph::HwSpec hw = setup.hw;
        space.apply_to(hw, index, setup.layers);
        graph::BuildOptions b;
        b.with_weights = false;
        const graph::Graph g = graph::build_graph(setup.model, hw, b);
        check::enforce_strict_library(g, hw.file);
        const timing::Estimate e = timing::estimate(g);
        row.cycles_per_frame = e.cycles_per_frame;
        row.samples_per_second = e.samples_per_second();
        row.latency_cycles = e.latency_cycles;
        row.bottleneck = e.bottleneck;
        const auto r = resources::estimate_resources(g, e.fifo_depths, setup.resource_model, setup.device);
        row.res = r.total;
        row.util = r.utilisation;
        row.fits = !r.over;
        row.fits_safe = !r.over_safe;
        row.ok = true;
        if (setup.timed) {
            const auto depths = systemc::resolve_depths(g);
            systemc::SimOptions o;
            o.frames = setup.frames;
            const auto sim = systemc::simulate(g, depths, o);
            if (!sim.completed) {
                row.ok = false;
                row.reason = "the timed SystemC run did not complete: " + sim.diagnosis;
            } else {
                row.timed = true;
                row.timed_cycles_per_frame = sim.cycles_per_frame();
                row.timed_samples_per_second =
                    row.timed_cycles_per_frame > 0 ? g.clock_mhz * 1e6 / row.timed_cycles_per_frame : 0;
                row.timed_latency_cycles =
                    sim.frames.empty() ? 0 : sim.frames[0].last_out - sim.frames[0].first_in;
            }
        }
    } catch (const InputError& e) {
        row = SweepRow{};
        row.config = index;
        row.values = space.values(index);
        row.reason = e.what();
    }
    return row;
}

Shard parse_shard(const std::string& text) {
    const std::string expected = "i/n with 0 <= i < n (e.g. 0/4)";
    const auto slash = text.find('/');
    if (slash == std::string::npos) throw_bad_value("--shard", text, expected);
    Shard s;
    try {
        std::size_t a = 0, b = 0;
        const std::string i = text.substr(0, slash), n = text.substr(slash + 1);
        const long long iv = std::stoll(i, &a, 10), nv = std::stoll(n, &b, 10);
        if (a != i.size() || b != n.size() || iv < 0 || nv < 1 || iv >= nv) throw_bad_value("--shard", text, expected);
        s.index = (std::size_t)iv;
        s.count = (std::size_t)nv;
    } catch (const std::logic_error&) {
        throw_bad_value("--shard", text, expected);
    }
    return s;
}

std::vector<SweepRow> run_sweep(const SweepSetup& setup, const ParameterSpace& space, const Shard& shard,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
    const std::size_t n = space.size();
    const std::size_t mine = n > shard.index ? (n - shard.index + shard.count - 1) / shard.count : 0;
    std::vector<SweepRow> rows;
    rows.reserve(mine);
    for (std::size_t i = shard.index; i < n; i += shard.count) {
        rows.push_back(evaluate_config(setup, space, i));
        if (progress) progress(rows.size(), mine);
    }
    return rows;
}

std::vector<std::size_t> pareto_front(const std::vector<double>& cost, const std::vector<double>& benefit) {
    if (cost.size() != benefit.size()) throw std::logic_error("pareto_front: sizes differ");
    std::vector<std::size_t> order(cost.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (cost[a] != cost[b]) return cost[a] < cost[b];
        if (benefit[a] != benefit[b]) return benefit[a] > benefit[b];
        return a < b;
    });
    std::vector<std::size_t> front;
    bool any = false;
    double best_benefit = 0, best_cost = 0;
    for (std::size_t i : order) {
        if (!any || benefit[i] > best_benefit) {
            front.push_back(i);
            best_benefit = benefit[i];
            best_cost = cost[i];
            any = true;
        } else if (benefit[i] == best_benefit && cost[i] == best_cost) {
            front.push_back(i);  // equal to the last front point
        }
    }
    return front;
}

}  // namespace hls4pc::dse
