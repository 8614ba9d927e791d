// Vivado HLS / Vitis HLS reports (io/hls_report.hpp): hand-written fixtures in the tools'
// real layouts (tests/io/fixtures/; the layouts' sources are named in hls_report.cpp) read
// field by field, the writer's files read back equal, and every bad report an InputError
// naming the file, the line and the element.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

#include "io/hls_report.hpp"
#include "support/fixtures.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using Catch::Matchers::Contains;
using testsupport::ScratchDir;
namespace fs = std::filesystem;

namespace {

using R = io::CycleRange;
const R undef{};
R one(std::uint64_t v) { return R{v, v}; }
R span(std::uint64_t a, std::uint64_t b) { return R{a, b}; }

std::string write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

std::string csynth_error(const std::string& path) {
    try {
        io::read_csynth_modules(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

void check_loop(const io::HlsLoopReport& a, const io::HlsLoopReport& b) {
    INFO("loop " << a.name << " / " << b.name);
    CHECK(a.name == b.name);
    CHECK(a.trip_count == b.trip_count);
    CHECK(a.latency == b.latency);
    CHECK(a.iteration_latency == b.iteration_latency);
    CHECK(a.iteration_latency_range == b.iteration_latency_range);
    CHECK(a.pipeline_ii == b.pipeline_ii);
    CHECK(a.pipeline_depth == b.pipeline_depth);
    REQUIRE(a.loops.size() == b.loops.size());
    for (std::size_t i = 0; i < a.loops.size(); ++i) check_loop(a.loops[i], b.loops[i]);
}

// Every field but `file` and the loops' lines (where the writer put them).
void check_module(const io::HlsModuleReport& a, const io::HlsModuleReport& b) {
    INFO("module " << a.module << " / " << b.module);
    CHECK(a.tool == b.tool);
    CHECK(a.version == b.version);
    CHECK(a.module == b.module);
    CHECK(a.part == b.part);
    CHECK(a.target_clock_ns == b.target_clock_ns);
    CHECK(a.estimated_clock_ns == b.estimated_clock_ns);
    CHECK(a.latency == b.latency);
    CHECK(a.interval == b.interval);
    CHECK(a.lut == b.lut);
    CHECK(a.ff == b.ff);
    CHECK(a.bram18 == b.bram18);
    CHECK(a.dsp == b.dsp);
    REQUIRE(a.loops.size() == b.loops.size());
    for (std::size_t i = 0; i < a.loops.size(); ++i) check_loop(a.loops[i], b.loops[i]);
}

io::HlsLoopReport loop(const std::string& name, R trip, R latency) {
    io::HlsLoopReport l;
    l.name = name;
    l.trip_count = trip;
    l.latency = latency;
    return l;
}

// A module with three levels of loops, ranges, unknowns, pipelined and not, and a fractional
// clock the tools' two decimals would not give back.
io::HlsModuleReport model_module(const std::string& version) {
    io::HlsModuleReport m;
    m.version = version;
    m.module = "mvau_ch64_pe4_simd8";
    m.part = "xc7z020-clg400-1";
    m.target_clock_ns = 3.125;
    m.estimated_clock_ns = 2.841;
    m.latency = span(100, 4200);
    m.interval = R{101, std::nullopt};
    m.lut = 1834;
    m.ff = 2210.5;
    m.bram18 = 3;
    m.dsp = 16;
    auto outer = loop("frame_loop", one(16), span(160, 4096));
    outer.iteration_latency = 256;
    outer.iteration_latency_range = span(10, 256);
    auto mid = loop("Loop 1.1", span(1, 32), span(9, 252));
    mid.iteration_latency = 8;
    auto inner = loop("fold_sf_fold_nf", one(8), one(10));
    inner.pipeline_ii = 1;
    inner.pipeline_depth = 3;
    mid.loops.push_back(inner);
    outer.loops.push_back(mid);
    m.loops.push_back(outer);
    auto unknown = loop("Loop 2", undef, undef);
    unknown.pipeline_ii = 2;  // pipelined, depth unknown
    m.loops.push_back(unknown);
    m.loops.push_back(loop("drain", one(4), one(4)));  // unpipelined, iteration latency undef
    return m;
}

}  // namespace

TEST_CASE("hls report: a Vivado HLS 2019.2 csynth.xml, every field", "[io][hls_report]") {
    const std::string path = testsupport::io_fixture("vivado_2019_2_csynth.xml");
    const auto mods = io::read_csynth_modules(path);
    REQUIRE(mods.size() == 1);
    const auto& m = mods[0];
    CHECK(m.file == path);
    CHECK(m.tool == "Vivado HLS");
    CHECK(m.version == "2019.2");
    CHECK(m.module == "knn_group_top");
    CHECK(m.part == "xc7z045-ffg900-2");
    CHECK(m.target_clock_ns == 5.0);
    CHECK(m.estimated_clock_ns == 4.371);
    CHECK(m.latency == R{1043, std::nullopt});  // Worst-caseLatency undef
    CHECK_FALSE(m.latency.known());
    CHECK(m.interval == R{1044, std::nullopt});
    CHECK(m.lut == 7248);
    CHECK(m.ff == 5310);
    CHECK(m.bram18 == 12);
    CHECK(m.dsp == 40);  // DSP48E
    REQUIRE(m.loops.size() == 3);

    const auto& frame = m.loops[0];
    CHECK(frame.name == "frame_loop");
    CHECK(frame.line == 34);
    CHECK(frame.trip_count == one(16));
    CHECK(frame.latency == undef);
    CHECK_FALSE(frame.iteration_latency);
    CHECK_FALSE(frame.pipelined());
    REQUIRE(frame.loops.size() == 1);
    const auto& query = frame.loops[0];
    CHECK(query.name == "query_loop");
    CHECK(query.line == 38);
    CHECK(query.trip_count == span(1, 512));
    CHECK(query.latency == span(70, 35840));
    CHECK(query.iteration_latency == 70u);
    CHECK(query.iteration_latency_range == undef);  // one number, no range
    CHECK_FALSE(query.pipelined());
    REQUIRE(query.loops.size() == 1);
    const auto& flat = query.loops[0];  // three levels deep, and flattened
    CHECK(flat.name == "neighbour_loop_channel_loop");
    CHECK(flat.line == 52);
    CHECK(flat.trip_count == one(64));
    CHECK(flat.latency == one(66));
    CHECK(flat.pipelined());
    CHECK(flat.pipeline_ii == 1u);
    CHECK(flat.pipeline_depth == 3u);
    CHECK_FALSE(flat.iteration_latency);
    CHECK(flat.loops.empty());

    const auto& loop2 = m.loops[1];  // <Loop2>: the report's "Loop 2"
    CHECK(loop2.name == "Loop 2");
    CHECK(loop2.line == 60);
    CHECK(loop2.trip_count == one(1024));
    CHECK(loop2.latency == one(1025));
    CHECK(loop2.pipeline_ii == 1u);
    CHECK(loop2.pipeline_depth == 2u);
    CHECK(loop2.loops.empty());

    const auto& loop3 = m.loops[2];
    CHECK(loop3.name == "Loop 3");
    CHECK(loop3.line == 66);
    CHECK(loop3.trip_count == one(8));
    CHECK(loop3.latency == span(16, 2056));
    CHECK(loop3.iteration_latency == 257u);  // the worst case of "2 ~ 257"
    CHECK(loop3.iteration_latency_range == span(2, 257));
    CHECK_FALSE(loop3.pipelined());
    REQUIRE(loop3.loops.size() == 1);
    CHECK(loop3.loops[0].name == "Loop 3.1");
    CHECK(loop3.loops[0].line == 80);
    CHECK(loop3.loops[0].trip_count == span(0, 255));
    CHECK(loop3.loops[0].latency == span(0, 255));
    CHECK(loop3.loops[0].pipeline_ii == 1u);
    CHECK(loop3.loops[0].pipeline_depth == 1u);
}

TEST_CASE("hls report: a Vitis HLS 2022.2 csynth.xml is several modules, the top first", "[io][hls_report]") {
    const std::string path = testsupport::io_fixture("vitis_2022_2_csynth.xml");
    const auto mods = io::read_csynth_modules(path);
    // The top's own <Module> block repeats its summary: read once.
    REQUIRE(mods.size() == 3);
    for (const auto& m : mods) {
        CHECK(m.file == path);
        CHECK(m.tool == "Vitis HLS");
        CHECK(m.version == "2022.2");
        CHECK(m.part == "xczu7ev-ffvc1156-2-e");
        CHECK(m.target_clock_ns == 4.0);
    }
    const auto& top = mods[0];
    CHECK(top.module == "pointmlp_top");
    CHECK(top.estimated_clock_ns == 2.917);
    CHECK(top.latency == span(20994, 136706));
    CHECK(top.interval == span(20995, 136707));
    CHECK(top.lut == 17310);
    CHECK(top.ff == 14022);
    CHECK(top.bram18 == 36);
    CHECK(top.dsp == 72);
    REQUIRE(top.loops.size() == 2);
    CHECK(top.loops[0].name == "VITIS_LOOP_88_1");
    CHECK(top.loops[0].line == 32);
    CHECK(top.loops[0].trip_count == one(1024));
    CHECK(top.loops[0].latency == span(20480, 135168));
    CHECK(top.loops[0].iteration_latency == 132u);
    CHECK(top.loops[0].iteration_latency_range == span(20, 132));
    CHECK_FALSE(top.loops[0].pipelined());
    CHECK_FALSE(top.loops[0].pipeline_depth);
    CHECK(top.loops[0].loops.empty());  // Slack, AbsoluteTimeLatency, InstanceList are not loops
    CHECK(top.loops[1].name == "frame_flat_VITIS_LOOP_95_2");
    CHECK(top.loops[1].line == 57);
    CHECK(top.loops[1].trip_count == one(256));
    CHECK(top.loops[1].latency == one(514));
    CHECK(top.loops[1].pipeline_ii == 2u);
    CHECK(top.loops[1].pipeline_depth == 5u);
    CHECK_FALSE(top.loops[1].iteration_latency);

    const auto& pipe = mods[1];  // a module block: "a ~ b" text, <Name>, PipelineInitiationInterval
    CHECK(pipe.module == "mvau_0_Pipeline_VITIS_LOOP_41_1");
    CHECK(pipe.estimated_clock_ns == 2.604);
    CHECK(pipe.latency == span(18, 130));
    CHECK(pipe.interval == span(18, 130));
    CHECK(pipe.lut == 384);
    CHECK(pipe.ff == 210);
    CHECK(pipe.bram18 == 0);
    CHECK(pipe.dsp == 8);
    REQUIRE(pipe.loops.size() == 1);
    CHECK(pipe.loops[0].name == "VITIS_LOOP_41_1");
    CHECK(pipe.loops[0].line == 144);
    CHECK(pipe.loops[0].trip_count == span(16, 128));
    CHECK(pipe.loops[0].latency == span(16, 128));
    CHECK(pipe.loops[0].pipeline_ii == 1u);
    CHECK(pipe.loops[0].pipeline_depth == 2u);

    const auto& mvau = mods[2];
    CHECK(mvau.module == "mvau_0");
    CHECK(mvau.estimated_clock_ns == 2.917);
    CHECK(mvau.latency == span(19, 131));
    CHECK(mvau.interval == span(19, 131));
    CHECK(mvau.lut == 2211);
    CHECK(mvau.ff == 1380);
    CHECK(mvau.bram18 == 4);
    CHECK(mvau.dsp == 64);
    REQUIRE(mvau.loops.size() == 1);
    const auto& outer = mvau.loops[0];
    CHECK(outer.name == "VITIS_LOOP_38_1");
    CHECK(outer.line == 209);  // the loop in SummaryOfLoopLatency, not its name in <Loops>
    CHECK(outer.trip_count == one(1));
    CHECK(outer.latency == span(18, 130));
    CHECK(outer.iteration_latency == 130u);
    CHECK(outer.iteration_latency_range == span(18, 130));
    CHECK_FALSE(outer.pipelined());
    CHECK_FALSE(outer.pipeline_depth);  // "18 ~ 130": the iteration latency again, not a pipeline
    REQUIRE(outer.loops.size() == 1);
    CHECK(outer.loops[0].name == "VITIS_LOOP_39_2");
    CHECK(outer.loops[0].line == 226);
    CHECK(outer.loops[0].trip_count == undef);
    CHECK(outer.loops[0].latency == undef);
    CHECK(outer.loops[0].iteration_latency == 3u);
    CHECK_FALSE(outer.loops[0].pipeline_depth);
}

TEST_CASE("hls report: a cosim report's runs", "[io][hls_report][cosim]") {
    const std::string path = testsupport::io_fixture("knn_group_top_cosim.rpt");
    const auto c = io::read_cosim(path);
    CHECK(c.file == path);
    CHECK(c.module == "knn_group_top");
    CHECK(c.tool == "Vivado HLS");
    CHECK(c.version.empty());  // the tools write none in this file
    REQUIRE(c.runs.size() == 1);  // VHDL was not simulated (NA)
    CHECK(c.runs[0].language == "Verilog");
    CHECK(c.runs[0].status == "Pass");
    CHECK(c.runs[0].latency == span(1043, 2761));
    CHECK(c.runs[0].latency_avg == 1890u);
    CHECK(c.runs[0].interval == span(1044, 2762));
    CHECK(c.runs[0].interval_avg == 1891u);

    // Vitis HLS: "(Clock Cycles)" headers, a ninth column, a failed run and NA intervals.
    ScratchDir d("hls-cosim");
    const std::string rule = "+----------+----------+-----------------------------------------------+"
                             "-----------------------------------------------+----------------------+\n";
    const auto vitis = write(
        d.path / "mvau_0_cosim.rpt",
        "Report time       : Thu Jan 12 09:30:00 AM CET 2023.\nSolution          : solution1.\n"
        "Simulation tool   : xsim.\n\n" +
            rule +
            "|          |          |             Latency(Clock Cycles)             |              Interval(Clock "
            "Cycles)           | Total Execution Time |\n"
            "+   RTL    +  Status  +-----------------------------------------------+-------------------------------"
            "----------------+    (Clock Cycles)    +\n"
            "|          |          |      min      |      avg      |      max      |      min      |      avg      "
            "|      max      |                      |\n" +
            rule +
            "|      VHDL|      Fail|             NA|             NA|             NA|             NA|             NA|"
            "             NA|                    NA|\n"
            "|   Verilog|      Pass|            131|            131|            131|             NA|             NA|"
            "             NA|                   131|\n" +
            rule);
    const auto v = io::read_cosim(vitis);
    CHECK(v.module == "mvau_0");
    CHECK(v.tool == "Vitis HLS");
    REQUIRE(v.runs.size() == 2);
    CHECK(v.runs[0].language == "VHDL");
    CHECK(v.runs[0].status == "Fail");
    CHECK(v.runs[0].latency == undef);
    CHECK_FALSE(v.runs[0].latency_avg);
    CHECK(v.runs[1].language == "Verilog");
    CHECK(v.runs[1].status == "Pass");
    CHECK(v.runs[1].latency == one(131));
    CHECK(v.runs[1].latency_avg == 131u);
    CHECK(v.runs[1].interval == undef);
    CHECK_FALSE(v.runs[1].interval_avg);
}

TEST_CASE("hls report: write_csynth_xml reads back equal in both layouts", "[io][hls_report]") {
    ScratchDir d("hls-roundtrip");
    for (const auto layout : {io::ReportLayout::VivadoHls2019_2, io::ReportLayout::VitisHls2022_2}) {
        const bool vitis = layout == io::ReportLayout::VitisHls2022_2;
        INFO((vitis ? "Vitis HLS" : "Vivado HLS"));
        auto m = model_module(vitis ? "2022.2" : "2019.2");
        m.tool = vitis ? "Vitis HLS" : "Vivado HLS";
        const std::string text = io::write_csynth_xml(m, layout);
        const auto path = write(d.path / (vitis ? "vitis" : "vivado") / "csynth.xml", text);
        const auto back = io::read_csynth_modules(path);
        REQUIRE(back.size() == 1);
        CHECK(back[0].file == path);
        check_module(m, back[0]);
        // The tools' own spellings: "Loop 1.1" is <Loop1.1>, DSP48E / DSP.
        CHECK_THAT(text, Contains("<Loop1.1>") && Contains(vitis ? "<DSP>16</DSP>" : "<DSP48E>16</DSP48E>"));
        CHECK_THAT(text, Contains("<TargetClockPeriod>3.125</TargetClockPeriod>"));
        if (!vitis) continue;
        // The Vitis HLS file also carries the module's own block (a ~ b text, <Name>,
        // PipelineInitiationInterval): under another top it is read from there, equal too.
        CHECK_THAT(text, Contains("<ModuleInformation>") && Contains("<Name>Loop 1.1</Name>") &&
                             Contains("<Latency>160 ~ 4096</Latency>"));
        const std::string renamed = std::regex_replace(text, std::regex("<TopModelName>[^<]*</TopModelName>"),
                                                       "<TopModelName>other_top</TopModelName>");
        const auto both = io::read_csynth_modules(write(d.path / "renamed" / "csynth.xml", renamed));
        REQUIRE(both.size() == 2);
        CHECK(both[0].module == "other_top");
        check_module(m, both[1]);
    }
    // Defaults: the layout's version, and unknown resources left out.
    io::HlsModuleReport bare;
    bare.module = "bare";
    const auto back = io::read_csynth_modules(
        write(d.path / "bare_csynth.xml", io::write_csynth_xml(bare, io::ReportLayout::VivadoHls2019_2)));
    REQUIRE(back.size() == 1);
    CHECK(back[0].version == "2019.2");
    CHECK(back[0].tool == "Vivado HLS");
    CHECK_FALSE(back[0].lut);
    CHECK_FALSE(back[0].dsp);
    CHECK(back[0].latency == undef);
    // A name no element can carry.
    bare.loops.push_back(loop("two words", one(1), one(1)));
    CHECK_THROWS_WITH(io::write_csynth_xml(bare, io::ReportLayout::VitisHls2022_2), Contains("'two words'"));
}

TEST_CASE("hls report: a bad csynth report names the file, the line and the element", "[io][hls_report]") {
    ScratchDir d("hls-bad");
    const std::string missing = (d.path / "nowhere" / "csynth.xml").string();
    CHECK_THAT(csynth_error(missing), Contains(missing) && Contains("cannot be read"));

    auto bad = [&](const std::string& name, const std::string& text) { return write(d.path / name, text); };
    std::string f = bad("unclosed.xml", "<profile>\n<AreaEstimates>\n<Resources>\n<LUT>12</LUT>\n</profile>\n");
    CHECK_THAT(csynth_error(f), Contains(f + ":") && Contains("malformed XML") && Contains("Resources"));
    f = bad("mismatch.xml", "<profile>\n  <UserAssignments><Part>x</Top></UserAssignments>\n</profile>\n");
    CHECK_THAT(csynth_error(f), Contains(f + ":2:") && Contains("malformed XML"));
    f = bad("empty.xml", "");
    CHECK_THAT(csynth_error(f), Contains(f) && Contains("malformed XML"));
    f = bad("report.xml", "<?xml version=\"1.0\"?>\n<report><LUT>1</LUT></report>\n");
    CHECK_THAT(csynth_error(f), Contains(f + ":2:") && Contains("no <profile>") && Contains("<report>"));

    // One bad value in an otherwise good report: its line, its element path, the value.
    const std::string good = testsupport::slurp(testsupport::io_fixture("vivado_2019_2_csynth.xml"));
    auto edited = [&](const std::string& name, const std::string& from, const std::string& to) {
        const auto at = good.find(from);
        REQUIRE(at != std::string::npos);
        std::string t = good;
        t.replace(at, from.size(), to);
        return bad(name, t);
    };
    f = edited("negative.xml", "<TripCount>1024</TripCount>", "<TripCount>-4</TripCount>");
    CHECK_THAT(csynth_error(f), Contains(f + ":61: PerformanceEstimates/SummaryOfLoopLatency/Loop2/TripCount") &&
                                    Contains("'-4'") && Contains("non-negative"));
    f = edited("text.xml", "<LUT>7248</LUT>", "<LUT>lots</LUT>");
    CHECK_THAT(csynth_error(f), Contains(f + ":") && Contains("AreaEstimates/Resources/LUT: got 'lots'"));
    f = edited("absurd.xml", "<Best-caseLatency>1043</Best-caseLatency>", "<Best-caseLatency>1e20</Best-caseLatency>");
    CHECK_THAT(csynth_error(f), Contains(f + ":24: PerformanceEstimates/SummaryOfOverallLatency/Best-caseLatency") &&
                                    Contains("'1e20'") && Contains("1e15"));
    f = edited("fraction.xml", "<PipelineDepth>2</PipelineDepth>", "<PipelineDepth>2.5</PipelineDepth>");
    CHECK_THAT(csynth_error(f), Contains("Loop2/PipelineDepth") && Contains("whole number"));
    f = edited("minmax.xml", "<min>1</min>\n<max>512</max>", "<min>600</min>\n<max>512</max>");
    CHECK_THAT(csynth_error(f), Contains(f + ":39: PerformanceEstimates/SummaryOfLoopLatency/frame_loop/query_loop/"
                                             "TripCount: min 600 > max 512"));
    f = edited("interval.xml", "<Interval-max>undef</Interval-max>", "<Interval-max>12</Interval-max>");
    CHECK_THAT(csynth_error(f), Contains("SummaryOfOverallLatency/Interval-max") && Contains("min 1044 > max 12"));
    f = edited("norange.xml", "<min>70</min>", "<low>70</low>");
    CHECK_THAT(csynth_error(f), Contains("query_loop/Latency/range") && Contains("<min> and <max>"));
    // A Vitis HLS module block's "a ~ b".
    const std::string vitis = testsupport::slurp(testsupport::io_fixture("vitis_2022_2_csynth.xml"));
    const auto at = vitis.find("18 ~ 130</PipelineInitiationInterval>");
    REQUIRE(at != std::string::npos);
    f = bad("tilde.xml", vitis.substr(0, at) + "130 ~ 18" + vitis.substr(at + 8));
    CHECK_THAT(csynth_error(f), Contains("ModuleInformation/Module/PerformanceEstimates/SummaryOfOverallLatency/"
                                         "PipelineInitiationInterval") &&
                                    Contains("min 130 > max 18"));
}

TEST_CASE("hls report: XML the tools may write is tinyxml2's to read", "[io][hls_report]") {
    ScratchDir d("hls-xml");
    // A declaration, comments, entities, CDATA and attributes, all in places a report has them.
    const auto f = write(d.path / "x_csynth.xml",
                         "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- by hand -->\n<profile>\n"
                         "<UserAssignments><Part><![CDATA[xc7z020-clg400-1]]></Part>"
                         "<TopModelName>a&amp;b&#95;top</TopModelName></UserAssignments>\n"
                         "<AreaEstimates><Resources><!-- n --><LUT> 12 </LUT></Resources></AreaEstimates>\n"
                         "<RTLDesignHierarchy><TopModule MAX_DEPTH=\"3\"/></RTLDesignHierarchy>\n</profile>\n");
    const auto m = io::read_csynth_modules(f);
    REQUIRE(m.size() == 1);
    CHECK(m[0].part == "xc7z020-clg400-1");
    CHECK(m[0].module == "a&b_top");
    CHECK(m[0].lut == 12);
    CHECK(m[0].tool.empty());  // nothing in it says which tool
    CHECK(m[0].loops.empty());
}

TEST_CASE("hls report: find_csynth_reports and a cosim report that is not one", "[io][hls_report][cosim]") {
    ScratchDir d("hls-find");
    write(d.path / "b" / "syn" / "report" / "csynth.xml", "<profile/>");
    write(d.path / "b" / "syn" / "report" / "mvau_csynth.xml", "<profile/>");
    write(d.path / "a" / "relu_csynth.xml", "<profile/>");
    write(d.path / "a" / "relu_csynth.rpt", "text");
    write(d.path / "a" / "_csynth.xml.bak", "");
    const auto files = io::find_csynth_reports(d.path.string());
    REQUIRE(files.size() == 3);
    CHECK(files[0] == (d.path / "a" / "relu_csynth.xml").string());
    CHECK(files[1] == (d.path / "b" / "syn" / "report" / "csynth.xml").string());
    CHECK(files[2] == (d.path / "b" / "syn" / "report" / "mvau_csynth.xml").string());
    CHECK_THROWS_WITH(io::find_csynth_reports((d.path / "none").string()), Contains("not a directory"));

    auto cosim_error = [](const std::string& p) -> std::string {
        try {
            io::read_cosim(p);
        } catch (const InputError& e) {
            return e.what();
        }
        return "(no error)";
    };
    const auto missing = (d.path / "x_cosim.rpt").string();
    CHECK_THAT(cosim_error(missing), Contains(missing) && Contains("cannot be read"));
    const auto notable = write(d.path / "log_cosim.rpt", "INFO: [COSIM 212-47] Using XSIM for RTL simulation.\n");
    CHECK_THAT(cosim_error(notable), Contains(notable) && Contains("no table"));
    const std::string table = testsupport::slurp(testsupport::io_fixture("knn_group_top_cosim.rpt"));
    const auto swap = [&](const std::string& name, const std::string& from, const std::string& to) {
        std::string t = table;
        t.replace(t.find(from), from.size(), to);
        return write(d.path / name, t);
    };
    auto f = swap("bad_cosim.rpt", "           2761|", "          2761x|");
    CHECK_THAT(cosim_error(f), Contains(f + ":11: Verilog row, latency max: got '2761x'"));
    f = swap("neg_cosim.rpt", "           1043|", "            -43|");
    CHECK_THAT(cosim_error(f), Contains(f + ":11:") && Contains("non-negative"));
    f = swap("order_cosim.rpt", "           1044|", "           9999|");
    CHECK_THAT(cosim_error(f), Contains(f + ":11: Verilog row, interval min 9999 > max 2762"));
}
