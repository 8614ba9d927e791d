// VcdWriter against IEEE 1364's VCD rules, read back by the tests' own strict reader
// (support/vcd_check.hpp) and by GTKWave's vcd2fst/fst2vcd when installed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "support/scratch.hpp"
#include "support/vcd_check.hpp"
#include "support/vcd_round_trip.hpp"
#include "systemc/sim_result.hpp"
#include "trace/vcd_writer.hpp"

using hls4pc::trace::VcdWriter;
namespace vcd = testsupport::vcd;
using Changes = std::vector<std::pair<std::uint64_t, std::uint64_t>>;

namespace {

vcd::Trace strict(const std::string& text) {
    std::vector<std::string> errors;
    vcd::Trace t = vcd::parse(text, errors, true);
    INFO(text.substr(0, 4000));
    CHECK(vcd::errors_text(errors) == "");
    CHECK(vcd::check_header(t, VcdWriter::version(), 60).empty());
    return t;
}

}  // namespace

TEST_CASE("VcdWriter: the time unit is a legal timescale, a cycle when the period is one", "[trace][vcd]") {
    struct Case {
        double mhz;
        bool clock;
        const char* timescale;
        std::uint64_t units_per_cycle;
    };
    for (const Case& c : {Case{100, false, "10 ns", 1}, Case{100, true, "1 ns", 10}, Case{200, false, "1 ns", 5},
                          Case{200, true, "100 ps", 50}, Case{250, false, "1 ns", 4}, Case{1, false, "1 us", 1},
                          Case{1, true, "100 ns", 10}, Case{0.01, false, "100 us", 1}, Case{1000, false, "1 ns", 1},
                          Case{1000 / 5.6, false, "100 ps", 56}, Case{300, false, "1 fs", 3333333},
                          Case{300, true, "1 fs", 3333333}, Case{1e-8, false, "100 s", 1}}) {
        INFO(c.mhz << " MHz, clock " << c.clock);
        VcdWriter w(c.mhz, c.clock);
        CHECK(w.timescale() == c.timescale);
        CHECK(w.units_per_cycle() == c.units_per_cycle);
        const int v = w.add_var("fifos", "f", 4);
        w.change(2, v, 3);
        w.end(4);
        const vcd::Trace t = strict(w.text());
        CHECK(t.timescale == c.timescale);
        CHECK(t.find("pipeline.fifos.f")->changes == Changes{{0, 0}, {2 * c.units_per_cycle, 3}});
        CHECK(t.times.back() == 4 * c.units_per_cycle);
        if (c.clock) CHECK(vcd::check_clock(t, "pipeline.clk") == "");
        const bool rounded = c.mhz == 300;
        CHECK((w.text().find("(rounded to a fs)") != std::string::npos) == rounded);
    }
    for (double bad : {0.0, -100.0, std::nan(""), 1e12}) CHECK_THROWS_AS(VcdWriter(bad), std::invalid_argument);
}

TEST_CASE("VcdWriter: $dumpvars at #0, one value per variable and timestamp, the last one wins", "[trace][vcd]") {
    VcdWriter w(100);
    w.comment("states: 0 idle, 1 busy");
    const int a = w.add_var("fifos", "in->s1.group", 32);
    const int b = w.add_var("stages", "s1.group", 3, 4);  // initial 4
    const int c = w.add_var("stages", "s1.group", 3);     // the same name: a suffix
    const int d = w.add_var("pipeline", "1bit", 1);
    w.change(0, a, 7);   // overrides the initial 0 at #0
    w.change(0, a, 5);   // last one wins
    w.change(0, c, 0);   // its initial value: no change
    w.change(3, b, 1);
    w.change(3, b, 2);
    w.change(3, a, 6);
    w.change(3, a, 5);   // back to the value shown: nothing at #3 for a
    w.change(5, c, 3);
    w.change(5, c, 0);   // #5 changes nothing: no timestamp
    w.change(9, d, 1);
    w.change(9, a, 5);   // a repeat
    w.change(10, b, 3);
    w.change(8, c, 1);   // c's last change was at 5: variables may interleave out of order
    CHECK_THROWS_AS(w.change(7, c, 2), std::logic_error);  // but not go back in time
    CHECK_THROWS_AS(w.end(9), std::logic_error);           // nor end before a change
    w.end(12);
    CHECK_THROWS_AS(w.change(11, a, 1), std::logic_error);
    CHECK_THROWS_AS(w.change(12, b, 8), std::logic_error);  // 4 bits into 3
    CHECK_THROWS_AS(w.add_var("x", "y", 8), std::logic_error);
    CHECK_THROWS_AS(w.comment("a $end b"), std::logic_error);

    const std::string text = w.text();
    const vcd::Trace t = strict(text);
    CHECK(t.timescale == "10 ns");
    CHECK(t.times == std::vector<std::uint64_t>{0, 3, 8, 9, 10, 12});
    REQUIRE(t.vars.size() == 4);
    CHECK(t.vars[0].path == "pipeline.fifos.in__s1_group");
    CHECK(t.vars[1].path == "pipeline.stages.s1_group");
    CHECK(t.vars[2].path == "pipeline.stages.s1_group_2");
    CHECK(t.vars[3].path == "pipeline._1bit");
    CHECK(t.vars[0].size == 32);
    CHECK(t.vars[3].size == 1);
    CHECK(t.vars[0].changes == Changes{{0, 5}});
    CHECK(t.vars[1].changes == Changes{{0, 4}, {3, 2}, {10, 3}});
    CHECK(t.vars[2].changes == Changes{{0, 0}, {8, 1}});
    CHECK(t.vars[3].changes == Changes{{0, 0}, {9, 1}});
    CHECK(std::find(t.comments.begin(), t.comments.end(), "states: 0 idle, 1 busy") != t.comments.end());
    CHECK_THAT(text, Catch::Matchers::Contains("one time unit (10 ns) is one clock cycle; no clk variable"));
    CHECK(text.find("\n#0\n$dumpvars\n") != std::string::npos);
    CHECK(text.find("\n#9\n1$\n") != std::string::npos);  // a 1-bit value is scalar: "1<id>"
}

TEST_CASE("VcdWriter: a clock rises at every cycle and falls half a period later", "[trace][vcd]") {
    VcdWriter w(100, true);
    const int a = w.add_var("fifos", "f", 8);
    const int clk = w.add_var("pipeline", "clk", 1);  // the clock's name is taken: a suffix
    w.change(0, a, 1);
    w.change(2, a, 2);
    w.change(2, clk, 1);
    w.change(7, a, 0);
    w.end(9);
    const vcd::Trace t = strict(w.text());
    CHECK(t.timescale == "1 ns");
    CHECK(vcd::check_clock(t, "pipeline.clk") == "");
    const vcd::Var* clock = t.find("pipeline.clk");
    REQUIRE(clock);
    CHECK(clock->changes.size() == 2 * 9 + 1);  // 9 cycles and the end's rising edge
    CHECK(clock->changes[1] == std::make_pair<std::uint64_t, std::uint64_t>(5, 0));
    CHECK(t.times.back() == 90);
    CHECK(t.find("pipeline.fifos.f")->changes == Changes{{0, 1}, {20, 2}, {70, 0}});
    CHECK(t.find("pipeline.clk_")->changes == Changes{{0, 0}, {20, 1}});

    // A period that is not a legal timescale: the clock in fs, the edges where they belong.
    VcdWriter odd(300, true);
    odd.add_var("fifos", "f", 8);
    odd.end(3);
    const vcd::Trace o = strict(odd.text());
    CHECK(vcd::check_clock(o, "pipeline.clk") == "");
    CHECK(o.find("pipeline.clk")->changes[1].first == 1666666);
    CHECK(o.times.back() == 3 * 3333333);
}

TEST_CASE("VcdWriter: names are identifiers, identifier codes unique past one character", "[trace][vcd]") {
    VcdWriter w(100);
    std::vector<int> ids;
    for (int i = 0; i < 300; ++i) ids.push_back(w.add_var(i % 2 ? "stages" : "fifos", "v" + std::to_string(i) + "[3].x", 9));
    w.add_var("a b", "9 lives", 4);
    for (int i = 0; i < 300; ++i) w.change((std::uint64_t)i, ids[(std::size_t)i], (std::uint64_t)i + 1);
    const vcd::Trace t = strict(w.text());
    REQUIRE(t.vars.size() == 301);
    CHECK(t.find("pipeline.fifos.v0_3__x"));
    CHECK(t.find("pipeline.a_b._9_lives"));
    CHECK(t.find("pipeline.stages.v299_3__x")->changes == Changes{{0, 0}, {299, 300}});
}

TEST_CASE("docs/gtkwave/stage_states.txt: the stage-state codes' names", "[trace][vcd]") {
    std::ifstream in(std::string(HLS4PC_SOURCE_DIR) + "/docs/gtkwave/stage_states.txt");
    REQUIRE(in);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);)
        if (!l.empty() && l[0] != '#') lines.push_back(l);
    std::vector<std::string> expected;
    for (int s = 0; s <= (int)hls4pc::systemc::StageState::Done; ++s)
        expected.push_back(std::to_string(s) + " " + hls4pc::systemc::to_string((hls4pc::systemc::StageState)s));
    CHECK(lines == expected);
}

TEST_CASE("VcdWriter: GTKWave's vcd2fst reads the trace, fst2vcd gives the same waveforms back", "[trace][vcd]") {
    if (!vcd::has_gtkwave_tools()) {
        WARN("skipped: vcd2fst/fst2vcd not installed (Debian package gtkwave; .ci/install-deps.sh installs it)");
        return;
    }
    testsupport::ScratchDir dir("vcd-writer");
    for (bool clock : {false, true}) {
        INFO("clock " << clock);
        VcdWriter w(200, clock);
        const int a = w.add_var("fifos", "f", 32), s = w.add_var("stages", "s", 3, 2), one = w.add_var("x", "bit", 1);
        for (std::uint64_t c = 0; c < 500; ++c) {
            w.change(c, a, (c * 7919) % 1000);
            if (c % 3 == 0) w.change(c, s, c % 5);
            if (c % 11 == 0) w.change(c, one, (c / 11) % 2);
        }
        w.end(510);
        const std::string path = dir.file(clock ? "clocked.vcd" : "plain.vcd");
        w.write(path);
        const vcd::Trace t = strict(vcd::read_file(path));
        testsupport::check_gtkwave_round_trip(path, t, dir.file(clock ? "clocked" : "plain"), clock);
    }
}
