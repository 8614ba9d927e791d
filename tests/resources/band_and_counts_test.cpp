// The uncertainty band, the band-aware `fits` verdicts and the whole counts of the reports.
#include <catch2/catch.hpp>

#include <fstream>

#include "graph/graph.hpp"
#include "graph/hw_spec.hpp"
#include "report/resources_report.hpp"
#include "resources/resource_estimate.hpp"
#include "resource_fixtures.hpp"
#include "support/scratch.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using namespace hls4pc::resources;

namespace {

// One ReLU of 64 lanes x 8 bits on a device sized around it, no FIFO.
graph::Graph one_relu() {
    graph::Graph g;
    graph::StageNode n;
    n.name = "relu";
    kernels::ReluConfig c;
    c.channels = 64;
    c.simd = 64;
    n.config = c;
    g.stages.push_back(n);
    return g;
}

}  // namespace

TEST_CASE("resources: the band scales the total, and fits is judged at both of its ends", "[resources][band]") {
    ResourceModel m = testsupport::round_model();
    m.shell = Resources{};
    m.band.lut_low = 0.5;
    m.band.lut_high = 2.0;
    m.band.ff_low = 1.0;
    m.band.ff_high = 1.5;
    const graph::Graph g = one_relu();
    // relu: LUT 10 + 64 x 8 = 522, FF 20 + 512 = 532 (round model: base 10/20, 1 a bit).
    Device d;
    d.name = "test";
    d.lut = 1000;
    d.ff = 1000;
    d.bram18 = 10;
    d.lutram = 100;
    d.dsp = 10;
    ResourceEstimate e = estimate_resources(g, {}, m, d);
    REQUIRE(e.total.lut == Approx(522));
    CHECK(e.total_low.lut == Approx(261));
    CHECK(e.total_high.lut == Approx(1044));
    CHECK(e.total_high.ff == Approx(798));
    CHECK(e.utilisation_high.lut == Approx(1.044));
    // The estimate fits (52%), the band's high end does not (104%): maybe. Within 80%: maybe too.
    CHECK(!e.over);
    CHECK(e.fits == "maybe");
    CHECK(e.fits_safe == "maybe");
    // A device twice as big: the high end fits at 100% (52%) and within 80%.
    d.lut = 2000;
    e = estimate_resources(g, {}, m, d);
    CHECK(e.fits == "yes");
    CHECK(e.fits_safe == "yes");
    // A device where even the low end (261) is over: no.
    d.lut = 200;
    e = estimate_resources(g, {}, m, d);
    CHECK(e.fits == "no");
    CHECK(e.fits_safe == "no");
}

TEST_CASE("resources: reports carry whole counts: LUT/FF rounded, BRAM in whole RAMB18 and RAMB36", "[resources][band]") {
    Resources r;
    r.lut = 305426.00000000006;
    r.ff = 104711.6;
    r.bram18 = 1145;  // an odd count: 573 RAMB36 tiles
    r.lutram = 0.4;
    r.dsp = 2;
    const auto j = report::counts_json(r);
    CHECK(j["lut"].is_number_integer());
    CHECK(j["lut"].get<long long>() == 305426);
    CHECK(j["ff"].get<long long>() == 104712);
    CHECK(j["bram18"].get<long long>() == 1145);
    CHECK(j["bram36"].get<long long>() == 573);
    CHECK(j["lutram"].get<long long>() == 0);
    // A band's fractional BRAM rounds up to whole blocks.
    r.bram18 = 1030.5;
    CHECK(report::counts_json(r)["bram18"].get<long long>() == 1031);
    CHECK(count_text(305426.00000000006) == "305,426");
    CHECK(count_text(999) == "999");
    CHECK(count_text(1000) == "1,000");
    CHECK(count_text(1030.2, true) == "1,031");
    // Fractions stay fractions.
    Resources u;
    u.lut = 0.25;
    u.bram18 = 0.5;
    const auto f = report::fractions_json(u);
    CHECK(f["lut"].get<double>() == Approx(0.25));
    CHECK(f["bram36"].get<double>() == Approx(0.5));
}

TEST_CASE("hw config: published BRAM names its unit", "[resources][band]") {
    testsupport::ScratchDir dir("published-bram");
    const std::string base = "base: " + std::string(HLS4PC_SOURCE_DIR) + "/hw_config/zc706_pointmlp_lite.yaml\n";
    const std::string path = dir.file("bram.yaml"), ok = dir.file("bram36.yaml");
    std::ofstream(path) << base << "published: {bram: 401}\n";
    std::ofstream(ok) << base << "published: {bram36: 401}\n";
    try {
        graph::load_hw_spec(path);
        FAIL("a bare `bram` was accepted");
    } catch (const InputError& e) {
        const std::string msg = e.what();
        CHECK(msg.find("published.bram") != std::string::npos);
        CHECK(msg.find("bram18 or bram36") != std::string::npos);
    }
    CHECK(graph::load_hw_spec(ok).published.at("bram36") == 401);
}
