// The SystemC run and the functional path give the same bits (they share the kernels, at
// different granularities: a few pixels a call against a whole frame), and the bits do
// not depend on FIFO depths — only the cycles do (latency-insensitive, as MatchLib tests).
#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "functional/functional_run.hpp"
#include "io/synthetic_clouds.hpp"
#include "pipeline/pipeline_fixtures.hpp"
#include "systemc/fifo_sizing.hpp"
#include "systemc/pipeline_sim.hpp"
#include "support/stream_collector.hpp"

using namespace hls4pc;

TEST_CASE("SystemC and functional runs give the same bits on the default config", "[pipeline][bits]") {
    const auto hw = graph::load_hw_spec(graph::default_hw_path());
    const auto g = graph::build_graph(graph::load_model_spec(hw.model), hw);
    const auto clouds = io::synthetic_clouds(2, g.points, g.point_format, 11);
    const auto functional = functional::run_functional(g, clouds, 2);
    systemc::SimOptions o;
    o.frames = 2;
    o.clouds = &clouds;
    const auto r = systemc::simulate(g, systemc::resolve_depths(g), o);
    REQUIRE(r.completed);
    for (std::size_t f = 0; f < 2; ++f) {
        CHECK(r.frames[f].predicted == functional[f].predicted);
        CHECK(r.frames[f].scores == functional[f].scores);
        CHECK(r.frames[f].scores.size() == 40);
    }
    // The same overflow counts stage by stage.
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        functional::StageCounters both;
        both.add(functional[0].counters[i]);
        both.add(functional[1].counters[i]);
        INFO(g.stages[i].name);
        CHECK(r.stages[i].counters.overflows == both.overflows);
        CHECK(r.stages[i].counters.hazards == both.hazards);
    }
    // Different clouds give different scores (the run is not constant).
    CHECK(functional[0].scores != functional[1].scores);
}

TEST_CASE("output bits do not depend on FIFO depths", "[pipeline][bits]") {
    testsupport::ScratchDir dir("bits-depths");
    const auto g = testsupport::build_from_yaml(dir, testsupport::tiny_model_yaml(true), testsupport::tiny_hw_yaml());
    const auto clouds = io::synthetic_clouds(3, g.points, g.point_format, 3);
    const auto reference = functional::run_functional(g, clouds, 1);
    std::mt19937 rng(7);
    std::set<std::uint64_t> cycle_counts;
    for (int trial = 0; trial < 6; ++trial) {
        std::vector<std::uint64_t> depths;
        for (const auto& c : g.channels)
            depths.push_back(std::uniform_int_distribution<std::uint64_t>(1, 3 * c.words_per_token)(rng));
        systemc::SimOptions o;
        o.frames = 3;
        o.clouds = &clouds;
        const auto r = systemc::simulate(g, depths, o);
        REQUIRE(r.completed);
        for (std::size_t f = 0; f < 3; ++f) {
            CHECK(r.frames[f].scores == reference[f].scores);
            CHECK(r.frames[f].predicted == reference[f].predicted);
        }
        cycle_counts.insert(r.end_cycle);
    }
    CHECK(cycle_counts.size() > 1);  // the depths did change the timing
}

TEST_CASE("a run hands over each stream of the first frames as it goes, the functional path's values", "[pipeline][bits]") {
    testsupport::ScratchDir dir("bits-streams");
    const auto g = testsupport::build_from_yaml(dir, testsupport::tiny_model_yaml(), testsupport::tiny_hw_yaml());
    const auto clouds = io::synthetic_clouds(4, g.points, g.point_format, 5);
    functional::FunctionalPipeline pipeline(g);
    std::vector<std::vector<kernels::Frame>> expected(2);
    for (std::size_t f = 0; f < 2; ++f) pipeline.run_frame(clouds[f], &expected[f]);
    testsupport::StreamCollector sink(2, g.channels.size());
    systemc::SimOptions o;
    o.frames = 4;
    o.clouds = &clouds;
    o.stream_sink = &sink;
    o.stream_frames = 2;
    const auto r = systemc::simulate(g, systemc::resolve_depths(g), o);
    REQUIRE(r.completed);
    CHECK(sink.misuse.empty());
    CHECK(sink.calls == 2 * g.channels.size());  // frames 2 and 3 not handed over
    const double end_ns = (double)r.end_cycle * 1e3 / g.clock_mhz;
    for (std::size_t f = 0; f < 2; ++f)
        for (std::size_t i = 0; i < g.channels.size(); ++i) {
            INFO("frame " << f << " channel " << g.channels[i].name);
            CHECK(sink.streams[f][i] == expected[f][i]);
            CHECK(sink.streams[f][i].size() == g.channels[i].tokens_per_frame * g.channels[i].values_per_token);
            // Handed over while the run goes (frame 2 follows), not collected to the end.
            CHECK(sink.handed_at_ns[f][i] >= 0);
            CHECK(sink.handed_at_ns[f][i] < end_ns);
        }
    CHECK(sink.streams[0][g.input_channel] == clouds[0]);
    for (std::size_t f = 0; f < 4; ++f) CHECK(r.frames[f].scores == pipeline.run_frame(clouds[f]).scores);
}

TEST_CASE("a second simulation reuses the first one's MVAU kernels only for the same weights", "[pipeline][bits]") {
    testsupport::ScratchDir dir("bits-kept-kernels");
    const auto m = graph::load_model_spec(testsupport::write_text(dir, "model.yaml", testsupport::tiny_model_yaml()));
    const auto h = graph::load_hw_spec(testsupport::write_text(dir, "hw.yaml", testsupport::tiny_hw_yaml()));
    graph::BuildOptions other_seed;
    other_seed.seed = 2;
    const auto g = graph::build_graph(m, h), g2 = graph::build_graph(m, h, other_seed);
    const auto clouds = io::synthetic_clouds(2, g.points, g.point_format, 9);
    const auto depths = systemc::resolve_depths(g);
    const auto run = [&](const graph::Graph& graph) {
        systemc::SimOptions o;
        o.frames = 2;
        o.clouds = &clouds;
        const auto r = systemc::simulate(graph, depths, o);
        REQUIRE(r.completed);
        return r;
    };
    const auto first = run(g), again = run(g), other = run(g2);  // again: g's kernels kept
    const auto reference = functional::run_functional(g, clouds, 1), reference2 = functional::run_functional(g2, clouds, 1);
    CHECK(again.end_cycle == first.end_cycle);
    for (std::size_t f = 0; f < 2; ++f) {
        CHECK(first.frames[f].scores == reference[f].scores);
        CHECK(again.frames[f].scores == reference[f].scores);
        CHECK(other.frames[f].scores == reference2[f].scores);
    }
    CHECK(reference[0].scores != reference2[0].scores);  // the other weights do change the bits
    for (std::size_t i = 0; i < g.stages.size(); ++i) CHECK(again.stages[i].counters.overflows == first.stages[i].counters.overflows);
}
