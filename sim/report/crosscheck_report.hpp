// How a comparison is shown: human lines, or a JSON object for scripts — of one stream, or
// of two dump directories (a line a stream, the place to look first).
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "check/dump_compare.hpp"
#include "check/stream_compare.hpp"
#include "fixed/format.hpp"

namespace hls4pc::report {

// The `schema` key of crosscheck --json (docs/crosscheck.md).
inline constexpr const char* kCrosscheckSchema = "hls4pc-sim/crosscheck/1";

void print_stream_comparison(std::ostream& out, const check::StreamComparison& c,
                             const fx::Format& lane_format, int lanes);
nlohmann::json stream_comparison_json(const check::StreamComparison& c, const fx::Format& lane_format,
                                      int lanes);
// `result_line`: end with "result: IDENTICAL/DIFFERENT" (the RTL report has its own).
void print_dump_comparison(std::ostream& out, const check::DumpComparison& c, bool result_line = true);
nlohmann::json dump_comparison_json(const check::DumpComparison& c);
// "0x1f (-0.125)": a lane's bits in hex and its value in the lane format.
std::string lane_text(std::uint64_t bits, const fx::Format& lane_format);

}  // namespace hls4pc::report
