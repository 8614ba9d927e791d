// `estimate --write-csynth DIR`: a stage's timed loops (timing::StageEstimate, under its
// schedule) as the csynth.xml a synthesis of that stage would write (io::HlsModuleReport,
// written by io::write_csynth_xml in the layout of the stage's tool). `calibrate --csynth
// DIR --write-hw` reads such files back into `schedule: report` entries; the round trip
// gives the same cycles (docs/calibrate.md, "Schedules from synthesis reports").
//
// Per stage: module = TopModelName = csynth_module_name(stage), part and target clock from
// the hw config, latency = interval = the stage's busy cycles a frame; its loops as a tree
// (loops HLS would not report — `vanished` — left out, their children taking their place),
// each with TripCount (the largest), Latency = one entry's cycles less the operator table's
// loop_entry_exit (a range when it varies with the parent's index), PipelineII and
// PipelineDepth (the iteration latency) when pipelined, else IterationLatency (a constant
// loop's Latency / trips; a varying loop's largest entry / trips: its body and children).
#pragma once

#include <string>

#include "graph/graph.hpp"
#include "io/hls_report.hpp"
#include "timing/estimate.hpp"
#include "util/staged_directory.hpp"

namespace hls4pc::hls {

inline constexpr const char* kCsynthManifest = "csynth_manifest.json";
inline constexpr const char* kCsynthSchema = "hls4pc-sim/csynth/1";

// "s1.group" -> "s1_group" (c_identifier) and its report's file name "s1_group_csynth.xml".
std::string csynth_module_name(const std::string& stage_name);
std::string csynth_file_name(const std::string& stage_name);

io::ReportLayout report_layout(graph::HlsTool tool);

// The report of stage `i` of `g` (e = timing::estimate(g)); `part` is the device's part.
io::HlsModuleReport csynth_from_stage(const graph::Graph& g, const timing::Estimate& e, std::size_t i,
                                      const std::string& part);

// Every stage's report into `out` (the caller commits), and the manifest naming them.
void write_csynth_reports(StagedDirectory& out, const graph::Graph& g, const timing::Estimate& e,
                          const std::string& part);

}  // namespace hls4pc::hls
