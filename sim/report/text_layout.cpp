#include "report/text_layout.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace hls4pc::report {

std::string wrap(const std::string& text, const std::string& first, const std::string& indent, std::size_t width) {
    std::istringstream words(text);
    std::string out, line = first, w;
    bool empty = true;  // nothing after the prefix yet
    while (words >> w) {
        if (!empty && line.size() + 1 + w.size() > width) {
            out += line + "\n";
            line = indent;
            empty = true;
        }
        line += (empty ? "" : " ") + w;
        empty = false;
    }
    return out + line + "\n";
}

std::string percent_text(double fraction, int decimals) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f%%", decimals, 100 * fraction);
    return b;
}

std::string rate_text(double v) {
    if (!std::isfinite(v)) return v > 0 ? "inf" : "-";
    const double a = std::fabs(v);
    // Decimals for 4 significant digits; none past 10,000, at most 6 for tiny rates.
    int decimals = a > 0 ? 3 - (int)std::floor(std::log10(a)) : 1;
    decimals = std::max(0, std::min(6, decimals));
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

nlohmann::json count_json(double v) {
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9e15) return (long long)v;
    return v;
}

std::string grouped(double v, int decimals) {
    if (!std::isfinite(v)) return "n/a";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::fabs(v));
    std::string digits = buf, frac;
    if (const auto dot = digits.find('.'); dot != std::string::npos) {
        frac = digits.substr(dot);
        digits.resize(dot);
    }
    std::string out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return (v < 0 && (out != "0" || frac.find_first_not_of(".0") != std::string::npos) ? "-" : "") + out + frac;
}

}  // namespace hls4pc::report
