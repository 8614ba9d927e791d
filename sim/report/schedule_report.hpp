// The schedule part of `estimate` and `run` reports: each stage's cycles under its schedule
// source beside the ideal, and for the stages furthest from the ideal the loop responsible
// and the change that would close the gap (docs/schedules.md).
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "timing/estimate.hpp"

namespace hls4pc::report {

// stages[].loops[] rows: {name, hls_name, level, trip_count, entries, pipelined, pipelined_reason,
// ii, ii_reason, iteration_latency, cycles, cycles_ideal, from_report}.
nlohmann::json loops_json(const timing::LoopSchedule& s);
// The loop of a stage that adds the most cycles over its ideal, and what would remove them:
// "`scan` (Loop 5.2.1) not pipelined (...), 5-cycle iterations; PIPELINE II=1 would reach II 2 (...)".
std::string schedule_cause(const timing::StageEstimate& s);
// The frame under the chosen schedules beside the ideal one, and the (up to) five stages of
// the largest ratio with their cause.
void print_schedule_causes(std::ostream& o, const timing::Estimate& e, std::size_t top = 5);
// "as-written (Vivado HLS 2019.2)", "ideal", "report", or "mixed: ..." over the stages.
std::string schedule_summary(const timing::Estimate& e, const graph::Graph& g);

}  // namespace hls4pc::report
