// `estimate` (the latency models summed, no simulation) against the SystemC run: with auto
// FIFO depths, every steady-state interval between frame completions (after the first) of
// the run equals the estimate's cycles a frame exactly, on the default config and on random
// valid configs (docs/estimate.md, "Against the SystemC run", says where they may differ).
#include <catch2/catch.hpp>

#include <random>

#include "graph/builder.hpp"
#include "pipeline/pipeline_fixtures.hpp"
#include "systemc/fifo_sizing.hpp"
#include "systemc/pipeline_sim.hpp"
#include "timing/estimate.hpp"

using namespace hls4pc;
using testsupport::random_divisor;

namespace {

// The cycles between the completions of frames f and f+1 for f >= 1 of a `frames`-frame run
// at auto depths (the first interval starts from an empty pipeline: not steady state).
std::vector<std::uint64_t> steady_intervals(const graph::Graph& g, std::uint64_t frames) {
    systemc::SimOptions o;
    o.frames = frames;
    const auto r = systemc::simulate(g, systemc::resolve_depths(g), o);
    REQUIRE(r.completed);
    REQUIRE(r.frames.size() == frames);
    std::vector<std::uint64_t> out;
    for (std::size_t f = 2; f < r.frames.size(); ++f) out.push_back(r.frames[f].last_out - r.frames[f - 1].last_out);
    return out;
}

void check_equal_to_estimate(const std::vector<std::uint64_t>& intervals, std::uint64_t estimate) {
    REQUIRE(!intervals.empty());
    for (std::size_t i = 0; i < intervals.size(); ++i) {
        INFO("interval between frames " << i + 1 << " and " << i + 2);
        CHECK(intervals[i] == estimate);
    }
}

struct LayerShape {
    std::string name;
    int in, out;
};

// The MVAU layers of a model, written from the topology (spec section 9), not the builder.
std::vector<LayerShape> layer_shapes(const graph::ModelSpec& m) {
    std::vector<LayerShape> l{{"embed", 3, m.embedding}};
    int w = m.embedding;
    for (const auto& s : m.stages) {
        const int out = w * s.expansion, mid = (int)(out * m.res_expansion);
        l.push_back({s.name + ".transfer", 2 * w, out});
        for (int b = 0; b < s.pre_blocks; ++b) {
            l.push_back({s.name + ".pre" + std::to_string(b) + ".net1", out, mid});
            l.push_back({s.name + ".pre" + std::to_string(b) + ".net2", mid, out});
        }
        for (int b = 0; b < s.pos_blocks; ++b) {
            l.push_back({s.name + ".pos" + std::to_string(b) + ".net1", out, mid});
            l.push_back({s.name + ".pos" + std::to_string(b) + ".net2", mid, out});
        }
        w = out;
    }
    int in = w, fc = 1;
    for (int h : m.classifier) {
        l.push_back({"fc" + std::to_string(fc++), in, h});
        in = h;
    }
    l.push_back({"fc" + std::to_string(fc), in, m.classes});
    return l;
}

}  // namespace

TEST_CASE("estimate agrees with the SystemC run on the default config, ideal schedule", "[pipeline][estimate]") {
    auto hw = graph::load_hw_spec(graph::default_hw_path());
    hw.force_schedule(graph::ScheduleSource::Ideal, std::nullopt);
    const auto g = graph::build_graph(graph::load_model_spec(hw.model), hw);
    const auto e = timing::estimate(g);
    CHECK(e.cycles_per_frame == 556547);  // docs/hw-config.md: the first grouper's schedule
    CHECK(e.cycles_per_frame_ideal == e.cycles_per_frame);
    check_equal_to_estimate(steady_intervals(g, 4), e.cycles_per_frame);
}

TEST_CASE("estimate agrees with the SystemC run on the default config, as written by each tool",
          "[pipeline][estimate]") {
    for (auto tool : {graph::HlsTool::VivadoHls2019_2, graph::HlsTool::VitisHls2022_2}) {
        auto hw = graph::load_hw_spec(graph::default_hw_path());
        hw.force_schedule(graph::ScheduleSource::AsWritten, tool);
        const auto g = graph::build_graph(graph::load_model_spec(hw.model), hw);
        const auto e = timing::estimate(g);
        INFO(graph::tool_name(tool) << ": estimate " << e.cycles_per_frame << ", bottleneck " << e.bottleneck);
        CHECK(e.cycles_per_frame > e.cycles_per_frame_ideal);  // the library as written is slower
        CHECK(e.cycles_per_frame_ideal == 556547);
        check_equal_to_estimate(steady_intervals(g, 3), e.cycles_per_frame);
    }
}

TEST_CASE("estimate agrees with the SystemC run on random valid configs", "[pipeline][estimate]") {
    std::mt19937 rng(20261213);
    testsupport::ScratchDir dir("estimate-random");
    const std::string hw_file = testsupport::write_text(dir, "hw.yaml", testsupport::tiny_hw_yaml());
    auto pick = [&](std::initializer_list<int> v) {
        return *(v.begin() + std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng));
    };
    for (int trial = 0; trial < 24; ++trial) {
        graph::ModelSpec m;
        m.name = "random" + std::to_string(trial);
        m.points = pick({32, 64, 128});
        m.classes = pick({4, 10});
        m.embedding = pick({4, 8});
        m.knn_sort = pick({0, 1}) ? "selection" : "insertion";
        m.skip_connections = pick({0, 1});
        int points = m.points;
        const int stages = pick({1, 2, 3});
        for (int s = 0; s < stages && points >= 4; ++s) {
            graph::ModelStageSpec st;
            st.name = "s" + std::to_string(s + 1);
            st.groups = points / pick({2, 4});
            st.neighbours = std::min(st.groups, pick({2, 4, 8}));
            st.expansion = pick({1, 2});
            st.pre_blocks = pick({0, 1, 2});
            st.pos_blocks = pick({0, 1});
            m.stages.push_back(st);
            points = st.groups;
        }
        m.classifier = {pick({8, 16})};
        graph::HwSpec hw = graph::load_hw_spec(hw_file);
        hw.knn_pes = pick({1, 2, 4, 8});
        hw.layers.clear();
        for (const auto& l : layer_shapes(m)) {
            graph::LayerFolding f;
            f.pe = random_divisor(rng, l.out);
            f.simd = random_divisor(rng, l.in);
            if (pick({0, 0, 1})) f.relu_simd = random_divisor(rng, l.out);
            hw.layers[l.name] = f;
        }
        hw.latency["mvau"].depth = pick({1, 4, 12});
        hw.latency["maxpool"].ii = pick({0, 1});  // fold (the library) or 1
        hw.force_schedule(pick({0, 1}) ? graph::ScheduleSource::Ideal : graph::ScheduleSource::AsWritten,
                          pick({0, 1}) ? graph::HlsTool::VivadoHls2019_2 : graph::HlsTool::VitisHls2022_2);
        graph::BuildOptions b;
        b.seed = (std::uint64_t)trial;
        const auto g = graph::build_graph(m, hw, b);
        const auto e = timing::estimate(g);
        INFO("trial " << trial << " (" << graph::schedule_name(hw.schedule) << ", " << graph::tool_name(hw.hls_tool) << ", "
                      << g.stages.size() << " stages, bottleneck " << e.bottleneck << ", estimate "
                      << e.cycles_per_frame << ")");
        check_equal_to_estimate(steady_intervals(g, 4), e.cycles_per_frame);
    }
}
