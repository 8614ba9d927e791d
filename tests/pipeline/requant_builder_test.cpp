// The builder's requant stages (issue 16, docs/library-compat.md): where the library's MVAU
// cannot convert into a layer's output modes it emits the accumulator and a `<layer>.requant`
// stage converts; the bits after it are those the MVAU alone produced under `library: any`.
#include <catch2/catch.hpp>

#include <map>

#include "accuracy/evaluation.hpp"
#include "functional/functional_run.hpp"
#include "graph/builder.hpp"
#include "io/dataset.hpp"
#include "io/weights_file.hpp"

using namespace hls4pc;

namespace {

const std::string kModelNetWeights = std::string(HLS4PC_SOURCE_DIR) + "/data/modelnet40_real_pointmlp_lite_w8a8.h5";

graph::Graph build(graph::LibraryMode mode, const io::WeightsFile& w, bool with_weights) {
    graph::HwSpec hw = graph::load_hw_spec(graph::default_hw_path());
    hw.library = mode;
    graph::BuildOptions b;
    b.weights_file = &w;
    b.with_weights = with_weights;
    return graph::build_graph(graph::load_model_spec(hw.model), hw, b);
}

std::size_t count_kind(const graph::Graph& g, const std::string& kind) {
    std::size_t n = 0;
    for (const auto& s : g.stages) n += s.kind() == kind;
    return n;
}

}  // namespace

TEST_CASE("requant: the trained weights' RND_CONV/SAT outputs get a requant stage after every MVAU", "[pipeline][requant]") {
    const io::WeightsFile w = io::load_weights_file(kModelNetWeights);
    const graph::Graph any = build(graph::LibraryMode::Any, w, false);
    const graph::Graph rq = build(graph::LibraryMode::Requant, w, false);
    const graph::Graph strict = build(graph::LibraryMode::Strict, w, false);
    const std::size_t mvaus = count_kind(any, "mvau");
    REQUIRE(mvaus == 28);
    CHECK(count_kind(any, "requant") == 0);
    CHECK(count_kind(strict, "requant") == 0);  // strict inserts none (session refuses, check/library_compat)
    CHECK(count_kind(rq, "requant") == mvaus);
    CHECK(rq.stages.size() == any.stages.size() + mvaus);
    CHECK(rq.library == graph::LibraryMode::Requant);
    for (std::size_t i = 0; i < rq.stages.size(); ++i) {
        const auto& s = rq.stages[i];
        if (s.kind() != "mvau") continue;
        INFO(s.name);
        const auto& m = std::get<kernels::MvauConfig>(s.config);
        // Q_Out is the identity: the accumulator's W and I, typed as the library types it.
        CHECK(m.output.width == m.acc.width);
        CHECK(m.output.int_bits == m.acc.int_bits);
        CHECK(m.output.quant == fx::Quant::RND_ZERO);
        CHECK(m.output.overflow == fx::Overflow::WRAP);
        const int r = rq.layer_output_stage((int)i);
        REQUIRE(r != (int)i);
        const auto& q = rq.stages[r];
        CHECK(q.name == s.layer + ".requant");
        CHECK(q.layer == s.layer);
        const auto& c = std::get<kernels::RequantConfig>(q.config);
        CHECK(c.simd == m.pe);
        CHECK(c.channels == m.out_channels);
        CHECK(c.input == m.output);
        // The wanted format: the weights file's output format, as `any` gives its MVAU.
        const auto& a = std::get<kernels::MvauConfig>(any.stages[any.stage_index(s.name)].config);
        CHECK(c.output == a.output);
        CHECK(c.output.quant == fx::Quant::RND_CONV);
        CHECK(rq.channels[q.outputs[0]].lanes == m.pe);
    }
}

TEST_CASE("requant: the default hw config with seeded weights needs none (RND_ZERO/WRAP throughout)", "[pipeline][requant]") {
    const graph::HwSpec hw = graph::load_hw_spec(graph::default_hw_path());
    CHECK(hw.library == graph::LibraryMode::Requant);
    graph::BuildOptions b;
    b.with_weights = false;
    const graph::Graph g = graph::build_graph(graph::load_model_spec(hw.model), hw, b);
    CHECK(count_kind(g, "requant") == 0);
}

TEST_CASE("requant: a functional run gives the same labels, scores and streams with and without requant", "[pipeline][requant]") {
    const io::WeightsFile w = io::load_weights_file(kModelNetWeights);
    const graph::Graph any = build(graph::LibraryMode::Any, w, true);
    const graph::Graph rq = build(graph::LibraryMode::Requant, w, true);
    io::DatasetOptions d;
    d.points = any.points;
    d.limit = 6;
    const io::Dataset data = io::load_dataset(std::string(HLS4PC_SOURCE_DIR) + "/data/procedural40", d);
    const auto clouds = accuracy::quantize_clouds(data.clouds, any.point_format, nullptr);
    // Each stream of `any` by its producer and port; in `rq` an MVAU's output is its requant's.
    auto producer_in_rq = [&](const graph::Channel& c) {
        if (c.producer < 0) return std::string("input");
        const auto& s = any.stages[c.producer];
        return s.kind() == "mvau" ? s.name + ".requant" : s.name;
    };
    functional::FunctionalPipeline pa(any), pr(rq);
    std::size_t compared = 0;
    for (std::size_t f = 0; f < clouds.size(); ++f) {
        std::vector<kernels::Frame> sa, sr;
        const auto ra = pa.run_frame(clouds[f], &sa);
        const auto rr = pr.run_frame(clouds[f], &sr);
        CHECK(ra.predicted == rr.predicted);
        CHECK(ra.scores == rr.scores);
        std::map<std::string, int> rq_channel;  // "<producer>:<port>" -> channel id
        for (std::size_t c = 0; c < rq.channels.size(); ++c) {
            const auto& ch = rq.channels[c];
            rq_channel[(ch.producer < 0 ? std::string("input") : rq.stages[ch.producer].name) + ":" +
                       std::to_string(ch.producer_port)] = (int)c;
        }
        for (std::size_t c = 0; c < any.channels.size(); ++c) {
            const auto& ch = any.channels[c];
            const std::string key = producer_in_rq(ch) + ":" + std::to_string(ch.producer_port);
            INFO("frame " << f << ", stream of " << key);
            REQUIRE(rq_channel.count(key) == 1);
            const auto& other = rq.channels[rq_channel[key]];
            CHECK(other.format == ch.format);
            CHECK(other.lanes == ch.lanes);
            CHECK(sr[rq_channel[key]] == sa[c]);
            ++compared;
        }
    }
    CHECK(compared == clouds.size() * any.channels.size());
}
