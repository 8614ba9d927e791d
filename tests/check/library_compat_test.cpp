// Library compatibility (issue 16): which stages the published kernels build as written.
#include <catch2/catch.hpp>

#include "check/library_compat.hpp"
#include "graph/builder.hpp"
#include "io/weights_file.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using Catch::Contains;

namespace {
graph::Graph default_graph(graph::HwSpec hw) {
    graph::BuildOptions b;
    b.with_weights = false;
    return graph::build_graph(graph::load_model_spec(hw.model), hw, b);
}
const check::StageCompat& stage(const check::CompatReport& r, const std::string& name) {
    for (const auto& s : r.stages)
        if (s.stage == name) return s;
    FAIL("no stage " << name);
    throw;
}
}  // namespace

TEST_CASE("library compatibility of the default configuration", "[check][compat]") {
    const auto g = default_graph(graph::load_hw_spec(graph::default_hw_path()));
    const auto r = check::library_compatibility(g);
    REQUIRE(r.stages.size() == g.stages.size());
    // The default weights' formats (ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>) and the activations'
    // (ap_fixed<8,3,AP_RND_ZERO,AP_WRAP>) are the library's modes: the MVAUs build as written.
    const auto& t = stage(r, "s1.transfer");
    CHECK(t.function == "Conv1D_pointwise_mac");
    CHECK(t.level == check::Compat::Library);
    CHECK(stage(r, "fc1").function == "FCMac");
    // Glue: kinds without a kernel, the neighbour max as a MaxPool1D chain, the grouper's 8-bit
    // features through Embedding<D>'s ap_fixed<32,16>.
    CHECK(stage(r, "points.split").level == check::Compat::Glue);
    const auto& pool = stage(r, "s1.pool");
    CHECK(pool.level == check::Compat::Glue);
    CHECK_THAT(pool.reasons.front().what, Contains("chain of 4 MaxPool1D"));
    const auto& grp = stage(r, "s1.group");
    CHECK(grp.function == "grouper_urs");
    CHECK(grp.level == check::Compat::Glue);
    CHECK_THAT(grp.reasons.front().what, Contains("ap_fixed<32,16>"));
    CHECK(r.count(check::Compat::Inexpressible) == 0);
    // Words wider than the vendor headers' default AP_INT_MAX_W (1024) need it raised.
    bool wide = false;
    for (const auto& s : r.stages)
        for (const auto& rs : s.reasons) wide = wide || rs.what.find("AP_INT_MAX_W") != std::string::npos;
    CHECK(wide);
    CHECK(check::library_compatibility(g, 32768).count(check::Compat::Inexpressible) == 0);
}

TEST_CASE("library compatibility: each inexpressible feature is named with its stage", "[check][compat]") {
    auto hw = graph::load_hw_spec(graph::default_hw_path());
    hw.library = graph::LibraryMode::Any;  // the MVAU keeps the output modes it cannot ask for
    hw.layers["s1.transfer"].formats.output = fx::Format::parse("ap_fixed<8,3,AP_RND_CONV,AP_SAT>");
    hw.layers["s2.transfer"].formats.weight = fx::Format::parse("ap_fixed<8,-1,AP_RND_ZERO,AP_WRAP>");
    hw.layers["fc1"].formats.weight = fx::Format::parse("ap_ufixed<8,1,AP_RND_ZERO,AP_WRAP>");
    hw.lfsr.seed = 7;
    const auto r = check::library_compatibility(default_graph(hw));
    const auto& a = stage(r, "s1.transfer");
    CHECK(a.level == check::Compat::Inexpressible);
    CHECK_THAT(a.reasons.front().what, Contains("Output_t") && Contains("AP_RND_CONV"));
    CHECK_THAT(a.reasons.front().remedy, Contains("requant"));
    // Negative integer bits of stored weights: exported widened, exact.
    const auto& b = stage(r, "s2.transfer");
    CHECK(b.level == check::Compat::Glue);
    CHECK_THAT(b.reasons.front().what, Contains("negative integer bits"));
    CHECK_THAT(b.reasons.front().remedy, Contains("exported as the equal-valued ap_fixed<9,0> widening"));
    const auto& u = stage(r, "fc1");
    CHECK(u.level == check::Compat::Inexpressible);
    CHECK_THAT(u.reasons.front().what, Contains("weight format ap_ufixed<8,1") && Contains("unsigned"));
    bool seed = false;
    for (const auto& rs : stage(r, "s1.group").reasons) seed = seed || rs.what.find("seed 7") != std::string::npos;
    CHECK(seed);
    CHECK(stage(r, "s1.group").level == check::Compat::Inexpressible);
    CHECK(r.count(check::Compat::Inexpressible) == 6);  // s1.transfer, fc1, the four groupers
    // Strict mode refuses, naming every inexpressible stage, its format and what the library needs.
    try {
        check::require_expressible(r, "hw.yaml");
        FAIL("no refusal");
    } catch (const InputError& e) {
        const std::string m = e.what();
        CHECK_THAT(m, Contains("hw.yaml: library: strict: 6 stages") && Contains("stage 's1.transfer' (Conv1D_pointwise_mac)") &&
                          Contains("ap_fixed<8,3,AP_RND_CONV,AP_SAT>") && Contains("ap_fixed<W,I,AP_RND_ZERO,AP_WRAP>") &&
                          Contains("stage 'fc1' (FCMac)") && Contains("stage 's4.group'"));
        CHECK_THAT(m, !Contains("s2.transfer"));  // glue is no refusal
    }
}

TEST_CASE("library compatibility: the requant stage makes the MVAU output expressible", "[check][compat]") {
    auto hw = graph::load_hw_spec(graph::default_hw_path());
    hw.layers["s1.transfer"].formats.output = fx::Format::parse("ap_fixed<8,3,AP_RND_CONV,AP_SAT>");
    const auto g = default_graph(hw);  // library: requant, the default
    const auto r = check::library_compatibility(g);
    CHECK(stage(r, "s1.transfer").level == check::Compat::Library);
    const auto& q = stage(r, "s1.transfer.requant");
    CHECK(q.kind == "requant");
    CHECK(q.level == check::Compat::Glue);
    CHECK_THAT(q.reasons.front().what, Contains("ap_fixed<8,3,AP_RND_CONV,AP_SAT>"));
    CHECK(r.count(check::Compat::Inexpressible) == 0);
    CHECK_NOTHROW(check::require_expressible(r, "hw.yaml"));
}

TEST_CASE("library compatibility: the trained weights (RND_CONV/SAT everywhere, weights ap_fixed<8,-1>)", "[check][compat]") {
    const io::WeightsFile w = io::load_weights_file(std::string(HLS4PC_SOURCE_DIR) + "/data/modelnet40_real_pointmlp_lite_w8a8.h5");
    for (auto mode : {graph::LibraryMode::Requant, graph::LibraryMode::Any}) {
        auto hw = graph::load_hw_spec(graph::default_hw_path());
        hw.library = mode;
        graph::BuildOptions b;
        b.with_weights = false;
        b.weights_file = &w;
        const auto r = check::library_compatibility(graph::build_graph(graph::load_model_spec(hw.model), hw, b));
        std::size_t mvau_inexpressible = 0, widened = 0;
        for (const auto& s : r.stages) {
            if (s.kind != "mvau") continue;
            mvau_inexpressible += s.level == check::Compat::Inexpressible;
            for (const auto& rs : s.reasons) {
                widened += rs.remedy.find("widening") != std::string::npos;
                // The accumulators saturate but cannot overflow (512 products of 8 at most < 2^19).
                CHECK_THAT(rs.what, !Contains("acc format"));
            }
        }
        CHECK(widened > 0);
        if (mode == graph::LibraryMode::Requant) {
            CHECK(r.count(check::Compat::Inexpressible) == 0);
        } else {
            CHECK(mvau_inexpressible == 28);  // every output RND_CONV/SAT, simulated as given
            CHECK(r.count(check::Compat::Inexpressible) == 28);
        }
    }
}

TEST_CASE("library compatibility: insertion-sort kNN and a pool window that is no power of two", "[check][compat]") {
    const auto hw = graph::load_hw_spec(graph::default_hw_path());
    auto model = graph::load_model_spec(hw.model);
    model.knn_sort = "insertion";
    model.stages[0].neighbours = 12;
    graph::BuildOptions b;
    b.with_weights = false;
    const auto r = check::library_compatibility(graph::build_graph(model, hw, b));
    const auto& g = stage(r, "s1.group");
    CHECK(g.level == check::Compat::Inexpressible);
    CHECK_THAT(g.reasons.front().what, Contains("insertion-sort kNN"));
    const auto& p = stage(r, "s1.pool");
    CHECK(p.level == check::Compat::Inexpressible);
    CHECK_THAT(p.reasons.back().what, Contains("window 12: not a power of two"));
    CHECK(stage(r, "s2.pool").level == check::Compat::Glue);
}
