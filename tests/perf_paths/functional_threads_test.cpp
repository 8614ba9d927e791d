// The fast functional path on the bundled trained weights (saturating RND_CONV formats, the
// int8/float GEMM, the kNN fast path): identical bits, counters and groups for any thread
// count and for a reused pipeline (recycled buffers), and the same bits as the SystemC run.
#include <catch2/catch.hpp>

#include <string>

#include "accuracy/evaluation.hpp"
#include "functional/functional_run.hpp"
#include "graph/builder.hpp"
#include "io/dataset.hpp"
#include "io/weights_file.hpp"
#include "systemc/fifo_sizing.hpp"
#include "systemc/pipeline_sim.hpp"

using namespace hls4pc;

namespace {

struct Trained {
    io::WeightsFile wf;
    graph::Graph g;
    std::vector<kernels::Frame> clouds;
};

Trained trained(std::size_t clouds) {
    Trained t;
    const std::string src = HLS4PC_SOURCE_DIR;
    const auto hw = graph::load_hw_spec(graph::default_hw_path());
    t.wf = io::load_weights_file(src + "/data/procedural40/pointmlp_lite_w8a8.h5");
    graph::BuildOptions bo;
    bo.weights_file = &t.wf;
    t.g = graph::build_graph(graph::load_model_spec(hw.model), hw, bo);
    io::DatasetOptions d;
    d.points = t.g.points;
    d.limit = clouds;
    const auto data = io::load_dataset(src + "/data/procedural40", d);
    std::uint64_t ignored = 0;
    t.clouds = accuracy::quantize_clouds(data.clouds, t.g.point_format, &ignored);
    return t;
}

void require_same(const functional::FrameResult& a, const functional::FrameResult& b) {
    REQUIRE(a.predicted == b.predicted);
    REQUIRE(a.scores == b.scores);
    REQUIRE(a.counters.size() == b.counters.size());
    for (std::size_t i = 0; i < a.counters.size(); ++i) {
        REQUIRE(a.counters[i].overflows == b.counters[i].overflows);
        REQUIRE(a.counters[i].hazards == b.counters[i].hazards);
    }
    REQUIRE(a.grouping.size() == b.grouping.size());
    for (std::size_t i = 0; i < a.grouping.size(); ++i) {
        REQUIRE(a.grouping[i].sampled == b.grouping[i].sampled);
        REQUIRE(a.grouping[i].neighbours == b.grouping[i].neighbours);
    }
}

}  // namespace

TEST_CASE("functional path: identical bits for 1, 2 and 3 threads and for a reused pipeline", "[pipeline][perf]") {
    const Trained t = trained(7);
    const auto one = functional::run_functional(t.g, t.clouds, 1);
    for (int threads : {2, 3}) {
        const auto many = functional::run_functional(t.g, t.clouds, threads);
        REQUIRE(many.size() == one.size());
        for (std::size_t f = 0; f < one.size(); ++f) require_same(many[f], one[f]);
    }
    // One pipeline, frames in reverse order and each twice (its buffers recycled between
    // frames, streams captured on some): the same results as fresh pipelines.
    functional::FunctionalPipeline p(t.g);
    for (std::size_t k = 0; k < 2 * one.size(); ++k) {
        const std::size_t f = one.size() - 1 - k % one.size();
        std::vector<kernels::Frame> streams;
        const auto r = k % 3 == 0 ? p.run_frame(t.clouds[f], &streams) : p.run_frame(t.clouds[f]);
        require_same(r, one[f]);
        if (k % 3 == 0) CHECK(streams[(std::size_t)t.g.score_channel] == one[f].scores);
    }
    // Not a constant run: the clouds give different scores.
    CHECK(one[0].scores != one[1].scores);
}

TEST_CASE("SystemC and functional runs give the same bits on the trained weights", "[pipeline][bits][perf]") {
    const Trained t = trained(2);
    const auto functional = functional::run_functional(t.g, t.clouds, 2);
    systemc::SimOptions o;
    o.frames = 2;
    o.clouds = &t.clouds;
    const auto r = systemc::simulate(t.g, systemc::resolve_depths(t.g), o);
    REQUIRE(r.completed);
    for (std::size_t f = 0; f < 2; ++f) {
        CHECK(r.frames[f].predicted == functional[f].predicted);
        CHECK(r.frames[f].scores == functional[f].scores);
    }
    for (std::size_t i = 0; i < t.g.stages.size(); ++i) {
        functional::StageCounters both;
        both.add(functional[0].counters[i]);
        both.add(functional[1].counters[i]);
        INFO(t.g.stages[i].name);
        CHECK(r.stages[i].counters.overflows == both.overflows);
        CHECK(r.stages[i].counters.hazards == both.hazards);
    }
}
