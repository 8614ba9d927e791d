// Library compatibility (issue 16): which stages the published kernels build as written.
#include <catch2/catch.hpp>

#include "check/library_compat.hpp"
#include "graph/builder.hpp"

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
    hw.layers["s1.transfer"].formats.output = fx::Format::parse("ap_fixed<8,3,AP_RND_CONV,AP_SAT>");
    hw.layers["s2.transfer"].formats.weight = fx::Format::parse("ap_fixed<8,-1,AP_RND_ZERO,AP_WRAP>");
    hw.lfsr.seed = 7;
    const auto r = check::library_compatibility(default_graph(hw));
    const auto& a = stage(r, "s1.transfer");
    CHECK(a.level == check::Compat::Inexpressible);
    CHECK_THAT(a.reasons.front().what, Contains("Output_t") && Contains("AP_RND_CONV"));
    CHECK_THAT(a.reasons.front().remedy, Contains("requant"));
    const auto& b = stage(r, "s2.transfer");
    CHECK(b.level == check::Compat::Inexpressible);
    CHECK_THAT(b.reasons.front().what, Contains("negative integer bits"));
    CHECK_THAT(b.reasons.front().remedy, Contains("ap_fixed<9,0>"));
    bool seed = false;
    for (const auto& rs : stage(r, "s1.group").reasons) seed = seed || rs.what.find("seed 7") != std::string::npos;
    CHECK(seed);
    CHECK(stage(r, "s1.group").level == check::Compat::Inexpressible);
}
