// The graph builder: the default config builds as the paper's topology, and every
// impossible config is refused with a message naming the layer (or field) and the values.
#include <catch2/catch.hpp>

#include "graph/builder.hpp"
#include "pipeline/pipeline_fixtures.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using testsupport::ScratchDir;

namespace {

std::string build_error(const std::string& model, const std::string& hw) {
    ScratchDir dir("builder");
    try {
        testsupport::build_from_yaml(dir, model, hw);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("default config builds PointMLP-Lite with the paper's MAC count", "[pipeline][builder]") {
    const auto hw = graph::load_hw_spec(graph::default_hw_path());
    const auto model = graph::load_model_spec(hw.model);
    const graph::Graph g = graph::build_graph(model, hw);
    // Spec section 9: 648.34 M MACs a frame; every MVAU's share adds up to it.
    CHECK(g.macs_per_frame() == Approx(648.34e6).epsilon(1e-4));
    CHECK(model.macs_per_frame() == g.macs_per_frame());
    int mvaus = 0, groupers = 0;
    for (const auto& s : g.stages) {
        mvaus += s.kind() == "mvau";
        groupers += s.kind() == "grouper";
    }
    // embed + per stage (transfer + 2 per block) + 3 FC: 1 + (5 + 5 + 9 + 5) + 3
    CHECK(mvaus == 28);
    CHECK(groupers == 4);
    // Every channel joins a producer port to a consumer port, and lanes divide the channels.
    for (const auto& c : g.channels) {
        CHECK(c.values_per_token % c.lanes == 0);
        CHECK(c.words_per_token * c.lanes == c.values_per_token);
    }
    // The last grouper's new-xyz output is discarded, nothing else.
    int discarded = 0;
    for (const auto& s : g.stages)
        for (int o : s.outputs) discarded += o == graph::kNoChannel;
    CHECK(discarded == 1);
}

TEST_CASE("a data-width converter goes where PE and the next SIMD differ", "[pipeline][builder]") {
    ScratchDir dir("builder-dwc");
    const auto g = testsupport::build_from_yaml(
        dir, testsupport::tiny_model_yaml(),
        testsupport::tiny_hw_yaml(
                 "  s1.transfer: {pe: 4, simd: 2}\n  s1.pre0.net1: {pe: 2, simd: 8}\n  s1.pre0.net2: {pe: 2, simd: 2}\n"));
    const int dwc = g.stage_index("s1.pre0.net1.dwc");
    REQUIRE(dwc >= 0);
    const auto& cfg = std::get<kernels::DwcConfig>(g.stages[dwc].config);
    CHECK(cfg.in_lanes == 4);  // s1.transfer.relu keeps s1.transfer's PE lanes
    CHECK(cfg.out_lanes == 8);
    CHECK(g.stage_index("s1.pre0.net2.dwc") < 0);  // PE 2 -> SIMD 2: none needed
}

TEST_CASE("skip connections add a split and an add to every block", "[pipeline][builder]") {
    ScratchDir dir("builder-skip");
    const auto g = testsupport::build_from_yaml(dir, testsupport::tiny_model_yaml(true), testsupport::tiny_hw_yaml());
    CHECK(g.stage_index("s1.pre0.split") >= 0);
    CHECK(g.stage_index("s1.pre0.add") >= 0);
    CHECK(g.stage_index("s1.pos0.add") >= 0);
    CHECK(g.stage_index("s2.pre0.add") >= 0);
    const auto plain = testsupport::build_from_yaml(dir, testsupport::tiny_model_yaml(false), testsupport::tiny_hw_yaml());
    CHECK(plain.stage_index("s1.pre0.add") < 0);
}

TEST_CASE("builder errors name the layer and the values", "[pipeline][builder]") {
    const std::string model = testsupport::tiny_model_yaml();
    using Catch::Matchers::Contains;
    // PE must divide C_out (s1.transfer: 16 -> 16 channels).
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("  s1.transfer: {pe: 3, simd: 2}\n")),
               Contains("hw.yaml: field 'layers.s1.transfer.pe': got '3', expected a divisor of the 16 output "
                        "channels of layer 's1.transfer': 1, 2, 4, 8, 16"));
    // SIMD must divide C_in (s1.transfer reads 2 x 8 = 16 channels).
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("  s1.transfer: {pe: 2, simd: 5}\n")),
               Contains("field 'layers.s1.transfer.simd': got '5'") && Contains("16 input channels") &&
                   Contains(": 1, 2, 4, 8, 16"));
    // A folding for a layer the model does not have (a typo) is not silently ignored.
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("  s1.transfr: {pe: 2, simd: 2}\n")),
               Contains("layers.s1.transfr") && Contains("no layer of that name") &&
                   Contains("did you mean 'layers.s1.transfer'?"));
    // A layer input format that is not the stream's format cannot hold the data as sent.
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml(
                                      "  s1.transfer: {pe: 2, simd: 2, formats: {input: \"ap_fixed<8,5>\"}}\n")),
               Contains("s1.transfer") && Contains("ap_fixed<8,5>") && Contains("differs"));
    // An accumulator narrower than the products.
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml(
                                      "  embed: {pe: 2, simd: 3, formats: {acc: \"ap_fixed<12,4>\"}}\n")),
               Contains("embed") && Contains("ap_fixed<12,4>") && Contains("narrower"));
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("", "formats: {acc_width: 8}\n")),
               Contains("formats.acc_width") && Contains("'8'"));
    // Labels that cannot hold the class index.
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("", "formats: {label_bits: 3}\n")),
               Contains("label_bits") && Contains("10 classes"));
    // Unknown FIFO and latency entries.
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("", "fifo: {depths: {nowhere->embed: 4}}\n")),
               Contains("fifo.depths.nowhere->embed") && Contains("no channel"));
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("", "latency: {mvua: {ii: 2}}\n")),
               Contains("latency.mvua"));
    // The paper preset's facts against another model.
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("", "expect_model: {points: 512}\n")),
               Contains("expect_model.points") && Contains("512") && Contains("64"));
    // Misspelt fields and bad values in the YAML itself.
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("", "clok_mhz: 100\n")),
               Contains("clok_mhz") && Contains("unknown field"));
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("  s1.transfer: {pe: two}\n")),
               Contains("layers.s1.transfer.pe") && Contains("'two'"));
    CHECK_THAT(build_error(model, testsupport::tiny_hw_yaml("", "formats: {weight: \"ap_fixd<8,1>\"}\n")),
               Contains("formats.weight") && Contains("ap_fixd"));
    CHECK_THAT(build_error("name: x\npoints: [\n", testsupport::tiny_hw_yaml()), Contains("model.yaml") && Contains("not valid YAML"));
    // Model errors: more groups than points, the Elite normalisation.
    std::string bad = model;
    bad.replace(bad.find("groups: 16"), 10, "groups: 99");
    CHECK_THAT(build_error(bad, testsupport::tiny_hw_yaml()), Contains("stages[0].groups") && Contains("'99'"));
    CHECK_THAT(build_error(model + "normalization: anchor\n", testsupport::tiny_hw_yaml()),
               Contains("normalization") && Contains("anchor"));
}

TEST_CASE("the Elite model file is refused by the pipeline for its normalisation", "[pipeline][builder]") {
    const auto hw = graph::load_hw_spec(graph::default_hw_path());
    const auto elite = graph::load_model_spec(testsupport::source_path("models/pointmlp_elite.yaml"));
    CHECK(elite.points == 1024);
    CHECK(elite.sampling == "fps");
    try {
        graph::build_graph(elite, hw);
        FAIL("built");
    } catch (const InputError& e) {
        CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("normalization"));
    }
}

TEST_CASE("seeded random weights are deterministic and in the weight format", "[pipeline][builder]") {
    const auto hw = graph::load_hw_spec(graph::default_hw_path());
    const auto model = graph::load_model_spec(hw.model);
    graph::BuildOptions a, b, c;
    a.seed = b.seed = 5;
    c.seed = 6;
    const auto ga = graph::build_graph(model, hw, a), gb = graph::build_graph(model, hw, b),
               gc = graph::build_graph(model, hw, c);
    const int i = ga.stage_index("s2.transfer");
    REQUIRE(i >= 0);
    CHECK(ga.stages[i].weights->weight_mem == gb.stages[i].weights->weight_mem);
    CHECK(ga.stages[i].weights->weight_mem != gc.stages[i].weights->weight_mem);
    const auto& cfg = std::get<kernels::MvauConfig>(ga.stages[i].config);
    std::int64_t lo = 0, hi = 0;
    for (auto w : ga.stages[i].weights->weight_mem) lo = std::min(lo, w), hi = std::max(hi, w);
    CHECK(lo >= -(1LL << (cfg.weight.width - 1)));
    CHECK(hi < (1LL << (cfg.weight.width - 1)));
    CHECK(hi > 0);  // not all zero
    CHECK(ga.weights_source.find("seed 5") != std::string::npos);
}
