// The analytic sweep's speed (target: 10,000 configs in under 10 s on one core):
// 10,000 foldings of PointMLP-Lite on the ZC706 (six swept parameters, all valid), each
// applied, built without weights, estimated (timing + resources) — as `hls4pc-sim sweep`
// does, without writing files. Also the cost of each step on the default config.
// Run: bench/run (or build/bench/bench-sweep). Figures are wall-clock seconds.
#include <chrono>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <ctime>

#include "dse/parameter_space.hpp"
#include "dse/sweep.hpp"
#include "graph/builder.hpp"
#include "resources/resource_estimate.hpp"
#include "timing/estimate.hpp"
#include "util/error.hpp"

extern "C" int sc_main(int, char**) { return 0; }

using namespace hls4pc;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
// CPU seconds a call (the machine may be shared: CPU time is steadier than wall time).
template <class F>
double per_call(int n, F&& f) {
    const std::clock_t c0 = std::clock();
    for (int i = 0; i < n; ++i) f();
    return (double)(std::clock() - c0) / CLOCKS_PER_SEC / n;
}
// FNV-1a over every field of an estimate and a resource estimate: equal before and after a
// speed-up of either (bench-sweep --hash).
struct Hash {
    std::uint64_t h = 1469598103934665603ull;
    void add(std::uint64_t v) {
        for (int i = 0; i < 8; ++i) h = (h ^ ((v >> (8 * i)) & 0xff)) * 1099511628211ull;
    }
    void add(double v) {
        std::uint64_t u;
        std::memcpy(&u, &v, 8);
        add(u);
    }
    void add(const std::string& s) {
        for (char c : s) add((std::uint64_t)(unsigned char)c);
    }
};

void hash_estimates(const dse::SweepSetup& setup, const dse::ParameterSpace& space, std::size_t every) {
    Hash h;
    graph::BuildOptions b;
    b.with_weights = false;
    for (std::size_t i = 0; i < space.size(); i += every) {
        graph::HwSpec hw = setup.hw;
        space.apply_to(hw, i, setup.layers);
        graph::Graph g;
        try {
            g = graph::build_graph(setup.model, hw, b);
        } catch (const InputError& x) {
            h.add(std::string(x.what()));
            continue;
        }
        const auto e = timing::estimate(g);
        h.add(e.cycles_per_frame), h.add(e.bottleneck), h.add(e.latency_cycles), h.add(e.macs_per_frame);
        for (const auto& s : e.stages) {
            h.add(s.name), h.add(s.kind), h.add(s.cycles_per_frame), h.add(s.first_out), h.add(s.last_out);
            h.add(s.macs_per_frame);
            for (const auto& n : s.notes) h.add(n);
        }
        for (auto d : e.fifo_depths) h.add(d);
        for (auto d : e.fifo_occupancy) h.add(d);
        const auto r = resources::estimate_resources(g, e.fifo_depths, setup.resource_model, setup.device);
        for (const auto* x : {&r.total, &r.utilisation, &r.stages_total, &r.fifos_total})
            h.add(x->lut), h.add(x->ff), h.add(x->bram18), h.add(x->lutram), h.add(x->dsp);
        h.add((std::uint64_t)r.over), h.add((std::uint64_t)r.over_safe);
        for (const auto& s : r.stages) {
            h.add(s.name), h.add(s.res.lut), h.add(s.res.ff), h.add(s.res.bram18), h.add(s.res.lutram), h.add(s.res.dsp);
            for (const auto& n : s.notes) h.add(n);
        }
        for (const auto& f : r.fifos) h.add(f.implementation), h.add(f.res.lut), h.add(f.res.bram18);
    }
    std::printf("hash of every estimate field over %zu configs: %016llx\n", (space.size() + every - 1) / every,
                (unsigned long long)h.h);
}

}  // namespace

int main(int argc, char** argv) {
    // bench-sweep [n]: only every n-th config (a quick look, or for a profiler).
    const bool hash = argc > 1 && std::string(argv[1]) == "--hash";
    if (hash) --argc, ++argv;
    const std::size_t every = argc > 1 ? (std::size_t)std::max(1, std::atoi(argv[1])) : 1;
    auto t0 = std::chrono::steady_clock::now();
    dse::SweepSetup setup;
    setup.hw = graph::load_hw_spec(graph::default_hw_path());
    setup.model = graph::load_model_spec(setup.hw.model);
    setup.layers = graph::mvau_layer_names(setup.model);
    setup.resource_model = resources::load_resource_model(resources::default_resource_model_path());
    const auto devices = resources::load_devices(resources::default_devices_path());
    setup.device = resources::find_device(devices, setup.hw.device);
    const double t_setup = seconds_since(t0);

    const dse::ParameterSpace space = dse::make_space(
        "", {"knn.pes=1,2,4,8,16", "s1.*.pe=1,2,4,8", "s2.*.pe=1,2,4,8,16", "s3.*.simd=1,2,4,8,16",
             "s4.*.simd=1,2,4,8", "fc1.pe=1,2,4,8,16"});
    space.validate(setup.hw, setup.layers);
    if (hash) {
        hash_estimates(setup, space, every);
        // Latency overrides, fixed FIFO depths, residual adds, odd PE counts.
        const auto other = dse::make_space("", {"latency.maxpool.ii=fold,1", "latency.mvau.depth=1,30",
                                                "fifo.default_depth=auto,2", "s1.*.pe=1,4", "*.simd=1,2,4",
                                                "knn.pes=1,3,16", "latency.grouper.ii=1,2"});
        hash_estimates(setup, other, 1);
        setup.model.skip_connections = true;
        hash_estimates(setup, other, 1);
        return 0;
    }

    // The steps on the default config.
    graph::BuildOptions b;
    b.with_weights = false;
    graph::Graph g = graph::build_graph(setup.model, setup.hw, b);
    timing::Estimate e = timing::estimate(g);
    const double t_copy = per_call(2000, [&] {
        graph::HwSpec hw = setup.hw;
        space.apply_to(hw, 1234, setup.layers);
    });
    const double t_build = per_call(500, [&] { g = graph::build_graph(setup.model, setup.hw, b); });
    const double t_estimate = per_call(500, [&] { e = timing::estimate(g); });
    const double t_reference = per_call(100, [&] { e = timing::estimate_reference(g); });
    const double t_res = per_call(500, [&] {
        (void)resources::estimate_resources(g, e.fifo_depths, setup.resource_model, setup.device);
    });

    t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const auto rows = dse::run_sweep(setup, space, dse::Shard{0, every});
    const double t_sweep = seconds_since(t0);
    const double cpu_sweep = (double)(std::clock() - c0) / CLOCKS_PER_SEC;
    std::size_t ok = 0;
    double checksum = 0;
    for (const auto& r : rows) ok += r.ok, checksum += (double)r.cycles_per_frame + r.res.lut;

    std::printf("sweep: %zu configs (%zu valid) in %.3f s wall, %.3f s CPU = %.0f configs/s (CPU: %.0f/s; "
                "target: 10000 in < 10 s = 1000/s)\n",
                rows.size(), ok, t_sweep, cpu_sweep, rows.size() / t_sweep, rows.size() / cpu_sweep);
    std::printf("  CPU time a call on the default folding: copy+apply %.1f us, build (no weights) %.1f us, "
                "timing::estimate %.1f us (token by token: %.1f us), estimate_resources %.1f us\n",
                1e6 * t_copy, 1e6 * t_build, 1e6 * t_estimate, 1e6 * t_reference, 1e6 * t_res);
    std::uint64_t tokens = 0;
    for (const auto& c : g.channels) tokens += c.tokens_per_frame;
    std::printf("  the default graph: %zu stages, %zu channels, %llu tokens a frame\n", g.stages.size(),
                g.channels.size(), (unsigned long long)tokens);
    std::printf("  setup (configs, resource model, devices; once a sweep) %.3f s; checksum %.6g\n", t_setup, checksum);
    return 0;
}
