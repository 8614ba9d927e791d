// CLI11 validators whose messages quote the value as typed ("--max-util: got '0', expected
// a fraction in (0, 1]"), where a check after parsing could only re-print the double
// ("0.000000").
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>

namespace hls4pc::app {

inline CLI::Validator number_check(std::function<bool(double)> ok, const std::string& expected) {
    return CLI::Validator(
        [ok, expected](std::string& v) {
            char* end = nullptr;
            const double d = v.empty() ? NAN : std::strtod(v.c_str(), &end);
            if (end && *end == '\0' && std::isfinite(d) && ok(d)) return std::string();
            return "got '" + v + "', expected " + expected;
        },
        expected);
}

inline CLI::Validator positive_number() {
    return number_check([](double d) { return d > 0; }, "a positive number");
}

inline CLI::Validator fraction_up_to_1() {
    return number_check([](double d) { return d > 0 && d <= 1; }, "a fraction in (0, 1]");
}

}  // namespace hls4pc::app
