// `hls4pc-sim run --vcd` end to end: the trace obeys IEEE 1364's VCD rules (the tests'
// strict reader, support/vcd_check.hpp), says what the run report says, and GTKWave's
// own reader (vcd2fst, then fst2vcd) gives the same waveforms back.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/pipeline_fixtures.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "support/vcd_check.hpp"
#include "support/vcd_round_trip.hpp"

using testsupport::run_cli;
using testsupport::ScratchDir;
namespace vcd = testsupport::vcd;
using Catch::Matchers::Contains;

namespace {

// A stage or FIFO name as the trace's reference (docs/pipeline.md): characters other than
// letters, digits and '_' become '_', and a leading digit gets a '_'.
std::string reference(const std::string& name) {
    std::string r = name;
    for (char& c : r)
        if (!std::isalnum((unsigned char)c) && c != '_') c = '_';
    return !r.empty() && std::isdigit((unsigned char)r[0]) ? "_" + r : r;
}

std::string cli_version() {
    std::string v = run_cli("--version").out;
    while (!v.empty() && (v.back() == '\n' || v.back() == '\r')) v.pop_back();
    return v;
}

vcd::Trace read_strict(const std::string& path) {
    std::vector<std::string> errors;
    const vcd::Trace t = vcd::parse(testsupport::slurp(path), errors, true);
    CHECK(vcd::errors_text(errors) == "");
    CHECK(vcd::errors_text(vcd::check_header(t, cli_version(), 3600)) == "");
    return t;
}

// vcd2fst and fst2vcd: the read-back has the same variables and the same values.
void check_round_trip(const std::string& path, const vcd::Trace& t, const ScratchDir& dir, bool clock) {
    if (!vcd::has_gtkwave_tools()) {
        WARN("GTKWave round trip skipped: vcd2fst/fst2vcd not installed (Debian package gtkwave; "
             ".ci/install-deps.sh installs it)");
        return;
    }
    testsupport::check_gtkwave_round_trip(path, t, dir.file("round-trip"), clock);
}

}  // namespace

TEST_CASE("run --vcd on the defaults: an IEEE 1364 trace of the report's cycles, read back by GTKWave",
          "[app][run][vcd]") {
    ScratchDir dir("vcd-cli");
    const std::string report = dir.file("run.json"), trace = dir.file("run.vcd");
    auto r = run_cli("run --synthetic --frames 2 --no-fifo-search --report " + report + " --vcd " + trace);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(testsupport::slurp(report));
    const vcd::Trace t = read_strict(trace);

    // The ZC706 configs' 100 MHz: a time step is a cycle; no clock unless asked for.
    CHECK(t.timescale == "10 ns");
    CHECK_FALSE(t.find("pipeline.clk"));
    std::string comments;
    for (const auto& c : t.comments) comments += c + "\n";
    CHECK_THAT(comments, Contains("one time unit (10 ns) is one clock cycle") && Contains("no clk variable"));
    CHECK_THAT(comments, Contains("0 idle, 1 busy, 2 stalled on input, 3 stalled on output, 4 done"));

    // Every stage's state: the time the trace spends in each is the report's cycles. The
    // trace ends one cycle after the run's last.
    REQUIRE(t.vars.size() == j["stages"].size() + j["fifos"].size());
    const auto& s0 = j["stages"][0];
    const std::uint64_t end = s0["busy_cycles"].get<std::uint64_t>() + s0["stall_in_cycles"].get<std::uint64_t>() +
                              s0["stall_out_cycles"].get<std::uint64_t>() + s0["idle_cycles"].get<std::uint64_t>();
    CHECK(t.times.back() == end + 1);
    for (const auto& s : j["stages"]) {
        const std::string name = s["name"];
        INFO("stage " << name);
        const vcd::Var* v = t.find("pipeline.stages." + reference(name));
        REQUIRE(v);
        CHECK(v->size == 3);
        std::uint64_t in_state[5] = {};
        for (std::size_t k = 0; k < v->changes.size(); ++k) {
            REQUIRE(v->changes[k].second <= 4);
            const std::uint64_t from = std::min(v->changes[k].first, end);
            const std::uint64_t until = k + 1 < v->changes.size() ? std::min(v->changes[k + 1].first, end) : end;
            in_state[v->changes[k].second] += until - from;
        }
        CHECK(in_state[1] == s["busy_cycles"].get<std::uint64_t>());
        CHECK(in_state[2] == s["stall_in_cycles"].get<std::uint64_t>());
        CHECK(in_state[3] == s["stall_out_cycles"].get<std::uint64_t>());
        CHECK(in_state[0] + in_state[4] == s["idle_cycles"].get<std::uint64_t>());
        CHECK(v->changes.back().second == 4);  // done at the end
    }
    // Every FIFO's occupancy, the most it held in each cycle: its maximum is the report's.
    for (const auto& f : j["fifos"]) {
        const std::string name = f["name"];
        INFO("FIFO " << name);
        const vcd::Var* v = t.find("pipeline.fifos." + reference(name));
        REQUIRE(v);
        std::uint64_t max = 0;
        for (const auto& [time, value] : v->changes) max = std::max(max, value);
        CHECK(max == f["max_occupancy"].get<std::uint64_t>());
        CHECK(v->changes.back().second == 0);  // drained
    }
    check_round_trip(trace, t, dir, false);
}

TEST_CASE("run --vcd --vcd-clock: a clk that rises every cycle, the values changing on its edges",
          "[app][run][vcd]") {
    ScratchDir dir("vcd-clock-cli");
    const std::string model = testsupport::write_text(dir, "model.yaml", testsupport::tiny_model_yaml());
    const std::string hw = testsupport::write_text(dir, "hw.yaml", testsupport::tiny_hw_yaml());
    const std::string report = dir.file("run.json"), trace = dir.file("run.vcd");
    auto r = run_cli("run --synthetic --frames 2 --no-fifo-search --model " + model + " --hw " + hw + " --report " +
                     report + " --vcd " + trace + " --vcd-clock");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(testsupport::slurp(report));
    const vcd::Trace t = read_strict(trace);
    CHECK(t.timescale == "1 ns");  // 10 ns cycles, the falling edge at 5 ns
    CHECK(vcd::check_clock(t, "pipeline.clk") == "");
    const auto& s0 = j["stages"][0];
    const std::uint64_t cycles = s0["busy_cycles"].get<std::uint64_t>() + s0["stall_in_cycles"].get<std::uint64_t>() +
                                 s0["stall_out_cycles"].get<std::uint64_t>() + s0["idle_cycles"].get<std::uint64_t>();
    CHECK(t.times.back() == 10 * (cycles + 1));  // one cycle past the run's last
    CHECK(t.find("pipeline.clk")->changes.size() == 2 * (cycles + 1) + 1);
    check_round_trip(trace, t, dir, true);

    r = run_cli("run --synthetic --frames 1 --vcd-clock");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--vcd-clock") && Contains("no --vcd"));
}
