// The tests' strict VCD reader (support/vcd_check.hpp) rejects each rule broken: a reader
// that accepted anything would let the trace tests pass on anything.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "support/vcd_check.hpp"

namespace vcd = testsupport::vcd;
using Catch::Matchers::Contains;

namespace {

const char* kHeader =
    "$date December 18, 2026 03:18:51 UTC $end\n$version hls4pc-sim 0.1.0 $end\n$timescale 10 ns $end\n"
    "$scope module pipeline $end\n$var wire 8 ! f $end\n$var wire 1 \" clk $end\n$upscope $end\n"
    "$enddefinitions $end\n";

std::string errors_of(const std::string& text, bool strict = true) {
    std::vector<std::string> errors;
    vcd::parse(text, errors, strict);
    return vcd::errors_text(errors);
}

}  // namespace

TEST_CASE("strict VCD reader: a conforming trace passes, each broken rule is named", "[trace][vcd]") {
    const std::string good = std::string(kHeader) + "#0\n$dumpvars\nb0 !\n1\"\n$end\n#1\n0\"\n#2\nb101 !\n1\"\n";
    CHECK(errors_of(good) == "");
    std::vector<std::string> e;
    const vcd::Trace t = vcd::parse(good, e, true);
    CHECK(t.find("pipeline.f")->changes == std::vector<std::pair<std::uint64_t, std::uint64_t>>{{0, 0}, {2, 5}});
    CHECK(t.date_utc == 1797563931);  // 2026-12-18 03:18:51 UTC

    auto with = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        const auto at = s.find(from);
        REQUIRE(at != std::string::npos);
        return s.replace(at, from.size(), to);
    };
    struct Case {
        std::string text, error;
    };
    const std::vector<Case> cases = {
        {with("10 ns", "10000 ps"), "is not 1, 10 or 100"},
        {with("10 ns", "10ns"), "number and unit not separated"},
        {with("10 ns", "5 ns"), "is not 1, 10 or 100"},
        {with("December 18, 2026 03:18:51 UTC", "hls4pc-sim"), "is not a date"},
        {with("$version hls4pc-sim 0.1.0 $end\n", ""), "each once"},
        {with("#0\n$dumpvars\nb0 !\n1\"\n$end\n", "#0\nb0 !\n1\"\n"), "no $dumpvars"},
        {with("b0 !\n1\"\n$end", "b0 !\n$end"), "clk: no value in $dumpvars"},
        {with("#0\n$dumpvars", "#1\n$dumpvars"), "the first timestamp is #1"},
        {with("#2\nb101 !\n", "#2\nb101 !\nb110 !\n"), "two values at #2"},
        {with("#2\nb101 !\n", "#2\nb0 !\n"), "to the value it has"},
        {with("#2\n", "#1\n"), "times must increase"},
        {with("#1\n0\"", "#1\n$dumpvars\n0\"\n$end"), "only one $dumpvars"},
        {with("b101 !", "b101010101 !"), "binary digits"},
        {with("b101 !", "bx01 !"), "binary digits"},
        {with("b101 !", "b101 ?"), "undeclared identifier"},
        {with("$var wire 8 ! f $end", "$var wire 8 ! f.g $end"), "not a simple identifier"},
        {with("$var wire 8 ! f $end", "$var wire 8 ! f [7:0] $end"), "not 'type size id reference'"},
        {with("$var wire 8 ! f $end", "$var logic 8 ! f $end"), "$var type 'logic'"},
        {with("$var wire 1 \" clk $end", "$var wire 1 ! clk $end"), "shared"},
        {with("$upscope $end\n$enddefinitions", "$enddefinitions"), "$scope without $upscope"},
        {with("0\"", "0!"), "scalar value for the 8-bit"},
        {with("#2\nb101 !\n", "#2\nr1.5 !\n"), "unexpected 'r1.5'"},
    };
    for (const auto& c : cases) {
        INFO(c.text);
        CHECK_THAT(errors_of(c.text), Contains(c.error));
    }

    // Lenient (other writers: fst2vcd): "10ns", zero-padded vectors, repeats; still readable.
    CHECK(errors_of(with("10 ns", "10ns"), false) == "");
    CHECK(errors_of(with("#2\nb101 !\n", "#2\nb00000101 !\nb00000101 !\n"), false) == "");

    // The clock rules.
    const vcd::Trace c = vcd::parse(good, e, true);
    CHECK(vcd::check_clock(c, "pipeline.clk") == "");
    const vcd::Trace gap = vcd::parse(good + "#4\n0\"\n", e, false);
    CHECK_THAT(vcd::check_clock(gap, "pipeline.clk"), Contains("edge 3 at #4"));
    const vcd::Trace between = vcd::parse(with("#2\nb101 !\n1\"\n", "#2\nb101 !\n1\"\n#3\nb1 !\n0\"\n#4\n1\"\n"), e, false);
    CHECK_THAT(vcd::check_clock(between, "pipeline.clk"), Contains("pipeline.f changes at #3, between edges"));
}
