// dse::fold against a FINN-style greedy folding under the same resource limit, on the
// default model (models/pointmlp_lite.yaml, hw_config/zc706_pointmlp_lite.yaml), and the
// `fold` CLI end to end (its config loads in `estimate --hw` with the same figures).
//
// The baseline, written here independently of fold's search (it shares only the
// evaluation: the graph builder, timing::estimate and the resource estimate):
//   FINN's SetFolding (Xilinx/finn src/finn/transformation/fpgadataflow/set_folding.py),
//   for a target of T cycles a frame, layer by layer in graph order:
//   - MVAU: PE = SIMD = 1; SIMD up through the divisors of C_in until the layer's cycles
//     are < T, stopping (and undoing the last step) when W_w * SIMD would exceed
//     mvau_wwidth_max (FINN's default 36; "unlimited" in a second variant); then PE up
//     through the divisors of C_out until the cycles are < T;
//   - ReLU (FINN's Thresholding, a "PE op"): its lanes up through the divisors of C until its
//     cycles are < T; the max-pool it feeds (FINN's Pool, also PE-folded) likewise, and as
//     our max-pool takes the ReLU's lanes, the ReLU gets the larger of the two;
//   - kNN (no FINN counterpart; the same rule): the fewest distance PEs giving every
//     grouper < T cycles;
//   - two-pass relaxation (FINN's default): if the result is slower than T, once more with
//     T = the cycles reached;
//   res_type and ram_style stay as the input config has them (SetFolding does not set them).
//   Under the resource limit (same max-util of the same device as fold): if the folding
//   exceeds the budget, the target is backed off, T <- ceil(1.02 T), until a folding fits
//   (or T passes the minimal folding's cycles: nothing fits); then 12 bisection steps
//   between the last T over budget and the first that fits; the baseline is the fastest
//   fitting folding it visited.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "dse/fold.hpp"
#include "graph/builder.hpp"
#include "resources/resource_estimate.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "timing/latency_model.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using Catch::Contains;

namespace {

std::vector<int> divisors(int n) {
    std::vector<int> d;
    for (int i = 1; i <= n; ++i)
        if (n % i == 0) d.push_back(i);
    return d;
}

dse::FoldProblem default_problem(const std::string& device, double max_util) {
    // The folding search is checked under the ideal schedule, where lanes buy cycles (as
    // written, the unpartitioned weight memory makes II grow with PE x SIMD: docs/schedules.md).
    auto hw = graph::load_hw_spec(graph::default_hw_path());
    hw.force_schedule(graph::ScheduleSource::Ideal, std::nullopt);
    auto model = graph::load_model_spec(hw.model);
    auto rm = resources::load_resource_model(resources::default_resource_model_path());
    const auto devices = resources::load_devices(resources::default_devices_path());
    return dse::FoldProblem(model, hw, rm, resources::find_device(devices, device), max_util);
}

std::uint64_t cycles_of(graph::StageNode n) { return timing::latency_model(n.kind()).schedule(n).busy_cycles(); }

struct Greedy {
    dse::Folding folding;
    dse::FoldEval eval;
    bool fits = false;
    double target_cycles_used = 0;
};

// One SetFolding run (with its two-pass relaxation) for a target of T cycles.
dse::Folding set_folding(const dse::FoldProblem& p, const graph::Graph& g, std::uint64_t T, int wwidth_max,
                         bool relax = true) {
    dse::Folding f = p.minimal_folding();
    for (const auto& s : g.stages) {
        if (s.kind() != "mvau") continue;
        graph::StageNode n = s;
        auto& c = std::get<kernels::MvauConfig>(n.config);
        c.pe = 1;
        c.simd = 1;
        for (int simd : divisors(c.in_channels)) {
            const int prev = c.simd;
            c.simd = simd;
            if (cycles_of(n) < T) break;
            if (wwidth_max > 0 && c.weight.width * simd > wwidth_max) {
                c.simd = prev;
                break;
            }
        }
        for (int pe : divisors(c.out_channels)) {
            c.pe = pe;
            if (cycles_of(n) < T) break;
        }
        auto& lf = f.layers.at(s.layer);
        lf.pe = c.pe;
        lf.simd = c.simd;
    }
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const auto& s = g.stages[i];
        if (s.kind() != "relu") continue;
        graph::StageNode r = s;
        auto& rc = std::get<kernels::ReluConfig>(r.config);
        int lanes = rc.channels;
        for (int d : divisors(rc.channels)) {
            rc.simd = d;
            if (cycles_of(r) < T) {
                lanes = d;
                break;
            }
        }
        // The max-pool this ReLU feeds, if any.
        for (const auto& q : g.stages) {
            if (q.kind() != "maxpool" || q.inputs.empty() || g.channels[q.inputs[0]].producer != (int)i) continue;
            graph::StageNode pn = q;
            auto& pc = std::get<kernels::MaxPoolConfig>(pn.config);
            int plan = pc.channels;
            for (int d : divisors(pc.channels)) {
                pc.simd = d;
                if (cycles_of(pn) < T) {
                    plan = d;
                    break;
                }
            }
            lanes = std::max(lanes, plan);
        }
        auto& lf = f.layers.at(s.layer);
        lf.relu_simd = lanes == lf.pe ? 0 : lanes;
    }
    int x = 1;
    for (; x < 4096; ++x) {
        bool ok = true;
        for (const auto& s : g.stages)
            if (s.kind() == "grouper") {
                graph::StageNode n = s;
                std::get<kernels::GrouperConfig>(n.config).PEs = x;
                ok = ok && cycles_of(n) < T;
            }
        if (ok) break;
    }
    f.knn_pes = x;
    if (relax) {
        const auto e = p.evaluate(f);
        if (e.valid && e.cycles_per_frame > T) return set_folding(p, g, e.cycles_per_frame, wwidth_max, false);
    }
    return f;
}

// The baseline under the resource limit (the header's rule).
Greedy greedy_under_budget(const dse::FoldProblem& p, double target_sps, int wwidth_max) {
    graph::BuildOptions b;
    b.with_weights = false;
    const graph::Graph g = graph::build_graph(p.model(), p.hw_for(p.minimal_folding()), b);
    const std::uint64_t slowest = p.evaluate(p.minimal_folding()).cycles_per_frame;
    Greedy best;
    auto visit = [&](std::uint64_t T) {
        const dse::Folding f = set_folding(p, g, T, wwidth_max);
        const dse::FoldEval e = p.evaluate(f);
        REQUIRE(e.valid);
        if (e.fits && (!best.fits || e.cycles_per_frame < best.eval.cycles_per_frame)) {
            best.folding = f;
            best.eval = e;
            best.fits = true;
            best.target_cycles_used = (double)T;
        }
        return e.fits;
    };
    std::uint64_t T = (std::uint64_t)std::floor(p.clock_mhz() * 1e6 / target_sps);
    std::uint64_t fail = 0, fit = 0;
    for (;;) {
        if (visit(T)) {
            fit = T;
            break;
        }
        fail = T;
        if (T > slowest) break;
        T = (std::uint64_t)std::ceil((double)T * 1.02);
    }
    if (fit && fail)
        for (int i = 0; i < 12 && fit > fail + 1; ++i) {
            const std::uint64_t mid = fail + (fit - fail) / 2;
            if (visit(mid)) fit = mid;
            else fail = mid;
        }
    return best;
}

void check_fits(const dse::FoldProblem& p, const dse::FoldEval& e) {
    const auto& t = e.resources.total;
    const auto& b = p.budget().limit;
    CHECK(t.lut <= b.lut + 1e-6);
    CHECK(t.ff <= b.ff + 1e-6);
    CHECK(t.bram18 <= b.bram18 + 1e-6);
    CHECK(t.lutram <= b.lutram + 1e-6);
    CHECK(t.dsp <= b.dsp + 1e-6);
}

void compare(const std::string& device, double max_util, double target) {
    const auto p = default_problem(device, max_util);
    for (bool choose_ram : {true, false}) {
    dse::FoldOptions o;
    o.target_sps = target;
    o.choose_ram_style = choose_ram;  // false: the greedy's knobs only (PE, SIMD, ReLU lanes, kNN PEs)
    const dse::FoldResult r = dse::fold(p, o);
    for (int wwidth : {36, 0}) {
        const Greedy gr = greedy_under_budget(p, target, wwidth);
        INFO(device << " at " << max_util << ", target " << target << " samples/s, greedy mvau_wwidth_max "
                    << (wwidth ? std::to_string(wwidth) : "unlimited") << ": fold "
                    << (r.nothing_fits ? "nothing fits" : std::to_string(r.eval.samples_per_second)) << " sps, cost "
                    << r.eval.cost << "; greedy "
                    << (gr.fits ? std::to_string(gr.eval.samples_per_second) : "nothing fits") << " sps, cost "
                    << gr.eval.cost);
        std::printf("fold-vs-greedy %s %.0f%% target %.0f: fold(%s) %s %.1f sps (%s, LUT %.0f BRAM18 %.0f LUTRAM %.0f, "
                    "cost %.3f) | greedy(wwidth %s) %s %.1f sps (LUT %.0f BRAM18 %.0f LUTRAM %.0f, cost %.3f)\n",
                    device.c_str(), max_util * 100, target, choose_ram ? "ram_style chosen" : "ram_style kept", r.nothing_fits ? "NOTHING-FITS" : "",
                    r.eval.samples_per_second, r.target_met ? "met" : ("binding " + r.binding).c_str(),
                    r.eval.resources.total.lut, r.eval.resources.total.bram18, r.eval.resources.total.lutram,
                    r.eval.cost, wwidth ? std::to_string(wwidth).c_str() : "inf", gr.fits ? "" : "NOTHING-FITS",
                    gr.eval.samples_per_second, gr.eval.resources.total.lut, gr.eval.resources.total.bram18,
                    gr.eval.resources.total.lutram, gr.eval.cost);
        if (std::getenv("FOLD_DEBUG") && gr.fits) {
            for (const auto& l : p.layers()) {
                const auto& a = r.folding.layers.at(l.name);
                const auto& b = gr.folding.layers.at(l.name);
                const auto ra = p.layer_resources(l, a), rb = p.layer_resources(l, b);
                std::printf("  %-14s fold %3d %3d %3d %s %-11s %8llu lut %6.0f bram %4.0f | greedy %3d %3d %3d %s %-11s %8llu lut %6.0f bram %4.0f\n",
                            l.name.c_str(), a.pe, a.simd, a.relu_simd, a.res_type.c_str(), a.ram_style.c_str(),
                            (unsigned long long)p.mvau_cycles(l, a), ra.lut, ra.bram18, b.pe, b.simd, b.relu_simd,
                            b.res_type.c_str(), b.ram_style.c_str(), (unsigned long long)p.mvau_cycles(l, b), rb.lut,
                            rb.bram18);
            }
            std::printf("  knn fold %d greedy %d; fifos fold %.0f LUT %.0f BRAM, greedy %.0f LUT %.0f BRAM; stages fold %.0f LUT greedy %.0f\n",
                        r.folding.knn_pes, gr.folding.knn_pes, r.eval.resources.fifos_total.lut,
                        r.eval.resources.fifos_total.bram18, gr.eval.resources.fifos_total.lut,
                        gr.eval.resources.fifos_total.bram18, r.eval.resources.stages_total.lut,
                        gr.eval.resources.stages_total.lut);
        }
        if (!gr.fits) {
            // The greedy found nothing within the budget; fold may have.
            if (!r.nothing_fits) check_fits(p, r.eval);
            continue;
        }
        REQUIRE_FALSE(r.nothing_fits);
        check_fits(p, r.eval);
        check_fits(p, gr.eval);
        // At least as fast as the greedy, up to the target (a greedy overshoot of a met
        // target is not speed fold should have bought).
        CHECK(r.eval.samples_per_second >= std::min(target, gr.eval.samples_per_second) * (1 - 1e-9));
        if (gr.eval.samples_per_second >= target) {
            CHECK(r.target_met);
            // Both meet the target: fold's folding costs no more (sum of budget fractions).
            CHECK(r.eval.cost <= gr.eval.cost + 1e-9);
        }
    }
    }
}

}  // namespace

TEST_CASE("fold vs FINN-style greedy: ZC706 at 100%, 300 / 150 / 60 samples/s", "[dse][fold]") {
    for (double target : {300.0, 150.0, 60.0}) compare("zc706", 1.0, target);
}

TEST_CASE("fold vs FINN-style greedy: ZCU102 at 80%, 300 / 100 samples/s", "[dse][fold]") {
    for (double target : {300.0, 100.0}) compare("zcu102", 0.8, target);
}

TEST_CASE("fold vs FINN-style greedy: ZC706 at 80% (BRAM-bound: the weights, groupers and FIFOs)",
          "[dse][fold]") {
    compare("zc706", 0.8, 300.0);
}

TEST_CASE("fold: a target the budget allows is met, and the clean-up keeps it cheap", "[dse][fold]") {
    const auto p = default_problem("zcu102", 0.8);
    dse::FoldOptions o;
    o.target_sps = 50;
    const auto r = dse::fold(p, o);
    REQUIRE(r.target_met);
    CHECK(r.binding.empty());
    check_fits(p, r.eval);
    CHECK(r.eval.cycles_per_frame <= r.target_cycles);
    // Every layer is within the target; every PE/SIMD divides the channels.
    for (const auto& l : p.layers()) {
        const auto& c = r.folding.layers.at(l.name);
        CHECK(l.out_channels % c.pe == 0);
        CHECK(l.in_channels % c.simd == 0);
        CHECK(p.mvau_cycles(l, c) <= r.target_cycles);
        CHECK(p.relu_cycles(l, c) <= r.target_cycles);
    }
    // A faster target costs at least as much.
    o.target_sps = 90;
    const auto r2 = dse::fold(p, o);
    REQUIRE(r2.target_met);
    CHECK(r2.eval.cost >= r.eval.cost - 1e-9);
}

TEST_CASE("fold: an unreachable target reports the best that fits and the binding resource", "[dse][fold]") {
    const auto p = default_problem("zcu102", 0.8);
    dse::FoldOptions o;
    o.target_sps = 1000;
    const auto r = dse::fold(p, o);
    CHECK_FALSE(r.target_met);
    REQUIRE_FALSE(r.nothing_fits);
    check_fits(p, r.eval);
    CHECK(r.eval.samples_per_second < 1000);
    CHECK(r.eval.samples_per_second > 0);
    CHECK_FALSE(r.binding.empty());
    CHECK_THAT(r.binding_detail, Contains("budget") || Contains("fastest"));
    // With every resource allowed (and DSPs), it is at least as fast.
    const auto p2 = default_problem("zcu102", 1.0);
    o.allow_dsp = true;
    const auto r2 = dse::fold(p2, o);
    REQUIRE_FALSE(r2.nothing_fits);
    CHECK(r2.eval.samples_per_second >= r.eval.samples_per_second * (1 - 1e-9));
    // Bad inputs.
    o.target_sps = 0;
    CHECK_THROWS_AS(dse::fold(p, o), InputError);
    CHECK_THROWS_AS(default_problem("zc706", 1.5), InputError);
}

TEST_CASE("fold CLI: the written config loads in estimate with the same cycles and resources", "[app][fold]") {
    testsupport::ScratchDir d("fold-cli");
    auto r = testsupport::run_cli("fold --schedule ideal --target-sps 60 --device zcu102 --out " + d.file("f.yaml") + " --report " +
                                  d.file("f.json"));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("TARGET MET") && Contains("s1.transfer") && Contains("knn.pes") &&
                          Contains("of budget"));
    const auto j = nlohmann::json::parse(testsupport::slurp(d.file("f.json")));
    CHECK(j["target_met"] == true);
    CHECK(j["layers"].size() == 28);
    auto e = testsupport::run_cli("estimate --hw " + d.file("f.yaml") + " --report " + d.file("e.json"));
    INFO(e.err);
    REQUIRE(e.exit_code == 0);
    const auto ej = nlohmann::json::parse(testsupport::slurp(d.file("e.json")));
    CHECK(ej["throughput"]["cycles_per_frame"] == j["cycles_per_frame"]);
    for (const char* k : {"lut", "ff", "bram18", "lutram", "dsp"})
        CHECK(ej["resources"]["total"][k].get<double>() == Approx(j["resources"]["total"][k].get<double>()));
    CHECK(ej["resources"]["device"]["name"] == "zcu102");

    // An unreachable target: exit 1, the best folding still written, the binding named.
    r = testsupport::run_cli("fold --target-sps 5000 --device zcu102 --out " + d.file("g.yaml"));
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.out, Contains("TARGET NOT MET") && Contains("binding"));
    CHECK(std::filesystem::exists(d.file("g.yaml")));

    // Bad input: exit 2.
    r = testsupport::run_cli("fold --target-sps -3");
    CHECK(r.exit_code == 2);
    r = testsupport::run_cli("fold --target-sps 100 --device nosuchboard");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("nosuchboard"));
    r = testsupport::run_cli("fold --target-sps 100 --max-util 0");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--max-util"));
}
