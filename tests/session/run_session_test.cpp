// session::run_session called as an embedding program would, without the CLI: its results
// checked against the library's parts run directly (the data set's labels, the functional
// path's scores, the estimate).
#include <catch2/catch.hpp>

#include "accuracy/evaluation.hpp"
#include "functional/functional_run.hpp"
#include "io/dataset.hpp"
#include "io/synthetic_clouds.hpp"
#include "session/run_session.hpp"
#include "support/stream_collector.hpp"
#include "timing/estimate.hpp"

using namespace hls4pc;

TEST_CASE("run_session: a functional accuracy run on the bundled data", "[session]") {
    session::RunOptions o;
    o.functional = true;
    o.limit = 4;
    o.frames = 1;
    o.threads = 2;
    std::optional<testsupport::StreamCollector> sink;
    std::string sink_source;
    o.stream_sink = [&](const graph::Graph& g, std::uint64_t frames, const std::string& source) {
        sink_source = source;
        return &sink.emplace(frames, g.channels.size());
    };
    const session::RunResult r = session::run_session(o);
    REQUIRE_FALSE(r.float_reference);
    REQUIRE(r.graph);
    REQUIRE(r.evaluation);
    const graph::Graph& g = *r.graph;
    CHECK(r.summary.mode == "functional");
    CHECK(r.summary.graph == &g);
    CHECK(g.weights_source.find("pointmlp_lite_w8a8.h5") != std::string::npos);  // the bundled weights

    // The bundled data set's first 4 clouds and labels, through the functional path directly.
    io::DatasetOptions d;
    d.points = 512;
    d.limit = 4;
    d.classes = 40;
    const io::Dataset data = io::load_dataset(session::bundled_path("data/procedural40"), d);
    REQUIRE(data.labels.size() == 4);
    CHECK(r.summary.labels == std::vector<std::int64_t>(data.labels.begin(), data.labels.end()));
    CHECK(r.evaluation->fixed_metrics.samples == 4);
    std::uint64_t overflows = 0;
    const auto expected = functional::run_functional(g, accuracy::quantize_clouds(data.clouds, g.point_format, &overflows), 1);
    REQUIRE(r.summary.functional);
    REQUIRE(r.summary.functional->size() == 4);
    for (std::size_t f = 0; f < 4; ++f) {
        INFO("cloud " << f);
        CHECK((*r.summary.functional)[f].scores == expected[f].scores);
        CHECK((*r.summary.functional)[f].predicted == expected[f].predicted);
    }
    // One frame's streams handed over (the dump directory's content), the input stream among them.
    REQUIRE(sink);
    CHECK(sink_source == "functional");
    CHECK(sink->misuse.empty());
    REQUIRE(sink->streams.size() == 1);
    CHECK(sink->calls == g.channels.size());
    CHECK(sink->streams[0][(std::size_t)g.input_channel].size() == 512 * 3);
    std::vector<kernels::Frame> direct;
    functional::FunctionalPipeline(g).run_frame(accuracy::quantize_clouds({data.clouds[0]}, g.point_format, &overflows)[0], &direct);
    CHECK(sink->streams[0] == direct);

    // Timing and resources of a functional run come from the estimate.
    const timing::Estimate e = timing::estimate(g);
    CHECK(r.summary.estimate.cycles_per_frame == e.cycles_per_frame);
    CHECK(r.resources.samples_per_second == e.samples_per_second());
    CHECK(r.resources.estimate.total.lut > 0);
    CHECK_FALSE(r.vcd);
}

TEST_CASE("run_session: SystemC frames of synthetic clouds agree with the functional path and the estimate",
          "[session]") {
    session::RunOptions o;
    o.synthetic = true;
    o.frames = 2;
    o.fifo_search = false;
    o.vcd = true;
    const session::RunResult r = session::run_session(o);
    REQUIRE(r.graph);
    const graph::Graph& g = *r.graph;
    CHECK(r.summary.mode == "systemc");
    CHECK_FALSE(r.evaluation);  // no data set, no accuracy
    CHECK(r.summary.labels.empty());
    REQUIRE(r.summary.sim);
    const systemc::SimResult& sim = *r.summary.sim;
    REQUIRE(sim.completed);
    REQUIRE(sim.frames.size() == 2);

    std::uint64_t overflows = 0;
    const auto clouds = io::synthetic_float_clouds(2, 512, o.data_seed);
    const auto expected = functional::run_functional(g, accuracy::quantize_clouds(clouds, g.point_format, &overflows), 1);
    for (std::size_t f = 0; f < 2; ++f) {
        INFO("frame " << f);
        CHECK(sim.frames[f].scores == expected[f].scores);
    }
    // Frame 0 runs through an empty pipeline whose auto-depth FIFOs never fill: the
    // estimate's latency (docs/estimate.md).
    const timing::Estimate e = timing::estimate(g);
    CHECK(sim.frames[0].last_out - sim.frames[0].first_in == e.latency_cycles);
    CHECK(r.resources.samples_per_second == g.clock_mhz * 1e6 / sim.cycles_per_frame());
    REQUIRE(r.vcd);
    CHECK(r.vcd->changes() > 0);
}
