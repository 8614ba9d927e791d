// The functional path's MVAU + requant (+ ReLU, + max-pool) fusion and the narrow hand-offs
// between chains (functional/fused_mvau.hpp): on the trained ModelNet40 weights (every MVAU
// gets a requant stage, its outputs round and saturate), frames run fused (with and without
// the hand-offs) and unfused give the same labels, scores and per-stage counters, the
// requant stages' overflows included; where nothing fuses (library: any, no
// requant stages) no chain is formed.
#include <catch2/catch.hpp>

#include "accuracy/evaluation.hpp"
#include "functional/functional_run.hpp"
#include "graph/builder.hpp"
#include "io/dataset.hpp"
#include "io/weights_file.hpp"
#include "kernels/mvau_int16.hpp"

using namespace hls4pc;

namespace {

const std::string kWeights = std::string(HLS4PC_SOURCE_DIR) + "/data/modelnet40_real_pointmlp_lite_w8a8.h5";

graph::Graph build(graph::LibraryMode mode, const io::WeightsFile& w) {
    graph::HwSpec hw = graph::load_hw_spec(graph::default_hw_path());
    hw.library = mode;
    graph::BuildOptions b;
    b.weights_file = &w;
    return graph::build_graph(graph::load_model_spec(hw.model), hw, b);
}

// MVAUs directly followed by a requant stage (what may fuse), counted from the graph.
std::size_t mvau_requant_pairs(const graph::Graph& g) {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 1 < g.stages.size(); ++i)
        n += g.stages[i].kind() == "mvau" && g.stages[i + 1].kind() == "requant";
    return n;
}

}  // namespace

TEST_CASE("fused mvau: fused and unfused frames give the same labels, scores and counters", "[pipeline][fusion]") {
    const io::WeightsFile w = io::load_weights_file(kWeights);
    const graph::Graph g = build(graph::LibraryMode::Requant, w);
    functional::FunctionalPipeline fused(g, true), wide(g, true, false), plain(g, false);
    REQUIRE(mvau_requant_pairs(g) == 28);
    CHECK(fused.fused_chains() == 28);
    CHECK(wide.fused_chains() == 28);
    CHECK(wide.narrow_handoffs() == 0);
    // Each stage's transfer MVAU reads its grouper's [neighbour | center] rows (when this CPU
    // has an integer kernel; the float paths share nothing).
    if (kernels::detail::int16_gemm_supported()) {
        CHECK(fused.grouped_chains() == 4);
        // Chains an MVAU chain alone reads (through DWCs): transfer -> pre0.net1 -> pre0.net2
        // in each stage, pos0.net1 -> pos0.net2, s3's second pre and pos blocks, fc1 -> fc2 ->
        // fc3; every stage's pre block ends in its max-pool, and s4's pos block in the global one.
        CHECK(fused.narrow_handoffs() == 18);
        CHECK(fused.pooled_chains() == 5);
    }
    CHECK(plain.fused_chains() == 0);

    io::DatasetOptions d;
    d.points = g.points;
    d.limit = 6;
    const auto data = io::load_dataset(std::string(HLS4PC_SOURCE_DIR) + "/data/procedural40", d);
    std::uint64_t ignored = 0;
    const auto clouds = accuracy::quantize_clouds(data.clouds, g.point_format, &ignored);
    std::uint64_t requant_overflows = 0;
    for (std::size_t f = 0; f < clouds.size(); ++f) {
        INFO("frame " << f);
        const auto a = fused.run_frame(clouds[f]);
        const auto w64 = wide.run_frame(clouds[f]);  // fused, int64 frames between the chains
        const auto b = plain.run_frame(clouds[f]);
        CHECK(a.predicted == b.predicted);
        CHECK(a.scores == b.scores);
        CHECK(w64.scores == b.scores);
        REQUIRE(a.counters.size() == b.counters.size());
        for (std::size_t i = 0; i < g.stages.size(); ++i) {
            INFO(g.stages[i].name);
            CHECK(a.counters[i].overflows == b.counters[i].overflows);
            CHECK(a.counters[i].hazards == b.counters[i].hazards);
            CHECK(w64.counters[i].overflows == b.counters[i].overflows);
            if (g.stages[i].kind() == "requant") requant_overflows += b.counters[i].total_overflows();
        }
    }
    // The attribution was exercised: these weights' requant stages do saturate.
    CHECK(requant_overflows > 0);
}

TEST_CASE("fused mvau: without requant stages nothing fuses", "[pipeline][fusion]") {
    const io::WeightsFile w = io::load_weights_file(kWeights);
    const graph::Graph g = build(graph::LibraryMode::Any, w);
    functional::FunctionalPipeline p(g, true);
    CHECK(p.fused_chains() == 0);
}
