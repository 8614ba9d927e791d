// The whole-graph estimate: the default config (with skip connections, so every stage kind
// is present) at its auto FIFO depths gives a finite, positive bill for every stage; the
// total is the sum of the parts; utilisation and the over flags follow the device. The
// roofline: its hand formula on a LUT-only device, its bounds' order, and that it is never
// below the throughput of a folding that fits.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

#include "graph/builder.hpp"
#include "resources/resource_estimate.hpp"
#include "resources/resource_fixtures.hpp"
#include "resources/resource_model_of.hpp"
#include "systemc/fifo_sizing.hpp"
#include "timing/estimate.hpp"

using namespace hls4pc;
using namespace hls4pc::resources;

namespace {

graph::Graph default_graph(bool skip) {
    const auto hw = graph::load_hw_spec(graph::default_hw_path());
    const auto model = graph::load_model_spec(hw.model);
    graph::BuildOptions o;
    o.skip_connections = skip;
    return graph::build_graph(model, hw, o);
}

bool finite_nonnegative(const Resources& r) {
    for (double v : {r.lut, r.ff, r.bram18, r.lutram, r.dsp})
        if (!std::isfinite(v) || v < 0) return false;
    return r.lutram <= r.lut;
}

void check_sum(const Resources& total, const Resources& parts) {
    CHECK(total.lut == Approx(parts.lut));
    CHECK(total.ff == Approx(parts.ff));
    CHECK(total.bram18 == Approx(parts.bram18));
    CHECK(total.lutram == Approx(parts.lutram));
    CHECK(total.dsp == Approx(parts.dsp));
}

}  // namespace

TEST_CASE("resources: default config: every stage's bill is finite and positive, the total is the sum", "[resources][estimate]") {
    const graph::Graph g = default_graph(true);
    const auto depths = systemc::resolve_depths(g);
    const ResourceModel m = load_resource_model(default_resource_model_path());
    const auto devices = load_devices(default_devices_path());
    const Device& d = find_device(devices, g.device);
    const ResourceEstimate e = estimate_resources(g, depths, m, d);

    REQUIRE(e.stages.size() == g.stages.size());
    REQUIRE(e.fifos.size() == g.channels.size());
    std::set<std::string> kinds;
    Resources parts;
    for (const auto& s : e.stages) {
        INFO(s.name);
        CHECK(finite_nonnegative(s.res));
        CHECK(s.res.lut > 0);
        CHECK(s.res.ff > 0);
        kinds.insert(s.kind);
        parts += s.res;
    }
    CHECK(kinds == std::set<std::string>{"split", "mvau", "relu", "maxpool", "add", "dwc", "grouper", "label_select"});
    check_sum(e.stages_total, parts);
    Resources fifos;
    for (std::size_t i = 0; i < e.fifos.size(); ++i) {
        const auto& f = e.fifos[i];
        INFO(f.name);
        CHECK(f.name == g.channels[i].name);
        CHECK(f.depth_words == depths[i]);
        CHECK(f.width_bits == g.channels[i].width_bits());
        CHECK(finite_nonnegative(f.res));
        // HLS's FIFO binding: SRL when shallow or small, else a memory by the memory rule.
        const bool srl = (double)f.depth_words <= m.fifo.auto_srl_max_depth ||
                         (double)f.width_bits * (double)f.depth_words <= m.fifo.auto_srl_max_bits;
        CHECK(f.implementation ==
              (srl ? "srl" : (double)f.depth_words <= m.memory.auto_lutram_max_depth ? "lutram" : "bram"));
        CHECK((f.implementation == "bram") == (f.res.bram18 > 0));
        fifos += f.res;
    }
    check_sum(e.fifos_total, fifos);
    check_sum(e.shell, m.shell);
    check_sum(e.total, parts + fifos + m.shell);

    // Utilisation and flags against the device.
    CHECK(e.device.name == "zc706");
    CHECK(e.utilisation.lut == Approx(e.total.lut / 218600));
    CHECK(e.utilisation.bram18 == Approx(e.total.bram18 / 1090));
    CHECK(e.utilisation.lutram == Approx(e.total.lutram / 70400));
    CHECK(e.total.dsp == 0);  // every layer res_type lut, the grouper's squarers in LUTs
    CHECK(e.over == (e.utilisation.lut > 1 || e.utilisation.ff > 1 || e.utilisation.bram18 > 1 ||
                     e.utilisation.lutram > 1 || e.utilisation.dsp > 1));
    CHECK(e.over_safe == !e.over_safe_resources.empty());
    for (const auto& r : e.over_resources)
        CHECK(std::find(e.over_safe_resources.begin(), e.over_safe_resources.end(), r) != e.over_safe_resources.end());

    // A device with room for anything flags nothing; one with no room flags everything used.
    Device big = d;
    big.lut = big.ff = big.bram18 = big.lutram = big.dsp = 1e9;
    CHECK(!estimate_resources(g, depths, m, big).over_safe);
    Device tiny = d;
    tiny.lut = tiny.ff = tiny.bram18 = tiny.lutram = 1;
    tiny.dsp = 0;
    const auto t = estimate_resources(g, depths, m, tiny);
    CHECK(t.over);
    CHECK(t.over_resources == std::vector<std::string>{"lut", "ff", "bram18", "lutram"});

    // The depths vector must match the channels.
    CHECK_THROWS_AS(estimate_resources(g, std::vector<std::uint64_t>(3, 2), m, d), std::logic_error);
}

TEST_CASE("resources: deeper FIFOs cost more BRAM, res_type dsp moves multipliers to DSPs", "[resources][estimate]") {
    const ResourceModel m = testsupport::round_model();
    const auto devices = load_devices(default_devices_path());
    const Device& d = find_device(devices, "zc706");
    graph::Graph g = default_graph(false);
    std::vector<std::uint64_t> shallow(g.channels.size(), 2), deep(g.channels.size(), 4096);
    const auto a = estimate_resources(g, shallow, m, d), b = estimate_resources(g, deep, m, d);
    CHECK(b.fifos_total.bram18 > a.fifos_total.bram18);
    check_sum(a.stages_total, b.stages_total);  // stages do not depend on depths

    const double before = a.total.lut;
    for (auto& s : g.stages)
        if (s.kind() == "mvau") s.res_type = "dsp";
    const auto c = estimate_resources(g, shallow, m, d);
    CHECK(c.total.dsp > 0);
    CHECK(c.total.lut < before);
}

TEST_CASE("resources: roofline: the LUT-only MAC bound by hand, bounds in order", "[resources][roofline]") {
    const graph::Graph g = default_graph(false);
    const ResourceModel m = load_resource_model(default_resource_model_path());
    const auto devices = load_devices(default_devices_path());
    const Device& zc706 = find_device(devices, "zc706");

    // Every MVAU of the default config has 8-bit inputs and weights and a 32-bit accumulator:
    // one lane cost.
    std::set<double> lane_luts;
    for (const auto& s : g.stages)
        if (s.kind() == "mvau") lane_luts.insert(mvau_lane_cost(std::get<kernels::MvauConfig>(s.config), m).lut_lane_luts);
    REQUIRE(lane_luts.size() == 1);
    const double lane = *lane_luts.begin();

    // No DSPs: lanes = (LUTs - shell) / lane cost; SPS = lanes x clock / MACs.
    Device lut_only = zc706;
    lut_only.dsp = 0;
    Roofline r = roofline(g, lut_only, m, 100);
    const double lanes = (lut_only.lut - m.shell.lut) / lane;
    CHECK(r.mac_lanes_max == Approx(lanes).epsilon(1e-4));
    CHECK(r.mac_bound_sps == Approx(lanes * 100e6 / g.macs_per_frame()).epsilon(1e-4));

    // With DSPs: one DSP lane each (8 x 8 fits a DSP48E1), their adders in LUTs, the rest LUT lanes.
    const MacLaneCost c = mvau_lane_cost(std::get<kernels::MvauConfig>(g.stages[g.stage_index("embed")].config), m);
    CHECK(c.dsp_lane_dsps == 1);
    r = roofline(g, zc706, m, 100);
    const double dsp_lanes = zc706.dsp - m.shell.dsp;
    const double mixed = dsp_lanes + (zc706.lut - m.shell.lut - dsp_lanes * c.dsp_lane_luts) / c.lut_lane_luts;
    CHECK(r.mac_lanes_max == Approx(mixed).epsilon(1e-4));

    // The roofline is below every bound, and the binding one is named.
    CHECK(r.samples_per_second > 0);
    CHECK(std::isfinite(r.samples_per_second));
    CHECK(r.samples_per_second <= r.mac_bound_sps * (1 + 1e-9));
    CHECK(r.samples_per_second <= r.knn_bound_sps * (1 + 1e-9));
    CHECK(r.samples_per_second <= r.unfold_bound_sps * (1 + 1e-9));
    CHECK(r.samples_per_second == Approx(100e6 / (double)r.cycles_per_frame));
    CHECK(std::set<std::string>{"mac", "knn", "unfold"}.count(r.binding) == 1);
    CHECK(!r.detail.empty());
    REQUIRE(r.knn_pes.size() == 4);
    for (const auto& [name, x] : r.knn_pes) CHECK(x >= 1);
    CHECK(roofline_samples_per_second(g, zc706, m, 100) == r.samples_per_second);
    // Twice the clock, twice the rate.
    CHECK(roofline(g, zc706, m, 200).samples_per_second == Approx(2 * r.samples_per_second).epsilon(1e-4));
    // A larger device reaches at least as far.
    CHECK(roofline(g, find_device(devices, "zcu102"), m, 100).samples_per_second >= r.samples_per_second);
    // Nothing fits on a device smaller than the shell.
    Device none = zc706;
    none.lut = 10;
    CHECK(roofline(g, none, m, 100).samples_per_second == 0);
}

TEST_CASE("resources: roofline: never below a folding that fits", "[resources][roofline]") {
    // The roofline charges a folding less than the full estimate does (lanes and PEs only),
    // so on a device where the default folding fits its rate is at most the roofline's.
    const graph::Graph g = default_graph(false);
    const ResourceModel m = load_resource_model(default_resource_model_path());
    const auto devices = load_devices(default_devices_path());
    Device d = find_device(devices, "zc706");
    const auto e = estimate_resources(g, std::vector<std::uint64_t>(g.channels.size(), 2), m, d);
    // Just enough LUTs and DSPs for the default folding.
    d.lut = e.total.lut;
    d.dsp = std::max(1.0, e.total.dsp);
    const double folding_sps = timing::estimate(g).samples_per_second_ideal();  // the roofline is the ideal schedule's
    const Roofline r = roofline(g, d, m, g.clock_mhz);
    CHECK(r.samples_per_second >= folding_sps * (1 - 1e-9));
    // With the whole grouper budget forced small, the kNN bound binds.
    ResourceModel m2 = m;
    m2.stage<GrouperCoeffs>("grouper").sub_lut_per_bit = 850;  // distance PEs (9-bit differences) of ~23 k LUTs: a few fit
    const Roofline k = roofline(g, find_device(devices, "zc706"), m2, 100);
    CHECK(k.binding == "knn");
    CHECK(k.samples_per_second <= k.knn_bound_sps * (1 + 1e-9));
}
