// How fold writes figures in its log and in the comments of the folded config.
#pragma once

#include <string>
#include <vector>

#include "dse/fold_problem.hpp"

namespace hls4pc::dse {

std::string amount_text(double v);  // a whole count, "158,712" (resources::count_text)
std::string rate_text(double v);    // one decimal: "90.5"
// "a, b, c and 2 more" (at most `at_most` names).
std::string names_text(const std::vector<std::string>& names, std::size_t at_most = 1000);
// "<cycles> cycles, <LUT> LUT, ... DSP (fits)" or "(over: lut, bram18)".
std::string eval_text(const FoldEval& e);

}  // namespace hls4pc::dse
