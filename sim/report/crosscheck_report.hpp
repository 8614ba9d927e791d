// How a stream comparison is shown: a few human lines, or a JSON object for scripts.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "check/stream_compare.hpp"
#include "fixed/format.hpp"

namespace hls4pc::report {

void print_stream_comparison(std::ostream& out, const check::StreamComparison& c,
                             const fx::Format& lane_format, int lanes);
nlohmann::json stream_comparison_json(const check::StreamComparison& c, const fx::Format& lane_format,
                                      int lanes);
// "0x1f (-0.125)": a lane's bits in hex and its value in the lane format.
std::string lane_text(std::uint64_t bits, const fx::Format& lane_format);

}  // namespace hls4pc::report
