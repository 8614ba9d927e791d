// The HTML report's charts over time: a Gantt chart of the stages (a bar a frame, from its
// first read to its last write) and the occupancy of the fullest FIFOs.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace hls4pc::report::html {

// A run report's stages[].frames[] {start, end} (SystemC); an estimate's stages'
// first_out_cycle..last_out_cycle of its one frame. Empty when the report has neither.
std::string gantt_svg(const nlohmann::json& report);

// fifos[].occupancy {bin_cycles, max_words} of a SystemC run: the `count` FIFOs that came
// closest to their depth (the most words, for unbounded ones), each against its depth.
std::string occupancy_svg(const nlohmann::json& report, std::size_t count = 6);

}  // namespace hls4pc::report::html
