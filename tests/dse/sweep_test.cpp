// dse::sweep: rows of valid and invalid configs, shards, the Pareto front on a hand-made
// set, --timed against the analytic estimate, and the CSV merge's errors.
#include <catch2/catch.hpp>

#include <sstream>

#include "dse/sweep.hpp"
#include "graph/builder.hpp"
#include "pipeline/pipeline_fixtures.hpp"
#include "report/sweep_report.hpp"
#include "resources/resource_estimate.hpp"
#include "support/input_error.hpp"
#include "timing/estimate.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using testsupport::error_of;
using Catch::Contains;

namespace {

dse::SweepSetup tiny_setup(const testsupport::ScratchDir& dir) {
    dse::SweepSetup s;
    s.hw = graph::load_hw_spec(testsupport::write_text(dir, "hw.yaml", testsupport::tiny_hw_yaml()));
    s.model = graph::load_model_spec(testsupport::write_text(dir, "model.yaml", testsupport::tiny_model_yaml()));
    s.layers = graph::mvau_layer_names(s.model);
    s.resource_model = resources::load_resource_model(resources::default_resource_model_path());
    const auto devices = resources::load_devices(resources::default_devices_path());
    s.device = resources::find_device(devices, "zc706");
    return s;
}

}  // namespace

TEST_CASE("dse: the Pareto front of a hand-made set", "[dse][sweep]") {
    //            0    1    2    3    4    5    6    7
    const std::vector<double> cost{10, 20, 20, 30, 15, 40, 30, 5};
    const std::vector<double> gain{5, 8, 6, 8, 5, 9, 8, 1};
    // 7 (cheapest), 0 (5 at 10; 4 gives 5 at 15: dominated), 1 (8 at 20; 2 dominated by 1;
    // 3 and 6 give 8 at 30: dominated by 1), 5 (9 at 40).
    CHECK(dse::pareto_front(cost, gain) == std::vector<std::size_t>{7, 0, 1, 5});
    // Equal points are both on the front; a point equal in cost but worse is not.
    CHECK(dse::pareto_front({1, 1, 1, 2}, {3, 3, 2, 4}) == std::vector<std::size_t>{0, 1, 3});
    CHECK(dse::pareto_front({}, {}).empty());
    CHECK(dse::pareto_front({7}, {0}) == std::vector<std::size_t>{0});
    // The brute-force definition on a pseudo-random set.
    std::vector<double> c, b;
    for (int i = 0; i < 200; ++i) c.push_back((i * 37) % 41), b.push_back((i * 53) % 29);
    const auto front = dse::pareto_front(c, b);
    std::vector<std::size_t> brute;
    for (std::size_t i = 0; i < c.size(); ++i) {
        bool dominated = false;
        for (std::size_t j = 0; j < c.size() && !dominated; ++j)
            dominated = c[j] <= c[i] && b[j] >= b[i] && (c[j] < c[i] || b[j] > b[i]);
        if (!dominated) brute.push_back(i);
    }
    std::vector<std::size_t> sorted = front;
    std::sort(sorted.begin(), sorted.end());
    CHECK(sorted == brute);
}

TEST_CASE("dse: a sweep lists invalid points with the builder's reason", "[dse][sweep]") {
    testsupport::ScratchDir dir("dse-sweep-invalid");
    const auto setup = tiny_setup(dir);
    // s1.transfer has C_out 16: PE 3 does not divide it.
    const auto space = dse::make_space("", {"s1.transfer.pe=1,3,4", "knn.pes=2,4"});
    space.validate(setup.hw, setup.layers);
    const auto rows = dse::run_sweep(setup, space);
    REQUIRE(rows.size() == 6);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        CHECK(rows[i].config == i);
        CHECK(rows[i].values == space.values(i));
        const bool bad = rows[i].values[0] == "3";
        CHECK(rows[i].ok == !bad);
        if (bad) {
            CHECK_THAT(rows[i].reason, Contains("s1.transfer") && Contains("3") && Contains("16"));
            CHECK(rows[i].cycles_per_frame == 0);
        } else {
            CHECK(rows[i].reason.empty());
            CHECK(rows[i].cycles_per_frame > 0);
            CHECK(rows[i].samples_per_second > 0);
            CHECK(rows[i].res.lut > 0);
            CHECK(rows[i].fits);  // a tiny model on a ZC706
        }
    }
    // Each valid row is what estimate + estimate_resources give for the mutated config.
    graph::HwSpec hw = setup.hw;
    space.apply_to(hw, 5, setup.layers);
    graph::BuildOptions b;
    b.with_weights = false;
    const auto g = graph::build_graph(setup.model, hw, b);
    const auto e = timing::estimate(g);
    const auto r = resources::estimate_resources(g, e.fifo_depths, setup.resource_model, setup.device);
    CHECK(rows[5].cycles_per_frame == e.cycles_per_frame);
    CHECK(rows[5].latency_cycles == e.latency_cycles);
    CHECK(rows[5].bottleneck == e.bottleneck);
    CHECK(rows[5].res.lut == r.total.lut);
    CHECK(rows[5].res.bram18 == r.total.bram18);
    CHECK(rows[5].util.ff == r.utilisation.ff);

    // The CSV lists the invalid rows with status and reason.
    std::ostringstream csv;
    report::write_sweep_csv(csv, space, space.size(), rows, false);
    std::istringstream in(csv.str());
    std::string header, line;
    std::getline(in, header);
    CHECK(header ==
          "config,configs,s1.transfer.pe,knn.pes,cycles_per_frame,samples_per_second,latency_cycles,bottleneck,lut,ff,"
          "bram18,lutram,dsp,lut_util,ff_util,bram18_util,lutram_util,dsp_util,fits,fits_safe,status,reason");
    int invalid = 0;
    while (std::getline(in, line)) {
        const auto f = report::split_csv_line(line);
        REQUIRE(f.size() == 22);
        if (f[20] == "invalid") {
            ++invalid;
            CHECK(f[2] == "3");
            CHECK(f[4].empty());
            CHECK_THAT(f[21], Contains("s1.transfer"));
        } else {
            CHECK(f[20] == "ok");
            CHECK(f[18] == "yes");
        }
    }
    CHECK(invalid == 2);
}

TEST_CASE("dse: sweep shards partition the configs by index % n", "[dse][sweep]") {
    testsupport::ScratchDir dir("dse-sweep-shards");
    const auto setup = tiny_setup(dir);
    const auto space = dse::make_space("", {"embed.pe=1,2,4,8", "knn.pes=1,2"});
    const auto all = dse::run_sweep(setup, space);
    std::vector<std::size_t> seen;
    for (std::size_t i = 0; i < 3; ++i) {
        const auto part = dse::run_sweep(setup, space, dse::Shard{i, 3});
        for (const auto& r : part) {
            CHECK(r.config % 3 == i);
            CHECK(r.cycles_per_frame == all[r.config].cycles_per_frame);
            seen.push_back(r.config);
        }
    }
    std::sort(seen.begin(), seen.end());
    CHECK(seen == std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7});
    CHECK(dse::run_sweep(setup, space, dse::Shard{9, 10}).empty());

    CHECK(dse::parse_shard("2/5").index == 2);
    CHECK(dse::parse_shard("2/5").count == 5);
    for (const char* bad : {"5/5", "1", "a/3", "-1/3", "1/0", "1/3x", "/3"})
        CHECK_THAT(error_of([&] { dse::parse_shard(bad); }), Contains("--shard") && Contains(bad));
}

TEST_CASE("dse: sweep --timed agrees with the analytic cycles on auto depths", "[dse][sweep]") {
    testsupport::ScratchDir dir("dse-sweep-timed");
    auto setup = tiny_setup(dir);
    setup.timed = true;
    setup.frames = 3;
    const auto space = dse::make_space("", {"s1.*.pe=1,4", "knn.pes=1,4"});
    const auto rows = dse::run_sweep(setup, space);
    REQUIRE(rows.size() == 4);
    for (const auto& r : rows) {
        INFO("config " << r.config << ": " << r.reason);
        REQUIRE(r.ok);
        REQUIRE(r.timed);
        INFO("analytic " << r.cycles_per_frame << ", timed " << r.timed_cycles_per_frame);
        CHECK(std::abs(r.timed_cycles_per_frame - (double)r.cycles_per_frame) <= 0.02 * (double)r.cycles_per_frame);
        CHECK(r.timed_latency_cycles > 0);
        CHECK(r.timed_samples_per_second == Approx(100e6 / r.timed_cycles_per_frame));
    }
    std::ostringstream csv;
    report::write_sweep_csv(csv, space, space.size(), rows, true);
    CHECK_THAT(csv.str(), Contains("fits_safe,timed_cycles_per_frame,timed_samples_per_second,timed_latency_cycles,status"));
}

TEST_CASE("dse: sweep CSV merge refuses mismatched headers, duplicates and missing configs", "[dse][sweep]") {
    const std::string h = "config,configs,embed.pe,status,reason\n";
    const std::string a = h + "0,3,1,ok,\n2,3,4,ok,\n", b = h + "1,3,2,invalid,\"PE 2, no\"\n";
    CHECK(report::merge_sweep_csvs({b, a}, {"b.csv", "a.csv"}) ==
          h + "0,3,1,ok,\n1,3,2,invalid,\"PE 2, no\"\n2,3,4,ok,\n");
    CHECK_THAT(error_of([&] { report::merge_sweep_csvs({a}, {"a.csv"}); }),
               Contains("1 of 3 configs missing (1)"));
    CHECK_THAT(error_of([&] { report::merge_sweep_csvs({a, b, a}, {"a.csv", "b.csv", "c.csv"}); }),
               Contains("c.csv:2") && Contains("config 0 duplicates a.csv:2"));
    const std::string other = "config,configs,embed.simd,status,reason\n1,3,2,ok,\n";
    CHECK_THAT(error_of([&] { report::merge_sweep_csvs({a, other}, {"a.csv", "o.csv"}); }),
               Contains("o.csv: header differs from a.csv's at column 3: 'embed.simd' instead of 'embed.pe'"));
    CHECK_THAT(error_of([&] { report::merge_sweep_csvs({a, h + "1,4,2,ok,\n"}, {"a.csv", "d.csv"}); }),
               Contains("d.csv:2") && Contains("4 configs"));
    CHECK_THAT(error_of([&] { report::merge_sweep_csvs({a, h + "x,3,2,ok,\n"}, {"a.csv", "d.csv"}); }),
               Contains("d.csv:2") && Contains("'x'"));
    CHECK_THAT(error_of([&] { report::merge_sweep_csvs({a, h + "7,3,2,ok,\n"}, {"a.csv", "d.csv"}); }),
               Contains("config 7 out of range"));
    CHECK_THAT(error_of([&] { report::merge_sweep_csvs({"", a}, {"e.csv", "a.csv"}); }), Contains("e.csv: empty"));
    CHECK_THAT(error_of([&] { report::merge_sweep_csvs({"a,b\n1,2\n"}, {"x.csv"}); }), Contains("not a sweep CSV"));
    CHECK(report::split_csv_line("1,\"a,\"\"b\"\"\",,c") == std::vector<std::string>{"1", "a,\"b\"", "", "c"});
}
