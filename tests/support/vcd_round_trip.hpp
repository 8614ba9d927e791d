// A trace through GTKWave's own reader and writer (vcd2fst, then fst2vcd) and back: the
// read-back must parse and have the same variables, values, version and date.
#pragma once

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "support/vcd_check.hpp"

namespace testsupport {

// `work`: where the FST and the read-back go. The caller checks vcd::has_gtkwave_tools().
inline void check_gtkwave_round_trip(const std::string& path, const vcd::Trace& t, const std::string& work, bool clock) {
    std::string log;
    const std::string back = vcd::fst_round_trip(path, work, log);
    INFO(log);
    REQUIRE(!back.empty());
    std::vector<std::string> errors;
    const vcd::Trace r = vcd::parse(back, errors, false);
    CHECK(vcd::errors_text(errors) == "");
    CHECK(vcd::errors_text(vcd::compare(t, r)) == "");
    CHECK(r.version == t.version);
    CHECK(r.date == t.date);
    if (clock) CHECK(vcd::check_clock(r, "pipeline.clk") == "");
}

}  // namespace testsupport
