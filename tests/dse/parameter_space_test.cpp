// dse::parameter_space: every path kind and its errors, wildcards, --set parsing, the cross
// product's size and order, grid files.
#include <catch2/catch.hpp>

#include <set>

#include "dse/parameter_space.hpp"
#include "graph/builder.hpp"
#include "pipeline/pipeline_fixtures.hpp"
#include "support/input_error.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using testsupport::error_of;
using Catch::Contains;

namespace {

graph::HwSpec tiny_hw(const testsupport::ScratchDir& dir) {
    return graph::load_hw_spec(testsupport::write_text(dir, "hw.yaml", testsupport::tiny_hw_yaml()));
}
graph::ModelSpec tiny_model(const testsupport::ScratchDir& dir) {
    return graph::load_model_spec(testsupport::write_text(dir, "model.yaml", testsupport::tiny_model_yaml()));
}

}  // namespace

TEST_CASE("dse: every parameter path sets its field", "[dse]") {
    testsupport::ScratchDir dir("dse-paths");
    graph::HwSpec hw = tiny_hw(dir);
    dse::apply(hw, "embed.pe", "4");
    dse::apply(hw, "embed.simd", "3");
    dse::apply(hw, "s1.transfer.relu_simd", "8");
    dse::apply(hw, "fc1.res_type", "dsp");
    dse::apply(hw, "fc1.ram_style", "distributed");
    dse::apply(hw, "default.simd", "2");
    dse::apply(hw, "knn.pes", "8");
    dse::apply(hw, "clock_mhz", "150.5");
    dse::apply(hw, "fifo.default_depth", "64");
    dse::apply(hw, "latency.mvau.depth", "12");
    dse::apply(hw, "latency.s1.pool.ii", "fold");
    dse::apply(hw, "latency.relu.ii", "2");
    CHECK(hw.layers.at("embed").pe == 4);
    CHECK(hw.layers.at("embed").simd == 3);
    // A layer without its own entry starts from `default` (pe 2, simd 1 in the fixture).
    CHECK(hw.layers.at("s1.transfer").relu_simd == 8);
    CHECK(hw.layers.at("s1.transfer").pe == 2);
    CHECK(hw.layers.at("fc1").res_type == "dsp");
    CHECK(hw.layers.at("fc1").ram_style == "distributed");
    CHECK(hw.layers.at("fc1").simd == 1);  // copied from default before default.simd changed
    CHECK(hw.layers.at("default").simd == 2);
    CHECK(hw.knn_pes == 8);
    CHECK(hw.clock_mhz == 150.5);
    CHECK(hw.fifo_default_depth == 64);
    CHECK(hw.latency.at("mvau").depth == 12);
    CHECK(hw.latency.at("s1.pool").ii == 0);  // "fold"
    CHECK(hw.latency.at("relu").ii == 2);
    dse::apply(hw, "fifo.default_depth", "auto");
    CHECK_FALSE(hw.fifo_default_depth.has_value());
    // The mutated config builds and the builder sees the values.
    const auto g = graph::build_graph(tiny_model(dir), hw, [] {
        graph::BuildOptions b;
        b.with_weights = false;
        return b;
    }());
    CHECK(std::get<kernels::GrouperConfig>(g.stages[g.stage_index("s1.group")].config).PEs == 8);
    CHECK(g.clock_mhz == 150.5);
}

TEST_CASE("dse: the schedule paths set the source and the tool", "[dse][schedule]") {
    testsupport::ScratchDir dir("dse-schedule-paths");
    graph::HwSpec hw = tiny_hw(dir);
    dse::apply(hw, "latency.s1.group.schedule", "ideal");
    dse::apply(hw, "hls_tool", "vitis-hls-2022.2");
    CHECK(hw.latency.at("s1.group").schedule == graph::ScheduleSource::Ideal);
    CHECK(hw.hls_tool == graph::HlsTool::VitisHls2022_2);
    graph::BuildOptions b;
    b.with_weights = false;
    auto g = graph::build_graph(tiny_model(dir), hw, b);
    CHECK(g.stages[g.stage_index("s1.group")].latency.schedule == graph::ScheduleSource::Ideal);
    CHECK(g.stages[g.stage_index("embed")].latency.schedule == graph::ScheduleSource::AsWritten);
    CHECK(g.stages[g.stage_index("embed")].latency.tool == graph::HlsTool::VitisHls2022_2);
    // `schedule` is every stage's, over the per-stage choices (as --schedule).
    dse::apply(hw, "schedule", "ideal");
    g = graph::build_graph(tiny_model(dir), hw, b);
    for (const auto& s : g.stages) CHECK(s.latency.schedule == graph::ScheduleSource::Ideal);
    CHECK_THROWS_WITH(dse::apply(hw, "schedule", "fast"), Catch::Contains("parameter 'schedule'") && Catch::Contains("fast"));
    CHECK_THROWS_WITH(dse::apply(hw, "hls_tool", "vivado"), Catch::Contains("vivado-hls-2019.2"));
    CHECK_THROWS_WITH(dse::apply(hw, "latency.mvau.schedule", "fast"), Catch::Contains("as-written"));
}

TEST_CASE("dse: parameter path errors name the path, the value and what was expected", "[dse]") {
    testsupport::ScratchDir dir("dse-path-errors");
    graph::HwSpec hw = tiny_hw(dir);
    auto err = [&](const std::string& path, const std::string& value) {
        return error_of([&] { dse::apply(hw, path, value); });
    };
    CHECK_THAT(err("embed.pes", "2"), Contains("parameter 'embed.pes'") && Contains("unknown layer field 'pes'") &&
                                          Contains("knn.pes"));
    CHECK_THAT(err("bogus", "2"), Contains("parameter 'bogus'") && Contains("unknown parameter"));
    CHECK_THAT(err("knn.pe", "2"), Contains("parameter 'knn.pe'") && Contains("knn.pes"));
    CHECK_THAT(err("embed.pe", "2.5"), Contains("parameter 'embed.pe'") && Contains("got '2.5'") &&
                                           Contains("an integer in [1, 65536]"));
    CHECK_THAT(err("embed.pe", "four"), Contains("got 'four'") && Contains("integer"));
    CHECK_THAT(err("embed.pe", "0"), Contains("got '0'") && Contains("[1, 65536]"));
    CHECK_THAT(err("embed.relu_simd", "-1"), Contains("got '-1'") && Contains("[0, 65536]"));
    CHECK_THAT(err("embed.res_type", "bram"), Contains("got 'bram'") && Contains("one of lut, dsp"));
    CHECK_THAT(err("embed.ram_style", "ultra"), Contains("one of auto, block, distributed"));
    CHECK_THAT(err("knn.pes", "0"), Contains("parameter 'knn.pes'") && Contains("got '0'"));
    CHECK_THAT(err("clock_mhz", "fast"), Contains("parameter 'clock_mhz'") && Contains("a number in [1, 2000]"));
    CHECK_THAT(err("clock_mhz", "5000"), Contains("got '5000'"));
    CHECK_THAT(err("fifo.default_depth", "deep"), Contains("got 'deep'") && Contains("auto or an integer"));
    CHECK_THAT(err("fifo.depth", "2"), Contains("parameter 'fifo.depth'"));
    CHECK_THAT(err("latency.mvau.ii", "x"), Contains("got 'x'") && Contains("fold or an integer"));
    CHECK_THAT(err("latency.mvau.depth", "fold"), Contains("got 'fold'") && Contains("integer in [0,"));
    CHECK_THAT(err("latency.mvau", "3"), Contains("latency.<kind or stage>.ii"));
    CHECK_THAT(err("latency.mvau.lat", "3"), Contains("parameter 'latency.mvau.lat'"));
    CHECK_THAT(err("*.pe", "2"), Contains("parameter '*.pe'") && Contains("needs the model's layer names"));
    CHECK_THAT(err("s*1.pe", "2"), Contains("a wildcard is"));
    CHECK_THAT(err("", "2"), Contains("empty path"));
    CHECK(err("embed.pe", "8").empty());
}

TEST_CASE("dse: mvau_layer_names matches the builder's MVAU layers", "[dse]") {
    testsupport::ScratchDir dir("dse-layers");
    for (const bool tiny : {true, false}) {
        const auto hw = tiny ? tiny_hw(dir) : graph::load_hw_spec(graph::default_hw_path());
        const auto m = tiny ? tiny_model(dir) : graph::load_model_spec(hw.model);
        graph::BuildOptions b;
        b.with_weights = false;
        const auto g = graph::build_graph(m, hw, b);
        std::vector<std::string> from_graph;
        for (const auto& s : g.stages)
            if (s.kind() == "mvau") from_graph.push_back(s.layer);
        CHECK(graph::mvau_layer_names(m) == from_graph);
    }
}

TEST_CASE("dse: wildcards expand to every layer or a prefix's layers", "[dse]") {
    testsupport::ScratchDir dir("dse-wildcards");
    const auto layers = graph::mvau_layer_names(tiny_model(dir));
    CHECK(dse::expand_path("*.pe", layers).size() == layers.size());
    CHECK(dse::expand_path("s1.*.simd", layers) ==
          std::vector<std::string>{"s1.transfer.simd", "s1.pre0.net1.simd", "s1.pre0.net2.simd", "s1.pos0.net1.simd",
                                   "s1.pos0.net2.simd"});
    CHECK(dse::expand_path("s1.pre0.*.pe", layers) ==
          std::vector<std::string>{"s1.pre0.net1.pe", "s1.pre0.net2.pe"});
    CHECK(dse::expand_path("embed.pe", layers) == std::vector<std::string>{"embed.pe"});
    CHECK_THAT(error_of([&] { dse::expand_path("s9.*.pe", layers); }),
               Contains("parameter 's9.*.pe'") && Contains("matches no layer"));
    // `s1.*` does not match `s10...`-like names that merely start with "s1".
    CHECK(dse::expand_path("s1.*.pe", {"s1.transfer", "s10.transfer"}) == std::vector<std::string>{"s1.transfer.pe"});

    graph::HwSpec hw = tiny_hw(dir);
    dse::apply(hw, "s2.*.pe", "4", layers);
    CHECK(hw.layers.at("s2.transfer").pe == 4);
    CHECK(hw.layers.at("s2.pre0.net2").pe == 4);
    CHECK_FALSE(hw.has_layer("s1.transfer"));
    // An error names the wildcard path the user wrote.
    CHECK_THAT(error_of([&] { dse::apply(hw, "*.simd", "x", layers); }), Contains("parameter '*.simd'"));

    CHECK_THAT(error_of([&] { dse::validate_path("s1.tranfser.pe", &layers); }),
               Contains("no MVAU layer 's1.tranfser'") && Contains("did you mean 's1.transfer.pe'?"));
    // The hw config's nesting typed into the path: the path it meant.
    CHECK_THAT(error_of([&] { dse::validate_path("layers.s2.transfer.simd", &layers); }),
               Contains("no MVAU layer 'layers.s2.transfer'") && Contains("did you mean 's2.transfer.simd'?"));
    CHECK(error_of([&] { dse::validate_path("default.pe", &layers); }).empty());
    CHECK(error_of([&] { dse::validate_path("s1.tranfser.pe"); }).empty());  // no layers: shape only
}

TEST_CASE("dse: a wildcard applies before a concrete path, whatever the column order", "[dse]") {
    testsupport::ScratchDir dir("dse-specificity");
    const auto layers = graph::mvau_layer_names(tiny_model(dir));
    const auto space = dse::make_space("", {"embed.pe=1", "s1.*.pe=8", "*.pe=4"});
    graph::HwSpec hw = tiny_hw(dir);
    space.apply_to(hw, 0, layers);
    CHECK(hw.layers.at("embed").pe == 1);
    CHECK(hw.layers.at("s1.transfer").pe == 8);
    CHECK(hw.layers.at("fc2").pe == 4);
}

TEST_CASE("dse: --set parsing", "[dse]") {
    const auto a = dse::parse_set("embed.pe=1, 2 ,4");
    CHECK(a.path == "embed.pe");
    CHECK(a.values == std::vector<std::string>{"1", "2", "4"});
    CHECK(dse::parse_set("knn.pes=8").values == std::vector<std::string>{"8"});
    CHECK_THAT(error_of([] { dse::parse_set("embed.pe"); }), Contains("expected PATH=V1,V2"));
    CHECK_THAT(error_of([] { dse::parse_set("=1,2"); }), Contains("empty path"));
    CHECK_THAT(error_of([] { dse::parse_set("embed.pe=1,,2"); }), Contains("an empty value"));
    CHECK_THAT(error_of([] { dse::parse_set("embed.pe="); }), Contains("an empty value"));
    CHECK_THAT(error_of([] { dse::parse_set("embed.pee=1"); }),
               Contains("parameter 'embed.pee'") && Contains("did you mean 'embed.pe'?"));
    CHECK_THAT(error_of([] { dse::parse_set("knn.pe=1"); }), Contains("did you mean 'knn.pes'?"));
    CHECK_THAT(error_of([] { dse::make_space("", {"embed.pe=1", "embed.pe=2"}); }),
               Contains("parameter 'embed.pe'") && Contains("given twice"));
}

TEST_CASE("dse: --set ranges A..B, A..B:S, A..B:xF", "[dse]") {
    using V = std::vector<std::string>;
    CHECK(dse::parse_set("knn.pes=1..8").values == V{"1", "2", "3", "4", "5", "6", "7", "8"});
    CHECK(dse::parse_set("embed.pe=1,2,4..64:x2").values == V{"1", "2", "4", "8", "16", "32", "64"});
    CHECK(dse::parse_set("embed.pe=1..10:4").values == V{"1", "5", "9"});
    CHECK(dse::parse_set("embed.pe=3..20:x3").values == V{"3", "9"});
    CHECK(dse::parse_set("embed.pe=2..10:+4").values == V{"2", "6", "10"});
    CHECK(dse::parse_set("embed.pe=5..5").values == V{"5"});
    CHECK(dse::parse_set("embed.pe=fold,2..3").values == V{"fold", "2", "3"});
    CHECK_THAT(error_of([] { dse::parse_set("embed.pe=8..1"); }),
               Contains("--set 'embed.pe=8..1': got '8..1'") && Contains("A > B"));
    CHECK_THAT(error_of([] { dse::parse_set("embed.pe=1..8:x1"); }), Contains("got '1..8:x1'") && Contains("F >= 2"));
    CHECK_THAT(error_of([] { dse::parse_set("embed.pe=0..8:x2"); }), Contains("A >= 1"));
    CHECK_THAT(error_of([] { dse::parse_set("embed.pe=1..8:0"); }), Contains("a step S >= 1"));
    CHECK_THAT(error_of([] { dse::parse_set("embed.pe=1..x"); }), Contains("got '1..x'") && Contains("A..B:xF"));
    CHECK_THAT(error_of([] { dse::parse_set("embed.pe=1..100000"); }), Contains("at most 10000 values"));
}

TEST_CASE("dse: the cross product's size and order (first axis slowest)", "[dse]") {
    const auto s = dse::make_space("", {"embed.pe=1,2", "knn.pes=1,2,4", "clock_mhz=100,200"});
    REQUIRE(s.size() == 12);
    CHECK(s.columns == std::vector<std::string>{"embed.pe", "knn.pes", "clock_mhz"});
    std::vector<std::vector<std::string>> all;
    for (std::size_t i = 0; i < s.size(); ++i) all.push_back(s.values(i));
    CHECK(all[0] == std::vector<std::string>{"1", "1", "100"});
    CHECK(all[1] == std::vector<std::string>{"1", "1", "200"});
    CHECK(all[2] == std::vector<std::string>{"1", "2", "100"});
    CHECK(all[5] == std::vector<std::string>{"1", "4", "200"});
    CHECK(all[6] == std::vector<std::string>{"2", "1", "100"});
    CHECK(all[11] == std::vector<std::string>{"2", "4", "200"});
    std::set<std::vector<std::string>> distinct(all.begin(), all.end());
    CHECK(distinct.size() == 12);
}

TEST_CASE("dse: a grid file of listed points crossed with set axes", "[dse]") {
    testsupport::ScratchDir dir("dse-grid");
    const std::string grid = testsupport::write_text(dir, "grid.yaml",
                                                     "points:\n"
                                                     "  - {embed.pe: 2, fc1.simd: 4}\n"
                                                     "  - {embed.pe: 4}\n"
                                                     "  - {\"*.pe\": 1, latency.mvau.ii: fold}\n"
                                                     "set:\n"
                                                     "  knn.pes: [1, 2]\n"
                                                     "  clock_mhz: 125\n");
    const auto s = dse::make_space(grid, {"s1.*.simd=1,2"});
    CHECK(s.columns == std::vector<std::string>{"embed.pe", "fc1.simd", "*.pe", "latency.mvau.ii", "knn.pes",
                                                "clock_mhz", "s1.*.simd"});
    REQUIRE(s.size() == 3 * 2 * 1 * 2);
    CHECK(s.values(0) == std::vector<std::string>{"2", "4", "", "", "1", "125", "1"});
    CHECK(s.values(3) == std::vector<std::string>{"2", "4", "", "", "2", "125", "2"});
    CHECK(s.values(4) == std::vector<std::string>{"4", "", "", "", "1", "125", "1"});
    CHECK(s.values(11) == std::vector<std::string>{"", "", "1", "fold", "2", "125", "2"});

    // Only points, only set.
    CHECK(dse::load_grid(testsupport::write_text(dir, "p.yaml", "points: [{embed.pe: 1}, {embed.pe: 2}]\n")).size() == 2);
    CHECK(dse::load_grid(testsupport::write_text(dir, "s.yaml", "set: {embed.pe: [1, 2], fc1.pe: [1, 2, 4]}\n")).size() == 6);

    auto grid_error = [&](const std::string& text) {
        const std::string f = testsupport::write_text(dir, "bad.yaml", text);
        return error_of([&] { dse::load_grid(f); });
    };
    CHECK_THAT(grid_error("sets: {embed.pe: [1]}\n"), Contains("bad.yaml") && Contains("'sets'") && Contains("unknown field"));
    CHECK_THAT(grid_error("set: {embed.pee: [1]}\n"), Contains("set.embed.pee") && Contains("unknown layer field"));
    CHECK_THAT(grid_error("points: [{embed.pe: 1, knn.pe: 2}]\n"), Contains("knn.pe"));
    CHECK_THAT(grid_error("set: {embed.pe: []}\n"), Contains("empty list"));
    CHECK_THAT(grid_error("points: []\n"), Contains("empty list of points"));
    CHECK_THAT(grid_error("set: {embed.pe: [1]}\npoints: [{embed.pe: 2}]\n"), Contains("given twice"));
    CHECK_THAT(grid_error("name: x\n"), Contains("unknown field"));
    CHECK_THAT(grid_error("{}\n"), Contains("needs `set:` and/or `points:`"));
    CHECK_THAT(error_of([&] { dse::load_grid(dir.file("missing.yaml")); }), Contains("cannot open"));
}

TEST_CASE("dse: validate catches a bad value or layer before a sweep", "[dse]") {
    testsupport::ScratchDir dir("dse-validate");
    const auto hw = tiny_hw(dir);
    const auto layers = graph::mvau_layer_names(tiny_model(dir));
    CHECK(error_of([&] { dse::make_space("", {"*.pe=1,2", "knn.pes=1,4"}).validate(hw, layers); }).empty());
    CHECK_THAT(error_of([&] { dse::make_space("", {"embed.pe=1,x"}).validate(hw, layers); }),
               Contains("parameter 'embed.pe'") && Contains("got 'x'"));
    CHECK_THAT(error_of([&] { dse::make_space("", {"s7.transfer.pe=1"}).validate(hw, layers); }),
               Contains("no MVAU layer 's7.transfer'"));
    CHECK_THAT(error_of([&] { dse::make_space("", {"s7.*.pe=1"}).validate(hw, layers); }), Contains("matches no layer"));
}
