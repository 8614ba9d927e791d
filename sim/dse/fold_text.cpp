#include "dse/fold_text.hpp"

#include <cmath>
#include <cstdio>

#include "resources/resources.hpp"

namespace hls4pc::dse {

std::string amount_text(double v) { return resources::count_text(v); }

std::string rate_text(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
}

std::string names_text(const std::vector<std::string>& names, std::size_t at_most) {
    std::string s;
    for (std::size_t i = 0; i < names.size() && i < at_most; ++i) s += (s.empty() ? "" : ", ") + names[i];
    if (names.size() > at_most) s += " and " + std::to_string(names.size() - at_most) + " more";
    return s;
}

std::string eval_text(const FoldEval& e) {
    const auto& t = e.resources.total;
    return std::to_string(e.cycles_per_frame) + " cycles, " + amount_text(t.lut) + " LUT, " + resources::count_text(t.bram18, true) +
           " BRAM18, " + amount_text(t.ff) + " FF, " + amount_text(t.lutram) + " LUTRAM, " + amount_text(t.dsp) +
           " DSP" + (e.fits ? " (fits)" : " (over: " + names_text(e.over) + ")");
}

}  // namespace hls4pc::dse
