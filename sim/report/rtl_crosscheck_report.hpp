// How an RTL trace's cross-check is shown (crosscheck --rtl-vcd): the bits as the dump
// directories' comparison shows them, then the cycles — a line a stream and frame, a line a
// stage ("embed.relu: measured 8,194 cycles a frame, model 8,194, +0.000%").
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "check/rtl_crosscheck.hpp"

namespace hls4pc::report {

void print_rtl_crosscheck(std::ostream& out, const check::RtlCrosscheck& c);
nlohmann::json rtl_crosscheck_json(const check::RtlCrosscheck& c);
// "embed.relu: measured 8,194 cycles a frame, model 8,192 (as-written), +2 (+0.024%, +0.004 a pixel)".
std::string rtl_stage_line(const check::RtlStageTiming& s);

}  // namespace hls4pc::report
