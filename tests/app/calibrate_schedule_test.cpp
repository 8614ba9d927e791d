// Schedules from synthesis reports, end to end through the CLI (docs/calibrate.md,
// "Schedules from synthesis reports"): `estimate --write-csynth D` writes every stage's loops
// as a csynth.xml, `calibrate --csynth D --write-hw H` records them as `schedule: report`
// entries, and `estimate --hw H` plays them back to the same cycles, in both tools' layouts;
// a hand-made report and a cosim table set a stage's cycles; bad inputs are exit 2 naming
// the file and element or option, with no OUT written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using Catch::Contains;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

json read_json(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in);
    return json::parse(in);
}

const json& stage_of(const json& report, const std::string& name) {
    for (const auto& s : report.at("stages"))
        if (s.at("name") == name) return s;
    FAIL("no stage " << name << " in the estimate");
    return report;
}

// A Vivado HLS 2019.2-layout csynth.xml of one module with no loops.
std::string module_xml(const std::string& top, const std::string& best, const std::string& worst,
                       const std::string& interval) {
    std::ostringstream x;
    x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<profile>\n"
      << "<ReportVersion>\n<Version>2019.2</Version>\n</ReportVersion>\n"
      << "<UserAssignments>\n<unit>ns</unit>\n<Part>xc7z045-ffg900-2</Part>\n<TopModelName>" << top
      << "</TopModelName>\n<TargetClockPeriod>10.00</TargetClockPeriod>\n</UserAssignments>\n"
      << "<PerformanceEstimates>\n<PipelineType>none</PipelineType>\n"
      << "<SummaryOfTimingAnalysis>\n<unit>ns</unit>\n<EstimatedClockPeriod>8.510</EstimatedClockPeriod>\n"
      << "</SummaryOfTimingAnalysis>\n<SummaryOfOverallLatency>\n<unit>clock cycles</unit>\n"
      << "<Best-caseLatency>" << best << "</Best-caseLatency>\n<Average-caseLatency>undef</Average-caseLatency>\n"
      << "<Worst-caseLatency>" << worst << "</Worst-caseLatency>\n<Interval-min>" << interval
      << "</Interval-min>\n<Interval-max>" << interval << "</Interval-max>\n</SummaryOfOverallLatency>\n"
      << "</PerformanceEstimates>\n"
      << "<AreaEstimates>\n<Resources>\n<BRAM_18K>0</BRAM_18K>\n<DSP48E>0</DSP48E>\n<FF>100</FF>\n<LUT>200</LUT>\n"
      << "</Resources>\n</AreaEstimates>\n</profile>\n";
    return x.str();
}

// A Vivado HLS-layout cosim table with one Verilog run.
std::string cosim_rpt(const std::string& status, const std::string& lat_avg, const std::string& iv_avg) {
    const std::string rule = "+----------+----------+-----------------------------------------------+"
                             "-----------------------------------------------+\n";
    auto cell = [](const std::string& v) {
        std::string s(15 - std::min<std::size_t>(15, v.size()), ' ');
        return s + v + "|";
    };
    return "Report time       : Tue Mar 10 14:02:51 CET 2020.\nSolution          : solution1.\n"
           "Simulation tool   : xsim.\n\n" +
           rule +
           "|          |          |                    Latency                    |                    Interval  "
           "                 |\n"
           "+   RTL    +  Status  +-----------------------------------------------+------------------------------"
           "-----------------+\n"
           "|          |          |      min      |      avg      |      max      |      min      |      avg      "
           "|      max      |\n" +
           rule + "|      VHDL|        NA|" + cell("NA") + cell("NA") + cell("NA") + cell("NA") + cell("NA") + cell("NA") +
           "\n" + "|   Verilog|" + std::string(10 - status.size(), ' ') + status + "|" + cell(lat_avg) + cell(lat_avg) +
           cell(lat_avg) + cell(iv_avg) + cell(iv_avg) + cell(iv_avg) + "\n" + rule;
}

void round_trip(const std::string& tool_option) {
    testsupport::ScratchDir d("calib-sched-rt");
    const std::string D = d.file("reports"), H = d.file("hw/calibrated.yaml"), J0 = d.file("before.json"),
                      J1 = d.file("after.json");
    fs::create_directories(d.path / "hw");
    auto r = testsupport::run_cli("estimate " + tool_option + " --write-csynth " + D + " --report " + J0);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(fs::exists(fs::path(D) / "s1_group_csynth.xml"));
    CHECK(fs::exists(fs::path(D) / "csynth_manifest.json"));
    r = testsupport::run_cli("calibrate --csynth " + D + " --write-hw " + H);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("samples/s"));
    const std::string yaml = testsupport::slurp(H);
    CHECK_THAT(yaml, Contains("base: \""));
    CHECK_THAT(yaml, Contains("schedule: report"));
    CHECK_THAT(yaml, Contains("file: \"../reports/s1_group_csynth.xml\""));
    r = testsupport::run_cli("estimate --hw " + H + " --report " + J1);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);

    const json a = read_json(J0), b = read_json(J1);
    REQUIRE(a.at("stages").size() == b.at("stages").size());
    for (std::size_t i = 0; i < a["stages"].size(); ++i) {
        const auto &x = a["stages"][i], &y = b["stages"][i];
        INFO("stage " << x["name"]);
        CHECK(y["name"] == x["name"]);
        CHECK(y["schedule"] == "report");
        CHECK(y["cycles_per_frame"] == x["cycles_per_frame"]);
    }
    CHECK(b["throughput"]["cycles_per_frame"] == a["throughput"]["cycles_per_frame"]);
    CHECK(b["throughput"]["latency_cycles"] == a["throughput"]["latency_cycles"]);
    for (const char* name : {"s1.group", "s1.transfer", "fc1"}) {
        INFO("stage " << name);
        const auto &x = stage_of(a, name)["loops"], &y = stage_of(b, name)["loops"];
        REQUIRE(x.size() == y.size());
        REQUIRE(x.size() > 0);
        int from_report = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            INFO("loop " << x[i]["name"] << " (" << x[i]["hls_name"] << ")");
            CHECK(y[i]["name"] == x[i]["name"]);
            CHECK(y[i]["cycles"] == x[i]["cycles"]);
            CHECK(y[i]["pipelined"] == x[i]["pipelined"]);
            if (x[i]["pipelined"].get<bool>()) CHECK(y[i]["ii"] == x[i]["ii"]);
            from_report += y[i]["from_report"].get<bool>();
        }
        CHECK(from_report > 0);
    }
}

}  // namespace

TEST_CASE("calibrate schedules: estimate --write-csynth, calibrate --write-hw, estimate: the same cycles (Vivado HLS 2019.2)",
          "[app][calibrate][schedule]") {
    round_trip("");
}

TEST_CASE("calibrate schedules: the round trip in the Vitis HLS 2022.2 layout", "[app][calibrate][schedule]") {
    round_trip("--hls-tool vitis-hls-2022.2");
}

TEST_CASE("calibrate schedules: a hand-made report sets a stage's cycles, a cosim report over it",
          "[app][calibrate][schedule]") {
    testsupport::ScratchDir d("calib-sched-hand");
    write(d.path / "rep" / "s1_group_csynth.xml", module_xml("s1_group", "1000000", "1000000", "1000001"));
    const std::string H = d.file("h.yaml"), J = d.file("e.json");
    auto r = testsupport::run_cli("calibrate --csynth " + d.file("rep") + " --write-hw " + H);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    r = testsupport::run_cli("estimate --hw " + H + " --report " + J);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    json e = read_json(J);
    CHECK(stage_of(e, "s1.group")["cycles_per_frame"] == 1000001);
    CHECK(stage_of(e, "s1.group")["schedule"] == "report");
    CHECK(stage_of(e, "fc1")["schedule"] == "as-written");

    write(d.path / "s1_group_cosim.rpt", cosim_rpt("Pass", "1199999", "1200000"));
    r = testsupport::run_cli("calibrate --csynth " + d.file("rep") + " --cosim " + d.file("s1_group_cosim.rpt") +
                             " --write-hw " + H);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(testsupport::slurp(H), Contains("cosim: {file: \"s1_group_cosim.rpt\", latency: 1199999, interval: 1200000}"));
    r = testsupport::run_cli("estimate --hw " + H + " --report " + J);
    REQUIRE(r.exit_code == 0);
    e = read_json(J);
    CHECK(stage_of(e, "s1.group")["cycles_per_frame"] == 1200000);

    // --map names the stage of a module that is named otherwise; _top and case are ignored.
    fs::remove_all(d.path / "rep");
    write(d.path / "rep" / "grouper_csynth.xml", module_xml("my_grouper", "1000000", "1000000", "1000003"));
    write(d.path / "rep" / "fc_csynth.xml", module_xml("FC1_top", "5000000", "5000000", "5000000"));
    r = testsupport::run_cli("calibrate --csynth " + d.file("rep") + " --map my_grouper=s1.group --write-hw " + H);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    r = testsupport::run_cli("estimate --hw " + H + " --report " + J);
    REQUIRE(r.exit_code == 0);
    e = read_json(J);
    CHECK(stage_of(e, "s1.group")["cycles_per_frame"] == 1000003);
    CHECK(stage_of(e, "fc1")["cycles_per_frame"] == 5000000);
}

TEST_CASE("calibrate schedules: bad inputs are exit 2 naming the file and element, and write no OUT",
          "[app][calibrate][schedule]") {
    testsupport::ScratchDir d("calib-sched-bad");
    const std::string H = d.file("out.yaml");
    auto run = [&](const std::string& dir, const std::string& extra = "") {
        auto r = testsupport::run_cli("calibrate --csynth " + dir + " --write-hw " + H + " " + extra);
        CHECK(r.exit_code == 2);
        CHECK_FALSE(fs::exists(H));
        return r;
    };
    SECTION("missing directory") {
        const auto r = run(d.file("nope"));
        CHECK_THAT(r.err, Contains(d.file("nope")));
        CHECK_THAT(r.err, Contains("not a directory"));
    }
    SECTION("malformed XML") {
        write(d.path / "a" / "s1_group_csynth.xml", "<profile><UserAssignments>\n");
        const auto r = run(d.file("a"));
        CHECK_THAT(r.err, Contains("s1_group_csynth.xml"));
        CHECK_THAT(r.err, Contains("malformed XML"));
    }
    SECTION("a module that matches no stage") {
        write(d.path / "a" / "x_csynth.xml", module_xml("no_such_stage", "10", "10", "11"));
        const auto r = run(d.file("a"));
        CHECK_THAT(r.err, Contains("x_csynth.xml"));
        CHECK_THAT(r.err, Contains("TopModelName"));
        CHECK_THAT(r.err, Contains("no_such_stage"));
        CHECK_THAT(r.err, Contains("--map"));
        CHECK_THAT(r.err, Contains("s1.group"));
    }
    SECTION("two reports for one stage") {
        write(d.path / "a" / "one_csynth.xml", module_xml("s1_group", "10", "10", "11"));
        write(d.path / "a" / "two_csynth.xml", module_xml("S1_GROUP_top", "10", "10", "11"));
        const auto r = run(d.file("a"));
        CHECK_THAT(r.err, Contains("one_csynth.xml"));
        CHECK_THAT(r.err, Contains("two_csynth.xml"));
        CHECK_THAT(r.err, Contains("s1.group"));
    }
    SECTION("a negative latency") {
        write(d.path / "a" / "s1_group_csynth.xml", module_xml("s1_group", "10", "-5", "11"));
        const auto r = run(d.file("a"));
        CHECK_THAT(r.err, Contains("s1_group_csynth.xml"));
        CHECK_THAT(r.err, Contains("Worst-caseLatency"));
    }
    SECTION("an absurd latency") {
        write(d.path / "a" / "s1_group_csynth.xml", module_xml("s1_group", "10", "1e20", "11"));
        const auto r = run(d.file("a"));
        CHECK_THAT(r.err, Contains("s1_group_csynth.xml"));
        CHECK_THAT(r.err, Contains("Worst-caseLatency"));
    }
    SECTION("a failed cosim run") {
        write(d.path / "a" / "s1_group_csynth.xml", module_xml("s1_group", "10", "10", "11"));
        write(d.path / "s1_group_cosim.rpt", cosim_rpt("Fail", "NA", "NA"));
        const auto r = run(d.file("a"), "--cosim " + d.file("s1_group_cosim.rpt"));
        CHECK_THAT(r.err, Contains("s1_group_cosim.rpt"));
        CHECK_THAT(r.err, Contains("Fail"));
    }
    SECTION("--map naming an unknown stage") {
        write(d.path / "a" / "s1_group_csynth.xml", module_xml("s1_group", "10", "10", "11"));
        const auto r = run(d.file("a"), "--map s1_group=s9.nothing");
        CHECK_THAT(r.err, Contains("--map"));
        CHECK_THAT(r.err, Contains("s9.nothing"));
    }
}

TEST_CASE("calibrate schedules: estimate --write-csynth refuses a foreign non-empty directory",
          "[app][calibrate][schedule]") {
    testsupport::ScratchDir d("calib-sched-foreign");
    write(d.path / "mine" / "notes.txt", "keep me\n");
    auto r = testsupport::run_cli("estimate --write-csynth " + d.file("mine"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--write-csynth"));
    CHECK(fs::exists(d.path / "mine" / "notes.txt"));
    CHECK_FALSE(fs::exists(d.path / "mine" / "s1_group_csynth.xml"));
    // Its own output is replaced whole.
    r = testsupport::run_cli("estimate --write-csynth " + d.file("ours"));
    REQUIRE(r.exit_code == 0);
    r = testsupport::run_cli("estimate --write-csynth " + d.file("ours"));
    CHECK(r.exit_code == 0);
}
