// `hls4pc-sim calibrate --utilization / --finn-json` end to end on the fixtures of
// tests/io/fixtures (Vivado 2019.2 / 2022.2 hierarchical tables of an exported design of the
// default graph's first stages, a FINN post_synth_resources.json with its sidecar): the rows
// are matched to the stages their instance names carry (or --map), the fit moves every
// fitted kind's model toward the measured figures — checked against the model evaluated
// here on the graph's own stages, not against printed numbers — and bad inputs are exit 2.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "export/hls_export.hpp"
#include "io/utilization_report.hpp"
#include "resources/calibrate.hpp"
#include "resources/resource_model_of.hpp"
#include "resources/resources.hpp"
#include "resources/stage_coefficients.hpp"
#include "session/measured_calibration.hpp"
#include "session/pipeline_setup.hpp"
#include "support/fixtures.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

const graph::Graph& default_graph() {
    static const graph::Graph g = session::build_pipeline(session::PipelineOptions{});
    return g;
}

// Per kind, the summed absolute LUT and FF error of `m` over the stages a report measured.
std::map<std::string, std::pair<double, double>> error_by_kind(const std::map<std::string, resources::Resources>& measured,
                                                               const resources::ResourceModel& m) {
    std::map<std::string, std::pair<double, double>> e;
    for (const auto& [stage, meas] : measured) {
        const auto& s = default_graph().stages.at((std::size_t)default_graph().stage_index(stage));
        const auto est = resources::resource_model_of(s.kind()).estimate(s, m);
        e[s.kind()].first += std::fabs(est.lut - meas.lut);
        e[s.kind()].second += std::fabs(est.ff - meas.ff);
    }
    return e;
}

}  // namespace

TEST_CASE("calibrate --utilization: instance names match stages, the fit moves toward the measurement",
          "[app][calibrate][utilization]") {
    testsupport::ScratchDir d("calibrate-util");
    const std::string rpt = testsupport::io_fixture("vivado_2019_2_utilization_hier.rpt");
    const std::string out = d.file("fitted.yaml");
    const auto r = testsupport::run_cli("calibrate --utilization " + rpt + " --out " + out);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);

    // What the report says, read here: each stage row by its exported function's instance.
    const auto rep = io::read_utilization_report(rpt);
    std::map<std::string, resources::Resources> measured;
    for (const auto& row : rep.rows) {
        const std::string ident = session::stage_ident_of_instance(row.instance);
        if (ident.empty()) continue;
        for (const auto& s : default_graph().stages)
            if (hls::c_identifier(s.name) == ident) {
                resources::Resources x;
                x.lut = row.total_luts;
                x.ff = row.ffs;
                x.bram18 = row.ramb18 + 2 * row.ramb36;
                measured[s.name] = x;
                CHECK_THAT(r.out, Contains(s.name + " <- " + row.path + "  (" + rpt + ":" + std::to_string(row.line) +
                                           ", instance name)"));
            }
    }
    REQUIRE(measured.size() == 11);
    CHECK_THAT(r.out, Contains(std::to_string(measured.size()) + " report(s) used"));
    // Sub-instances are part of their stage; FIFOs are recorded with the shape their module names.
    CHECK_THAT(r.out, !Contains("grp_knn_fu_130  ("));
    CHECK_THAT(r.out, Contains("s005_U") && Contains("64 x 21720") && Contains("model bram"));
    CHECK_THAT(r.out, Contains("start_for_stage_embed_relu_U0_U") && Contains("shape not named"));
    CHECK_THAT(r.out, Contains("design total (design_1_wrapper)"));

    // Per kind and resource: every fitted figure is no worse after than before.
    std::smatch m;
    std::string text = r.out;
    const std::regex kind_line(R"(\n  (mvau|relu|dwc|grouper|split) +([0-9]+)  +([0-9.]+)% -> ([0-9.]+)%(?: \[[0-9]+\])? +([0-9.]+)% -> ([0-9.]+)%)");
    int kinds = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), kind_line); it != std::sregex_iterator(); ++it) {
        ++kinds;
        INFO((*it)[1]);
        CHECK(std::stod((*it)[4]) <= std::stod((*it)[3]) + 1e-9);  // LUT
        CHECK(std::stod((*it)[6]) <= std::stod((*it)[5]) + 1e-9);  // FF
    }
    CHECK(kinds == 5);

    // The written model, evaluated here on the graph's stages: closer to the report per kind.
    const auto before = resources::load_resource_model(resources::default_resource_model_path());
    const auto after = resources::load_resource_model(out);
    const auto eb = error_by_kind(measured, before), ea = error_by_kind(measured, after);
    for (const auto& [kind, e] : eb) {
        INFO(kind << " LUT " << e.first << " -> " << ea.at(kind).first << ", FF " << e.second << " -> " << ea.at(kind).second);
        CHECK(ea.at(kind).first < e.first);
        CHECK(ea.at(kind).second < e.second);
    }
    // The report's FFs are above the model's for every MVAU: the fitted FF terms went up.
    CHECK(after.stage<resources::MvauCoeffs>("mvau").base_ff > before.stage<resources::MvauCoeffs>("mvau").base_ff);
}

TEST_CASE("calibrate: 2022.2 table, FINN JSON (sidecar kinds, --map) and csynth together", "[app][calibrate][utilization]") {
    testsupport::ScratchDir d("calibrate-finn");
    const std::string json = testsupport::io_fixture("finn_post_synth_resources.json");
    // One csynth report of a ReLU module, named by the naming convention.
    std::ofstream(d.file("relu_csynth.xml"))
        << "<?xml version=\"1.0\"?>\n<profile>\n<UserAssignments><Part>xc7z045-ffg900-2</Part>"
           "<TopModelName>relu_ch128_simd8</TopModelName></UserAssignments>\n<AreaEstimates><Resources>"
           "<BRAM_18K>0</BRAM_18K><DSP48E>0</DSP48E><FF>140</FF><LUT>97</LUT></Resources></AreaEstimates>\n</profile>\n";
    const auto r = testsupport::run_cli("calibrate --csynth " + d.path.string() + " --utilization " +
                                        testsupport::io_fixture("vivado_2022_2_utilization_hier.rpt") + " --finn-json " + json +
                                        " --map StreamingDataWidthConverter_hls_0=s2.transfer.dwc");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("s1.group <- top_wrapper/top_i/hls4pc_top_0/stage_s1_group_U0"));
    // FINN nodes: kinds from the sidecar, a stage from --map, a FIFO, one skipped.
    CHECK_THAT(r.out, Contains("MVAU_hls_0 (in_channels 64, out_channels 64, pe 4, simd 8) <- MVAU_hls_0  (" + json + ":"));
    CHECK_THAT(r.out, Contains("finn_post_synth_resources_params.yaml)"));
    CHECK_THAT(r.out, Contains("s2.transfer.dwc <- StreamingDataWidthConverter_hls_0") && Contains(", --map)"));
    CHECK_THAT(r.out, Contains("StreamingFIFO_rtl_0"));
    CHECK_THAT(r.out, Contains("skipped: " + json + ":") && Contains("LabelSelect_hls_0"));
    CHECK_THAT(r.err, Contains("LabelSelect_hls_0"));
    CHECK_THAT(r.out, Contains(json + ": design total ((top)) LUT 24718"));
    // FINN's JSON has SRLs but no LUTRAMs: no LUTRAM figure is compared for its modules.
    // 11 stages of the table, 4 FINN nodes, 1 csynth module; all ReLUs in one fit.
    CHECK_THAT(r.out, Contains("16 report(s) used, 1 skipped"));
    CHECK_THAT(r.out, Contains("relu_ch128_simd8") && Contains("relu lut: 5 reports"));
}

TEST_CASE("calibrate --utilization: --map overrides the instance name; bad inputs are exit 2",
          "[app][calibrate][utilization]") {
    testsupport::ScratchDir d("calibrate-util-map");
    const std::string rpt = testsupport::io_fixture("vivado_2019_2_utilization_hier.rpt");
    auto r = testsupport::run_cli("calibrate --utilization " + rpt + " --map stage_s1_transfer_relu_U0=s2.transfer.relu" +
                                  " --map no_such_instance=s2.pool");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("s2.transfer.relu <- design_1_wrapper/design_1_i/hls4pc_top_0/inst/stage_s1_transfer_relu_U0") &&
                          Contains(", --map)"));
    CHECK_THAT(r.out, !Contains("s1.transfer.relu <-"));
    CHECK_THAT(r.out, Contains("warning: --map no_such_instance=s2.pool: no instance or node has that name"));

    // The same design twice: one stage measured twice, both places named; no output.
    const std::string out = d.file("m.yaml");
    r = testsupport::run_cli("calibrate --utilization " + rpt + " --utilization " + rpt + " --out " + out);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("two measurements of stage 'points.split'") && Contains(rpt + ":42") &&
                          Contains("stage_points_split_U0"));
    CHECK_FALSE(fs::exists(out));
    // No source at all; a measured source with --write-hw; --cosim without it.
    r = testsupport::run_cli("calibrate --out " + out);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--csynth") && Contains("--utilization") && Contains("--finn-json"));
    r = testsupport::run_cli("calibrate --utilization " + rpt + " --write-hw " + d.file("hw.yaml"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--utilization") && Contains("--write-hw"));
    r = testsupport::run_cli("calibrate --utilization " + rpt + " --map s1_group");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--map 's1_group'") && Contains("MODULE=STAGE"));
    r = testsupport::run_cli("calibrate --utilization " + rpt + " --map stage_embed_U0=nope");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("no stage 'nope'"));
    // A FINN sidecar entry naming no stage / no kind.
    fs::copy_file(testsupport::io_fixture("finn_post_synth_resources.json"), d.path / "r.json");
    testsupport::write_json(d.file("r_params.yaml"), {{"MVAU_hls_0", "s9.transfer"}});
    r = testsupport::run_cli("calibrate --finn-json " + d.file("r.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(d.file("r_params.yaml")) && Contains("MVAU_hls_0") && Contains("no stage 's9.transfer'"));
    testsupport::write_json(d.file("r_params.yaml"), {{"MVAU_hls_0", {{"kind", "mvau"}, {"in_channels", 64}}}});
    r = testsupport::run_cli("calibrate --finn-json " + d.file("r.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(d.file("r_params.yaml")) && Contains("out_channels"));
}

TEST_CASE("calibrate: instance-name rule and FINN sidecar name", "[session][calibrate][utilization]") {
    CHECK(session::stage_ident_of_instance("stage_s1_group_U0") == "s1_group");
    CHECK(session::stage_ident_of_instance("grp_stage_s1_pre0_net1_fu_120") == "s1_pre0_net1");
    CHECK(session::stage_ident_of_instance("stage_embed") == "embed");
    CHECK(session::stage_ident_of_instance("start_for_stage_embed_relu_U0_U") == "");
    CHECK(session::stage_ident_of_instance("s000_U") == "");
    CHECK(session::finn_sidecar_of("/a/b/post_synth_resources.json") == "/a/b/post_synth_resources_params.yaml");
}
