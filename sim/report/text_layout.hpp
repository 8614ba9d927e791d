// Text-report helpers shared by the reports: lines wrapped for a 100-column terminal, and
// numbers as people read them (rates without exponents, counts without ".0").
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace hls4pc::report {

// The width every text report is laid out for (docs/run-report.md).
constexpr std::size_t kTextWidth = 100;

// `text` as lines of at most `width` columns, broken at spaces: the first starts with
// `first`, the rest with `indent`; each line ends with "\n". A word longer than a line
// stays whole on its own line.
std::string wrap(const std::string& text, const std::string& first, const std::string& indent,
                 std::size_t width = kTextWidth);

// A rate (samples/s, GOPS) to 4 significant digits, never in exponent form: 990.0, 179.7,
// 35.21, 2.984, 0.04521; 12346 above 10,000.
std::string rate_text(double v);

// A fraction as a percentage with `decimals` decimals: 0.8512 -> "85.1%".
std::string percent_text(double fraction, int decimals = 1);

// 556547 -> "556,547"; fractional values keep `decimals` digits ("n/a" when not finite).
std::string grouped(double v, int decimals = 0);

// A figure that counts whole things (cycles, LUTs): a JSON integer when it is one, so
// scripts and `jq` see 556547, not 556547.0; a fractional value (a mean) stays a double.
nlohmann::json count_json(double v);

}  // namespace hls4pc::report
