// crosscheck --rtl-vcd's core: AXI-stream transactions out of hand-written VCDs, held
// against a hand-written dump directory. Every expected figure below is worked out by hand
// from the cycle table in `rtl_trace_test::Scenario` (comments beside each).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "check/rtl_crosscheck.hpp"
#include "check/rtl_trace.hpp"
#include "check/rtl_trace_map.hpp"
#include "support/input_error.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

namespace rtl_trace_test {

using hls4pc::check::RtlTraceMap;

// One rising edge's values: the testbench sets them half a cycle before the edge.
struct Edge {
    int in_valid, in_ready;
    unsigned in_data;
    int out_valid, out_ready;
    unsigned out_data;
};

// Edge k rises at time 10k+10; its values are set at 10k+5, with the falling clock.
// Input transactions (valid & ready): edges 2, 4, 5, 6 | 8, 9, 10, 11 (edge 3: valid, not ready).
// Output transactions: 4, 6, 7, 8 | 10, 11, 13, 14 (edge 5: not valid; edge 12: valid, not ready).
inline std::vector<Edge> scenario() {
    const unsigned in[8] = {0x7f01, 0x80ff, 0x0203, 0xfe7e, 0x1111, 0x2222, 0x3333, 0x4444};
    const unsigned out[8] = {0x7f01, 0x0000, 0x0203, 0x007e, 0x1111, 0x2222, 0x3333, 0x4444};
    std::vector<Edge> e(16, Edge{0, 1, 0xdead, 0, 1, 0xbeef});
    const int in_edges[8] = {2, 4, 5, 6, 8, 9, 10, 11}, out_edges[8] = {4, 6, 7, 8, 10, 11, 13, 14};
    for (int i = 0; i < 8; ++i) {
        e[(std::size_t)in_edges[i]].in_valid = 1;
        e[(std::size_t)in_edges[i]].in_data = in[i];
        e[(std::size_t)out_edges[i]].out_valid = 1;
        e[(std::size_t)out_edges[i]].out_data = out[i];
    }
    e[3].in_valid = 1, e[3].in_ready = 0, e[3].in_data = 0x80ff;    // held: the same word goes at edge 4
    e[12].out_valid = 1, e[12].out_ready = 0, e[12].out_data = 0x3333;  // held until edge 13
    return e;
}

inline std::string bin(unsigned v, int bits) {
    std::string s;
    for (int b = bits - 1; b >= 0; --b) s += (v >> b) & 1 ? '1' : '0';
    return s;
}

// The VCD of a scenario: scopes tb.dut, an alias of in_tvalid in tb, ranges on the vectors.
inline std::string vcd_of(const std::vector<Edge>& edges) {
    std::ostringstream v;
    v << "$timescale 1ns $end\n$scope module tb $end\n$var wire 1 ! clk $end\n$var wire 1 # tb_in_valid $end\n"
      << "$scope module dut $end\n$var wire 16 \" in_tdata [15:0] $end\n$var wire 1 # in_tvalid $end\n"
      << "$var wire 1 $ in_tready $end\n$var wire 16 % out_tdata [15:0] $end\n$var wire 1 & out_tvalid $end\n"
      << "$var wire 1 ' out_tready $end\n$upscope $end\n$upscope $end\n$enddefinitions $end\n"
      << "#0\n$dumpvars\n0!\n0#\nbx \"\n1$\nbx %\n0&\n1'\n$end\n";
    for (std::size_t k = 0; k < edges.size(); ++k) {
        const Edge& e = edges[k];
        v << "#" << 10 * k + 5 << "\n" << (k ? "0!\n" : "") << "b" << bin(e.in_data, 16) << " \"\n"
          << e.in_valid << "#\n" << e.in_ready << "$\nb" << bin(e.out_data, 16) << " %\n"
          << e.out_valid << "&\n" << e.out_ready << "'\n";
        v << "#" << 10 * k + 10 << "\n1!\n";
    }
    v << "#" << 10 * edges.size() + 5 << "\n0!\n";
    return v.str();
}

// The dump directory the trace is held against: 2 frames of 4 words (2 lanes of 8 bits, 2
// pixels of 4 channels), the simulator's token cycles, and the model's 6 cycles for stage r.
inline void write_dump_dir(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir / "0");
    std::filesystem::create_directories(dir / "1");
    nlohmann::json stream = {{"lanes", 2}, {"format", "ap_fixed<8,3,AP_RND_CONV,AP_SAT>"}, {"words", 4}, {"channels", 4}};
    nlohmann::json in = stream, out = stream;
    in.update({{"file", "000_input_out0.hex"}, {"stage", "input"}, {"kind", "source"}, {"port", "out0"},
               {"consumer", "r"}, {"consumer_port", "in0"}, {"cycles", {{100, 103}, {110, 113}}}});
    out.update({{"file", "001_r_out0.hex"}, {"stage", "r"}, {"kind", "relu"}, {"port", "out0"},
                {"consumer", "output"}, {"consumer_port", "in0"}, {"cycles", {{104, 108}, {114, 118}}}});
    nlohmann::json m = {{"schema", "hls4pc-sim/dump/1"}, {"frames", 2}, {"model", "m"}, {"hw", "h"},
                        {"source", "systemc"}, {"streams", {in, out}}};
    m["stages"] = {{{"stage", "r"}, {"kind", "relu"}, {"schedule", "ideal"}, {"cycles_per_frame", 6}}};
    testsupport::write_json((dir / "manifest.json").string(), m);
    std::ofstream((dir / "0/000_input_out0.hex").string()) << "7f01\n80ff\n0203\nfe7e\n";
    std::ofstream((dir / "1/000_input_out0.hex").string()) << "1111\n2222\n3333\n4444\n";
    std::ofstream((dir / "0/001_r_out0.hex").string()) << "7f01\n0000\n0203\n007e\n";
    std::ofstream((dir / "1/001_r_out0.hex").string()) << "1111\n2222\n3333\n4444\n";
}

inline const char* kMap =
    "clock: tb.clk\nstreams:\n"
    "  - {name: 000_input_out0, tdata: tb.dut.in_tdata, tvalid: tb.dut.in_tvalid, tready: tb.dut.in_tready}\n"
    "  - {name: 001_r_out0, tdata: tb.dut.out_tdata, tvalid: tb.dut.out_tvalid, tready: tb.dut.out_tready}\n";

struct Files {
    testsupport::ScratchDir dir;
    std::string vcd, map, sim;
    explicit Files(const std::string& name, const std::string& vcd_text, const std::string& map_text = kMap)
        : dir(name), vcd(dir.file("t.vcd")), map(dir.file("map.yaml")), sim(dir.file("sim")) {
        std::ofstream(vcd) << vcd_text;
        std::ofstream(map) << map_text;
        write_dump_dir(sim);
    }
};

}  // namespace rtl_trace_test

using namespace rtl_trace_test;

TEST_CASE("rtl trace: transactions where TVALID and TREADY are 1 at a rising edge, as the flops see them") {
    Files f("rtl-trace-edges", vcd_of(scenario()));
    const auto map = hls4pc::check::read_rtl_trace_map(f.map);
    const auto m = hls4pc::check::read_dump_manifest(f.sim);
    const auto t = hls4pc::check::read_rtl_trace(f.vcd, map, m);
    CHECK(t.edges == 16);
    CHECK(t.timescale == "1ns");
    REQUIRE(t.streams.size() == 2);
    const auto& in = t.streams[0];
    CHECK(in.cycles == std::vector<std::uint64_t>{2, 4, 5, 6, 8, 9, 10, 11});
    REQUIRE(in.words.size() == 8);
    CHECK(in.words.word(1)[0] == 0x80ff);  // held through edge 3, taken once at edge 4
    CHECK(in.words.word(7)[0] == 0x4444);
    REQUIRE(in.frames.size() == 2);
    CHECK(in.frames[0].first == 2);
    CHECK(in.frames[0].last == 6);
    CHECK(in.frames[0].blocked == 1);  // edge 3
    CHECK(in.frames[0].idle == 0);
    CHECK(in.frames[1].first == 8);   // edge 7 falls between frames: counted in neither
    const auto& out = t.streams[1];
    CHECK(out.cycles == std::vector<std::uint64_t>{4, 6, 7, 8, 10, 11, 13, 14});
    CHECK(out.frames[0].idle == 1);     // edge 5
    CHECK(out.frames[1].blocked == 1);  // edge 12
    CHECK(out.unknown_words == 0);

    // Keeping one frame's words: the second frame is timed and counted, its words dropped.
    const auto one = hls4pc::check::read_rtl_trace(f.vcd, map, m, "", 1);
    CHECK(one.streams[1].transactions == 8);
    CHECK(one.streams[1].words.size() == 4);
    CHECK(one.streams[1].cycles.size() == 4);
    REQUIRE(one.streams[1].frames.size() == 2);
    CHECK(one.streams[1].frames[1].last == 14);
}

TEST_CASE("rtl trace: values changing with the clock edge are sampled as they were before it") {
    // The valid rises in the same time step as the clock (a register's output): edge 0 does
    // not see it, edge 1 does.
    const std::string vcd =
        "$scope module tb $end\n$var wire 1 ! clk $end\n$var wire 16 \" d $end\n$var wire 1 # v $end\n$upscope $end\n"
        "$enddefinitions $end\n#0\n0!\n0#\nb0 \"\n#10\n1!\n1#\nb1010 \"\n#15\n0!\n#20\n1!\nb1011 \"\n0#\n#25\n0!\n";
    const std::string map = "clock: tb.clk\nstreams:\n  - {name: 000_input_out0, tdata: tb.d, tvalid: tb.v}\n";
    Files f("rtl-trace-pre-edge", vcd, map);
    const auto t = hls4pc::check::read_rtl_trace(f.vcd, hls4pc::check::read_rtl_trace_map(f.map),
                                                 hls4pc::check::read_dump_manifest(f.sim));
    REQUIRE(t.streams[0].cycles == std::vector<std::uint64_t>{1});
    CHECK(t.streams[0].words.word(0)[0] == 0xa);  // b1010, not the b1011 set with edge 1
}

TEST_CASE("rtl trace: bits and cycles against the dump directory") {
    Files f("rtl-trace-crosscheck", vcd_of(scenario()));
    const auto c = hls4pc::check::crosscheck_rtl_trace(f.vcd, f.map, f.sim);
    CHECK(c.identical());
    CHECK(c.bits.results.size() == 4);  // 2 streams x 2 frames, all mapped
    CHECK(c.reference_stream == "000_input_out0.hex");
    CHECK(c.reference_cycle == 2);
    REQUIRE(c.simulated_reference);
    CHECK(*c.simulated_reference == 100);
    REQUIRE(c.streams.size() == 4);
    const auto& out1 = c.streams[3];  // stream 001, frame 1: edges 10..14, from edge 2
    CHECK(out1.first == 8);
    CHECK(out1.last == 12);
    REQUIRE(out1.interval);
    CHECK(*out1.interval == 6);  // edge 10 - edge 4
    REQUIRE(out1.simulated);
    CHECK(out1.simulated->first == 14);  // 114 - 100
    CHECK(out1.simulated->last == 18);
    CHECK(*out1.simulated_interval == 10);
    REQUIRE(c.stages.size() == 1);
    const auto& r = c.stages[0];
    CHECK(r.stage == "r");
    CHECK(r.measure == "first input to last output");
    CHECK(r.frames == 2);
    CHECK(r.measured == 7.0);  // edges 2..8 and 8..14, inclusive
    CHECK(r.measured_min == 7);
    REQUIRE(r.model);
    CHECK(*r.model == 6);
    CHECK(r.pixels == 2);
    CHECK(r.input_idle == 0.0);
    CHECK(r.output_blocked == 0.5);  // edge 12 in frame 1
}

TEST_CASE("rtl trace: a wrong word is the first difference, x/z data and a wrong TLAST are reported") {
    auto edges = scenario();
    edges[7].out_data = 0x0204;  // output frame 0, word 2 (edge 7)
    std::string vcd = vcd_of(edges);
    Files f("rtl-trace-wrong", vcd);
    auto c = hls4pc::check::crosscheck_rtl_trace(f.vcd, f.map, f.sim);
    CHECK_FALSE(c.identical());
    REQUIRE(c.bits.first);
    const auto& r = c.bits.results[c.bits.first->result];
    CHECK(c.bits.expected.streams[r.stream].file == "001_r_out0.hex");
    CHECK(r.frame == 0);
    REQUIRE(r.comparison.first.size() == 1);
    CHECK(r.comparison.first[0].word == 2);
    CHECK(r.comparison.first[0].lane == 0);
    CHECK(c.bits.first->inputs == "identical");

    // x bits in a transaction's data: counted, the stream no longer identical.
    const std::string x_vcd = vcd_of(scenario());
    const std::string marker = "#65\n0!\nb0100010001000100 \"";  // edge 6's input word... is 0xfe7e
    std::string with_x = x_vcd;
    const std::string word6 = "b" + bin(0xfe7e, 16) + " \"";
    const auto at = with_x.find(word6);
    REQUIRE(at != std::string::npos);
    with_x.replace(at, word6.size(), "b11111110x1111110 \"");
    (void)marker;
    Files fx("rtl-trace-x", with_x);
    c = hls4pc::check::crosscheck_rtl_trace(fx.vcd, fx.map, fx.sim);
    CHECK(c.trace.streams[0].unknown_words == 1);
    CHECK(c.trace.streams[0].first_unknown_cycle == 6);
    CHECK_FALSE(c.identical());

    // TLAST: the map names one that is never 1.
    std::string tl = vcd_of(scenario());
    tl.replace(tl.find("$upscope $end\n$upscope"), 0, "$var wire 1 ( out_tlast $end\n");
    tl.replace(tl.find("$end\n#5"), 0, "0(\n");
    std::string map = kMap;
    map.replace(map.rfind('}'), 1, ", tlast: tb.dut.out_tlast}");
    Files ft("rtl-trace-tlast", tl, map);
    c = hls4pc::check::crosscheck_rtl_trace(ft.vcd, ft.map, ft.sim);
    CHECK(c.trace.streams[1].has_tlast);
    CHECK(c.trace.streams[1].tlast_wrong == 2);  // the two frames' last words
    CHECK(c.trace.streams[1].first_tlast_wrong_word == 3);
    CHECK_FALSE(c.identical());
}

TEST_CASE("rtl trace: reset and $dumpoff edges carry nothing") {
    std::string vcd = vcd_of(scenario());
    // A reset held high until time 52 (edges 0..4 at 10..50): the input words of edges 2
    // and 4 and the output word of edge 4 are not transactions.
    vcd.replace(vcd.find("$upscope $end\n$upscope"), 0, "$var wire 1 ) rst $end\n");
    vcd.replace(vcd.find("$end\n#5"), 0, "1)\n");
    vcd.replace(vcd.find("#55\n"), 4, "#55\n0)\n");
    const std::string map = std::string("reset: tb.dut.rst\n") + kMap;
    Files f("rtl-trace-reset", vcd, map);
    const auto t = hls4pc::check::read_rtl_trace(f.vcd, hls4pc::check::read_rtl_trace_map(f.map),
                                                 hls4pc::check::read_dump_manifest(f.sim));
    CHECK(t.edges_in_reset == 5);
    CHECK(t.streams[0].cycles.front() == 5);
    CHECK(t.streams[1].cycles.front() == 6);

    // Off from 25 to 45, as a simulator writes it: x values, then nothing until $dumpon. The
    // edges at 30 and 40 are not in the file (14 edges seen); edge 4 (50) is the third, and
    // the report warns that the trace was off.
    std::string off = vcd_of(scenario());
    off.erase(off.find("#30\n"), off.find("#45\n") - off.find("#30\n"));
    off.replace(off.find("#25\n"), 4, "#25\n$dumpoff\nx!\nbx \"\nx#\nx$\nbx %\nx&\nx'\n$end\n");
    off.replace(off.find("#45\n"), 4, "#45\n$dumpon\n0!\n$end\n");
    Files g("rtl-trace-dumpoff", off);
    const auto u = hls4pc::check::read_rtl_trace(g.vcd, hls4pc::check::read_rtl_trace_map(g.map),
                                                 hls4pc::check::read_dump_manifest(g.sim));
    CHECK(u.edges == 14);
    CHECK(u.dumpoffs == 1);
    CHECK(u.streams[0].cycles.front() == 2);
    const auto r = testsupport::run_cli("crosscheck --rtl-vcd " + g.vcd + " --map " + g.map + " --expected-dir " + g.sim);
    CHECK(r.exit_code == 1);  // frame 0 lost its first word
    CHECK_THAT(r.out, Catch::Contains("the trace was off ($dumpoff) 1 time"));
}

TEST_CASE("rtl trace: map errors name the map's field and the nearest signal") {
    Files f("rtl-trace-map-errors", vcd_of(scenario()));
    const auto m = hls4pc::check::read_dump_manifest(f.sim);
    auto err = [&](const std::string& map_text) {
        std::ofstream(f.map) << map_text;
        return testsupport::error_of([&] {
            hls4pc::check::read_rtl_trace(f.vcd, hls4pc::check::read_rtl_trace_map(f.map), m);
        });
    };
    std::string e = err("clock: tb.clk\nstreams:\n  - {name: 000_input_out0, tdata: tb.dut.in_tdata, tvalid: tb.dut.in_tvlid}\n");
    CHECK_THAT(e, Catch::Contains("map.yaml") && Catch::Contains("streams") && Catch::Contains("tvalid") &&
                      Catch::Contains("'tb.dut.in_tvlid' is not a signal of") && Catch::Contains("did you mean 'tb.dut.in_tvalid'"));
    e = err("clock: tb.clck\nstreams:\n  - {name: 000_input_out0, tdata: tb.dut.in_tdata, tvalid: tb.dut.in_tvalid}\n");
    CHECK_THAT(e, Catch::Contains("clock") && Catch::Contains("'tb.clck'"));
    e = err("clock: tb.clk\nstreams:\n  - {name: 002_nope_out0, tdata: tb.dut.in_tdata, tvalid: tb.dut.in_tvalid}\n");
    CHECK_THAT(e, Catch::Contains("'002_nope_out0' is not a stream of"));
    e = err("clock: tb.clk\nstreams:\n  - {name: 000_input_out0, tdata: tb.dut.in_tvalid, tvalid: tb.dut.in_tvalid}\n");
    CHECK_THAT(e, Catch::Contains("1 bits wide, expected at least the stream's 2 lanes x 8 = 16 bits"));
    e = err("clock: tb.clk\nstreams:\n  - {name: 000_input_out0, tdata: tb.dut.in_tdata, tvalid: tb.dut.in_tdata}\n");
    CHECK_THAT(e, Catch::Contains("16 bits wide") && Catch::Contains("1-bit handshake"));
    e = err("clock: tb.clk\nstreams:\n  - {name: 000_input_out0, tdata: tb.dut.in_tdata, tvalid: tb.dut.in_tvalid, tredy: x}\n");
    CHECK_THAT(e, Catch::Contains("tredy"));
    // A clock that never rises (stuck at 0 here): a diagnosis, not an empty comparison.
    std::ofstream(f.vcd) << "$scope module tb $end\n$var wire 1 ! clk $end\n$var wire 16 \" d $end\n"
                            "$var wire 1 # v $end\n$upscope $end\n$enddefinitions $end\n#0\n0!\n1#\n#10\nb1 \"\n";
    e = err("clock: tb.clk\nstreams:\n  - {name: 000_input_out0, tdata: tb.d, tvalid: tb.v}\n");
    CHECK_THAT(e, Catch::Contains("t.vcd: the clock 'tb.clk' never rises") && Catch::Contains("field 'clock'"));
    e = err("clock: tb.clk\nstreams: []\n");
    CHECK_THAT(e, Catch::Contains("streams") && Catch::Contains("at least one stream"));
}

TEST_CASE("crosscheck --rtl-vcd: exit codes, the report, --write-dump a dump directory other tools read") {
    Files f("rtl-trace-cli", vcd_of(scenario()));
    const std::string base = "crosscheck --rtl-vcd " + f.vcd + " --map " + f.map + " --expected-dir " + f.sim;
    auto r = testsupport::run_cli(base + " --write-dump " + f.dir.file("rtl"));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("r: measured 7 cycles a frame, model 6 (ideal), +1 (+16.667%, +0.500 a pixel)"));
    CHECK_THAT(r.out, Catch::Contains("result: IDENTICAL bits in the 2 mapped streams"));
    // The written directory: the trace's words, and its cycles beside them.
    CHECK(testsupport::slurp(f.dir.file("rtl/1/001_r_out0.hex")) == "1111\n2222\n3333\n4444\n");
    CHECK(testsupport::slurp(f.dir.file("rtl/1/001_r_out0.cycles")) == "10\n11\n13\n14\n");
    r = testsupport::run_cli("crosscheck --expected-dir " + f.sim + " --actual-dir " + f.dir.file("rtl") + " --require-all");
    CHECK(r.exit_code == 0);
    const auto written = hls4pc::check::read_dump_manifest(f.dir.file("rtl"));
    REQUIRE(written.streams.size() == 2);
    CHECK(written.streams[1].cycles.size() == 2);
    CHECK(written.streams[1].cycles[1].first == 10);

    r = testsupport::run_cli(base + " --json");
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["identical"] == true);
    CHECK(j["cycles"]["stages"][0]["measured"] == 7);
    CHECK(j["cycles"]["stages"][0]["difference"] == 1);
    CHECK(j["trace"]["rising_edges"] == 16);
    // Input frame 0: edges 2..6 (5) against tokens 100..103 (4).
    CHECK(j["cycles"]["frames"][0]["ratio"] == 1.25);

    // A cycle tolerance the +16.7% exceeds fails; one it does not, passes.
    CHECK(testsupport::run_cli(base + " --cycle-tolerance 10").exit_code == 1);
    CHECK(testsupport::run_cli(base + " --cycle-tolerance 20").exit_code == 0);

    // Bad input: exit 2, the message naming the thing.
    r = testsupport::run_cli("crosscheck --rtl-vcd " + f.vcd + " --expected-dir " + f.sim);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("--map"));
    std::ofstream(f.map) << "clock: tb.clk\nstreams:\n  - {name: 000_input_out0, tdata: tb.dut.in_data, tvalid: tb.dut.in_tvalid}\n";
    r = testsupport::run_cli(base + " --write-dump " + f.dir.file("rtl2"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("tb.dut.in_data"));
    CHECK_FALSE(std::filesystem::exists(f.dir.file("rtl2")));
    // A trace cut off inside a vector value: exit 2 naming the file and line.
    {
        std::string cut = vcd_of(scenario()).substr(0, 900);
        cut.resize(cut.rfind(" \""));  // ends in a vector value without its identifier
        const std::string lines = std::to_string(std::count(cut.begin(), cut.end(), '\n') + 1);
        std::ofstream(f.dir.file("cut.vcd")) << cut;
        std::ofstream(f.map) << kMap;
        r = testsupport::run_cli("crosscheck --rtl-vcd " + f.dir.file("cut.vcd") + " --map " + f.map +
                                 " --expected-dir " + f.sim);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Catch::Contains("cut.vcd:" + lines + ":"));
    }
    r = testsupport::run_cli("crosscheck --expected-dir " + f.sim + " --actual-dir " + f.sim + " --map " + f.map);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("belong to --rtl-vcd"));
}

TEST_CASE("export-hls --project writes a crosscheck map of its top's ports for the streams it dumps") {
    testsupport::ScratchDir dir("rtl-trace-export-map");
    const std::string project = dir.file("prj");
    const auto r = testsupport::run_cli("export-hls --project " + project + " --weight-seed 5");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto map = hls4pc::check::read_rtl_trace_map(project + "/cosim_trace_map.yaml");
    // The hw config's tool is Vivado HLS 2019.2: an hls::stream<ap_uint<N>> port is <name>_V_*.
    CHECK(map.clock == "apatb_hls4pc_top_top.AESL_inst_hls4pc_top.ap_clk");
    CHECK(map.reset == "apatb_hls4pc_top_top.AESL_inst_hls4pc_top.ap_rst_n");
    CHECK_FALSE(map.reset_active_high);
    REQUIRE(map.streams.size() == 2);
    CHECK(map.streams[0].name == "000_input_out0");
    CHECK(map.streams[0].tdata == "apatb_hls4pc_top_top.AESL_inst_hls4pc_top.points_in_V_TDATA");
    CHECK(map.streams[1].tvalid == "apatb_hls4pc_top_top.AESL_inst_hls4pc_top.label_out_V_TVALID");
    // Its stream names are the dump's (the project's testbench writes that manifest).
    const std::string tb = testsupport::slurp(project + "/tb_streams.h");
    CHECK_THAT(tb, Catch::Contains("\"" + map.streams[1].name + ".hex\""));
    CHECK_THAT(testsupport::slurp(project + "/run_hls.tcl"), Catch::Contains("-trace_level port"));
}

TEST_CASE("rtl trace: a manifest's cycles and stages are checked, each error naming its field") {
    testsupport::ScratchDir dir("rtl-trace-manifest-fields");
    const std::string sim = dir.file("sim");
    write_dump_dir(sim);
    const std::string path = sim + "/manifest.json";
    const nlohmann::json good = nlohmann::json::parse(testsupport::slurp(path));
    auto err = [&](const std::function<void(nlohmann::json&)>& edit) {
        nlohmann::json j = good;
        edit(j);
        testsupport::write_json(path, j);
        return testsupport::error_of([&] { hls4pc::check::read_dump_manifest(sim); });
    };
    std::string e = err([](nlohmann::json& j) { j["streams"][1]["cycles"][0] = {108, 104}; });
    CHECK_THAT(e, Catch::Contains("manifest.json.streams[1].cycles[0]") && Catch::Contains("[108,104]") &&
                      Catch::Contains("first <= last"));
    e = err([](nlohmann::json& j) { j["streams"][0]["cycles"].push_back({120, 123}); });
    CHECK_THAT(e, Catch::Contains("streams[0].cycles") && Catch::Contains("at most 2"));
    e = err([](nlohmann::json& j) { j["streams"][0]["cycles"][1] = {-1, 3}; });
    CHECK_THAT(e, Catch::Contains("streams[0].cycles[1]"));
    e = err([](nlohmann::json& j) { j["stages"] = "r"; });
    CHECK_THAT(e, Catch::Contains("manifest.json.stages") && Catch::Contains("expected an array"));
    e = err([](nlohmann::json& j) { j["stages"][0].erase("cycles_per_frame"); });
    CHECK_THAT(e, Catch::Contains("stages[0]") && Catch::Contains("missing field 'cycles_per_frame'"));
    e = err([](nlohmann::json& j) { j["stages"][0]["cycles_per_frame"] = "6"; });
    CHECK_THAT(e, Catch::Contains("stages[0].cycles_per_frame") && Catch::Contains("expected an integer"));
    CHECK(err([](nlohmann::json&) {}).empty());  // the unedited manifest reads
}
