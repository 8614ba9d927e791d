// crosscheck --rtl-vcd on a real RTL run: tests/rtl's ReLU + DWC in Verilog, driven by its
// Verilator harness from the simulator's dump of the embed ReLU's input, traced to VCD, and
// held against the same dump — bits and cycles. Skips when cmake found no verilator.
//
// The cycles by hand, for the bundled hw config's embed.relu (IFMChannels 32, 2 lanes,
// 512 pixels) and s1.group.dwc (2 -> 32 lanes) under `--schedule ideal` (spec section 8:
// trips x II + depth, hw_config/latency_defaults.yaml: relu depth 2, dwc depth 1):
//   embed.relu:   512 pixels x 32/2 words = 8192 words at II 1, + depth 2     = 8194
//   s1.group.dwc: max(16 words in, 1 out) = 16 a pixel x 512 = 8192 at II 1, + 1 = 8193
// The RTL (tests/rtl/README.md): the ReLU's 2 register stages take an input word at edge t
// out at t + 2, so first input to last output is 8192 + 2 edges inclusive; the DWC's
// registered output comes an edge after its 16th word: 8192 + 1. The bubble variant loses an
// edge after each pixel's first word: 512 more a frame, +1 a pixel, and the DWC behind it
// waits those 512 edges on its input.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"

namespace rtl_crosscheck_test {

#ifdef HLS4PC_RTL_HARNESS_DIR
inline std::string harness(const std::string& variant) {
    return std::string(HLS4PC_RTL_HARNESS_DIR) + "/" + variant + "/relu_dwc_harness";
}
#else
inline std::string harness(const std::string&) { return ""; }
#endif

inline const char* kMap =
    "clock: TOP.clk\nreset: TOP.rst\nstreams:\n"
    "  - {name: 004_embed.requant_out0, tdata: TOP.in_tdata, tvalid: TOP.in_tvalid, tready: TOP.in_tready}\n"
    "  - {name: 005_embed.relu_out0, tdata: TOP.relu_tdata, tvalid: TOP.relu_tvalid, tready: TOP.relu_tready}\n"
    "  - {name: 006_s1.group.dwc_out0, tdata: TOP.out_tdata, tvalid: TOP.out_tvalid, tready: TOP.out_tready}\n";

// The simulator's dump of 2 frames (ideal schedule), the ReLU's input of both in one file,
// and the map.
struct Setup {
    testsupport::ScratchDir dir;
    std::string sim, in, map;
    explicit Setup(const std::string& name)
        : dir(name), sim(dir.file("sim")), in(dir.file("in.hex")), map(dir.file("map.yaml")) {
        const auto r = testsupport::run_cli("run --schedule ideal --frames 2 --limit 2 --no-float --no-fifo-search "
                                            "--dump-dir " + sim);
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        std::ofstream(in) << testsupport::slurp(sim + "/0/004_embed.requant_out0.hex")
                          << testsupport::slurp(sim + "/1/004_embed.requant_out0.hex");
        std::ofstream(map) << kMap;
    }
    // Runs the harness; returns the VCD's path.
    std::string trace(const std::string& variant, const std::string& name, const std::string& stalls = "") {
        const std::string vcd = dir.file(name + ".vcd");
        const std::string cmd = harness(variant) + " --in " + in + " --vcd " + vcd + " --frames 2 " + stalls + " > " +
                                dir.file(name + ".edges");
        REQUIRE(std::system(cmd.c_str()) == 0);
        return vcd;
    }
    nlohmann::json crosscheck(const std::string& vcd) {
        const auto r = testsupport::run_cli("crosscheck --json --rtl-vcd " + vcd + " --map " + map + " --expected-dir " + sim);
        INFO(r.out.substr(0, 2000) << r.err);
        REQUIRE(r.exit_code == 0);
        return nlohmann::json::parse(r.out);
    }
};

inline const nlohmann::json& stage(const nlohmann::json& j, const std::string& name) {
    for (const auto& s : j["cycles"]["stages"])
        if (s["stage"] == name) return s;
    FAIL("no stage " << name);
    return j;
}

}  // namespace rtl_crosscheck_test

using namespace rtl_crosscheck_test;

TEST_CASE("rtl: the Verilog ReLU + DWC match the simulator in bits, and its cycles equal the latency model's") {
    if (harness("plain").empty()) {
        WARN("skipped: cmake found no verilator (apt-get install verilator)");
        return;
    }
    Setup s("rtl-relu-dwc");
    const std::string vcd = s.trace("plain", "plain");
    const auto j = s.crosscheck(vcd);
    CHECK(j["identical"] == true);
    CHECK(j["streams_compared"] == 6);  // 3 streams x 2 frames
    CHECK(j["streams_identical"] == 6);
    const auto& relu = stage(j, "embed.relu");
    CHECK(relu["measure"] == "first input to last output");
    CHECK(relu["frames"] == 2);
    CHECK(relu["measured"] == 8194);
    CHECK(relu["model"] == 8194);
    CHECK(relu["schedule"] == "ideal");
    CHECK(relu["pixels"] == 512);
    const auto& dwc = stage(j, "s1.group.dwc");
    CHECK(dwc["measured"] == 8193);
    CHECK(dwc["model"] == 8193);
    CHECK(dwc["input_idle"] == 0);
    // Frames back to back: the second ReLU input frame starts 8192 edges after the first.
    for (const auto& f : j["cycles"]["frames"])
        if (f["stream"] == "004_embed.requant_out0.hex" && f["frame"] == 1) CHECK(f["interval"] == 8192);

    // Never stalled, both stages are measured whole: calibrate takes both.
    const std::string hw = s.dir.file("measured.yaml");
    const auto c = testsupport::run_cli("calibrate --rtl-vcd " + vcd + " --rtl-map " + s.map + " --expected-dir " +
                                        s.sim + " --write-hw " + hw);
    INFO(c.out << c.err);
    REQUIRE(c.exit_code == 0);
    const std::string yaml = testsupport::slurp(hw);
    CHECK_THAT(yaml, Catch::Contains("interval: 8194") && Catch::Contains("interval: 8193"));
}

TEST_CASE("rtl: a one-cycle bubble a pixel is measured and reported as +1 cycle a pixel") {
    if (harness("bubble").empty()) {
        WARN("skipped: cmake found no verilator (apt-get install verilator)");
        return;
    }
    Setup s("rtl-relu-dwc-bubble");
    const std::string vcd = s.trace("bubble", "bubble");
    const auto j = s.crosscheck(vcd);
    CHECK(j["identical"] == true);
    const auto& relu = stage(j, "embed.relu");
    CHECK(relu["measured"] == 8194 + 512);
    CHECK(relu["difference"] == 512);
    CHECK(relu["input_idle"] == 0);  // the stage's own bubble: its input was offered throughout
    CHECK_THAT(relu["line"].get<std::string>(), Catch::Contains("+512 (+6.248%, +1.000 a pixel)"));
    const auto& dwc = stage(j, "s1.group.dwc");
    CHECK(dwc["measured"] == 8193 + 512);
    CHECK(dwc["input_idle"] == 512);  // the bubbles arrive on its input: its neighbour's, not its own

    // The text report says it in one line a stage.
    const auto r = testsupport::run_cli("crosscheck --rtl-vcd " + vcd + " --map " + s.map + " --expected-dir " + s.sim);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("embed.relu: measured 8,706 cycles a frame, model 8,194 (ideal), +512 "
                                      "(+6.248%, +1.000 a pixel)"));

    // calibrate --rtl-vcd: the measured cycles become the stages' schedules, and estimate plays
    // them; the DWC waited on the ReLU's bubbles, so its figure is not its own and is left out.
    const std::string hw = s.dir.file("measured.yaml");
    auto c = testsupport::run_cli("calibrate --rtl-vcd " + vcd + " --rtl-map " + s.map + " --expected-dir " + s.sim +
                                  " --write-hw " + hw);
    INFO(c.out << c.err);
    REQUIRE(c.exit_code == 0);
    const std::string yaml = testsupport::slurp(hw);
    CHECK_THAT(yaml, Catch::Contains("interval: 8706"));
    CHECK_THAT(yaml, !Catch::Contains("s1.group.dwc"));
    CHECK_THAT(c.out, Catch::Contains("s1.group.dwc: left out: it waited 512 cycles a frame on its input"));
    c = testsupport::run_cli("estimate --hw " + hw + " --report " + s.dir.file("est.json"));
    REQUIRE(c.exit_code == 0);
    const auto est = nlohmann::json::parse(testsupport::slurp(s.dir.file("est.json")));
    for (const auto& st : est["stages"]) {
        if (st["name"] == "embed.relu") CHECK(st["cycles_per_frame"] == 8706);
        if (st["name"] == "s1.group.dwc") CHECK(st["cycles_per_frame"] == 8192);  // the base's, as written
    }
}

TEST_CASE("rtl: random TVALID/TREADY stalls shift the cycles, never the bits") {
    if (harness("plain").empty()) {
        WARN("skipped: cmake found no verilator (apt-get install verilator)");
        return;
    }
    Setup s("rtl-relu-dwc-stalls");
    for (const char* seed : {"3", "11"}) {
        const auto j = s.crosscheck(s.trace("plain", std::string("stall") + seed,
                                            std::string("--seed ") + seed + " --in-stall 0.3 --out-stall 0.4"));
        INFO("seed " << seed);
        CHECK(j["identical"] == true);
        CHECK(j["streams_identical"] == 6);
        const auto& relu = stage(j, "embed.relu");
        CHECK(relu["measured"].get<double>() > 8194);
        CHECK(relu["input_idle"].get<double>() > 0);      // the harness withheld TVALID
        // II 1 and nothing blocking its output: each edge its input was empty costs one edge.
        CHECK(relu["output_blocked"] == 0);
        CHECK(relu["measured"].get<double>() - 8194 == relu["input_idle"].get<double>());
        const auto& dwc = stage(j, "s1.group.dwc");
        CHECK(dwc["output_blocked"].get<double>() > 0);  // and TREADY
    }
    // A trace with stalls measures its testbench too: calibrate leaves such stages out.
    const std::string hw = s.dir.file("measured.yaml");
    const auto c = testsupport::run_cli("calibrate --rtl-vcd " + s.dir.file("stall3.vcd") + " --rtl-map " + s.map +
                                        " --expected-dir " + s.sim + " --write-hw " + hw);
    CHECK(c.exit_code == 2);
    CHECK_THAT(c.err, Catch::Contains("no stage measured"));
    CHECK_FALSE(std::filesystem::exists(hw));
}

TEST_CASE("rtl: Icarus Verilog's VCD of the same design gives the same bits and cycles") {
#ifndef HLS4PC_RTL_ICARUS_VVP
    WARN("skipped: cmake found no iverilog/vvp (apt-get install iverilog)");
#else
    // Icarus writes another VCD: scopes under tb, `reg`s beside `wire`s, a 1024-bit reg (the
    // file name), 1 ps timescale, and inputs that change in the rising edge's own time step.
    Setup s("rtl-relu-dwc-icarus");
    const std::string vcd = s.dir.file("icarus.vcd");
    const std::string run = std::string(HLS4PC_RTL_ICARUS_VVP) + " +in=" + s.in + " +words=16384 +vcd=" + vcd + " > " +
                            s.dir.file("icarus.log");
    REQUIRE(std::system(run.c_str()) == 0);
    std::ofstream(s.map) << "clock: tb.clk\nreset: tb.rst\nstreams:\n"
                            "  - {name: 004_embed.requant_out0, tdata: tb.in_tdata, tvalid: tb.in_tvalid, tready: tb.in_tready}\n"
                            "  - {name: 005_embed.relu_out0, tdata: tb.dut.relu_tdata, tvalid: tb.dut.relu_tvalid, "
                            "tready: tb.dut.relu_tready}\n"
                            "  - {name: 006_s1.group.dwc_out0, tdata: tb.dut.out_tdata, tvalid: tb.dut.out_tvalid, "
                            "tready: tb.dut.out_tready}\n";
    const auto j = s.crosscheck(vcd);
    CHECK(j["identical"] == true);
    CHECK(j["streams_identical"] == 6);
    CHECK(j["trace"]["timescale"] == "1ps");
    CHECK(stage(j, "embed.relu")["measured"] == 8194);
    CHECK(stage(j, "s1.group.dwc")["measured"] == 8193);
#endif
}
