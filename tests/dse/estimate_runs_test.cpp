// timing::estimate plays a frame by arithmetic runs of token times (fast enough for sweeps);
// timing::estimate_reference plays every token. Field for field equal on the default
// config, on sweeps of it, and on random models and foldings (FPS and URS, selection and
// insertion kNN, skip connections, ReLU lanes, DWCs, latency overrides, fixed FIFO depths).
#include <catch2/catch.hpp>

#include <random>

#include "dse/parameter_space.hpp"
#include "graph/builder.hpp"
#include "pipeline/pipeline_fixtures.hpp"
#include "timing/estimate.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using testsupport::random_divisor;

namespace {

void check_equal(const timing::Estimate& a, const timing::Estimate& b) {
    CHECK(a.cycles_per_frame == b.cycles_per_frame);
    CHECK(a.bottleneck == b.bottleneck);
    CHECK(a.latency_cycles == b.latency_cycles);
    CHECK(a.clock_mhz == b.clock_mhz);
    CHECK(a.macs_per_frame == b.macs_per_frame);
    CHECK(a.fifo_depths == b.fifo_depths);
    CHECK(a.fifo_occupancy == b.fifo_occupancy);
    REQUIRE(a.stages.size() == b.stages.size());
    for (std::size_t i = 0; i < a.stages.size(); ++i) {
        INFO("stage " << a.stages[i].name);
        CHECK(a.stages[i].name == b.stages[i].name);
        CHECK(a.stages[i].kind == b.stages[i].kind);
        CHECK(a.stages[i].cycles_per_frame == b.stages[i].cycles_per_frame);
        CHECK(a.stages[i].first_out == b.stages[i].first_out);
        CHECK(a.stages[i].last_out == b.stages[i].last_out);
        CHECK(a.stages[i].notes == b.stages[i].notes);
    }
}

}  // namespace

TEST_CASE("dse: the run-length estimate equals the token-by-token reference on the default config and sweeps",
          "[dse][estimate]") {
    const auto hw = graph::load_hw_spec(graph::default_hw_path());
    const auto model = graph::load_model_spec(hw.model);
    graph::BuildOptions b;
    b.with_weights = false;
    {
        const auto g = graph::build_graph(model, hw, b);
        check_equal(timing::estimate(g), timing::estimate_reference(g));
    }
    const auto layers = graph::mvau_layer_names(model);
    const auto space = dse::make_space("", {"knn.pes=1,3,16", "s1.*.pe=1,8", "s3.*.simd=2,16", "latency.maxpool.ii=fold,1",
                                            "latency.mvau.depth=0,40", "fifo.default_depth=auto,3"});
    for (std::size_t i = 0; i < space.size(); ++i) {
        graph::HwSpec h = hw;
        space.apply_to(h, i, layers);
        const auto g = graph::build_graph(model, h, b);
        INFO("config " << i);
        check_equal(timing::estimate(g), timing::estimate_reference(g));
    }
}

TEST_CASE("dse: the run-length estimate equals the token-by-token reference on random graphs", "[dse][estimate]") {
    std::mt19937 rng(7);
    testsupport::ScratchDir dir("dse-estimate-runs");
    const std::string hw_file = testsupport::write_text(dir, "hw.yaml", testsupport::tiny_hw_yaml());
    auto pick = [&](std::initializer_list<int> v) {
        return *(v.begin() + std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng));
    };
    int checked = 0;
    for (int trial = 0; trial < 150; ++trial) {
        graph::ModelSpec m;
        m.name = "random" + std::to_string(trial);
        m.points = pick({16, 32, 64, 128});
        m.classes = pick({4, 10});
        m.embedding = pick({4, 8});
        m.sampling = pick({0, 1}) ? "urs" : "fps";
        m.knn_sort = pick({0, 1}) ? "selection" : "insertion";
        m.skip_connections = pick({0, 1});
        int points = m.points;
        const int stages = pick({1, 2, 3});
        for (int s = 0; s < stages && points >= 4; ++s) {
            graph::ModelStageSpec st;
            st.name = "s" + std::to_string(s + 1);
            st.groups = points / pick({1, 2, 4});
            st.neighbours = std::min(st.groups, pick({1, 2, 4, 8}));
            st.expansion = pick({1, 2});
            st.pre_blocks = pick({0, 1, 2});
            st.pos_blocks = pick({0, 1});
            m.stages.push_back(st);
            points = st.groups;
        }
        m.classifier = {pick({8, 16})};
        graph::HwSpec hw = graph::load_hw_spec(hw_file);
        hw.knn_pes = pick({1, 2, 3, 4, 8, 64});
        hw.layers.clear();
        // Random foldings: most divide, and a builder error just skips the trial.
        int w = m.embedding;
        auto fold = [&](const std::string& name, int in, int out) {
            graph::LayerFolding f;
            f.pe = random_divisor(rng, out);
            f.simd = random_divisor(rng, in);
            if (pick({0, 0, 1})) f.relu_simd = random_divisor(rng, out);
            hw.layers[name] = f;
        };
        fold("embed", 3, m.embedding);
        for (const auto& s : m.stages) {
            const int out = w * s.expansion;
            fold(s.name + ".transfer", 2 * w, out);
            for (int b = 0; b < s.pre_blocks; ++b)
                fold(s.name + ".pre" + std::to_string(b) + ".net1", out, out),
                    fold(s.name + ".pre" + std::to_string(b) + ".net2", out, out);
            for (int b = 0; b < s.pos_blocks; ++b)
                fold(s.name + ".pos" + std::to_string(b) + ".net1", out, out),
                    fold(s.name + ".pos" + std::to_string(b) + ".net2", out, out);
            w = out;
        }
        fold("fc1", w, m.classifier[0]);
        fold("fc2", m.classifier[0], m.classes);
        hw.latency["mvau"].depth = pick({0, 1, 4, 12});
        hw.latency["maxpool"].ii = pick({0, 1, 3});
        hw.latency["grouper"].ii = pick({1, 1, 2});
        hw.latency["relu"].depth = pick({0, 2});
        if (pick({0, 0, 1})) hw.fifo_default_depth = pick({1, 2, 16});
        graph::BuildOptions b;
        b.with_weights = false;
        graph::Graph g;
        try {
            g = graph::build_graph(m, hw, b);
        } catch (const InputError& e) {
            continue;
        }
        INFO("trial " << trial << ": " << g.stages.size() << " stages");
        check_equal(timing::estimate(g), timing::estimate_reference(g));
        ++checked;
    }
    CHECK(checked >= 100);
}
