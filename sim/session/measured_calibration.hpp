// `calibrate --utilization FILE.rpt` / `--finn-json FILE.json`: post-synthesis measurements
// matched to stages, as the modules resources::fit_modules fits (docs/calibrate.md,
// "Measured reports").
//
// Vivado's hierarchical table (io::read_utilization_report): the rows of an exported HLS
// project's stage functions (export-hls --project names them stage_<ident>, ident = the
// stage name with '.' -> '_') — instances `stage_<ident>_U0` (a DATAFLOW region) or
// `grp_stage_<ident>_fu_<n>`, at any depth (under hls4pc_top's instance, a block design's
// wrapper...) — are the graph's stages; a `--map INSTANCE=STAGE` (the instance's name or
// its '/'-path) wins, the Module column's `..._stage_<ident>` is the last resort. Rows inside
// a matched row are part of it. Rows whose module is a FIFO (`fifo_w<W>_d<D>_*`,
// `start_for_*`, FINN's StreamingFIFO) are recorded as FIFOs, compared, not fitted.
//
// FINN's JSON (io::read_finn_post_synth): a node is the stage a `--map NODE=STAGE` names,
// else its entry in the sidecar `<file without .json>_params.yaml` — a stage name, or a kind
// and its calibrate parameters as a csynth sidecar has them — else the stage named like it.
// StreamingFIFO nodes are FIFOs; other nodes are skipped with a warning.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "resources/calibrate.hpp"
#include "resources/resource_model_of.hpp"
#include "resources/resources.hpp"

namespace hls4pc::session {

struct MeasuredReportOptions {
    std::vector<std::string> utilization;  // report_utilization -hierarchical text reports
    std::vector<std::string> finn_json;    // FINN post_synth_resources.json files
    std::vector<std::string> maps;         // "INSTANCE=STAGE" / "NODE=STAGE"
    std::string hw;                        // the graph's hw config, for messages
};

struct MeasuredFifo {
    std::string file;
    int line = 0;
    std::string name;    // the instance path or FINN node
    std::string module;  // "" for FINN
    std::optional<std::uint64_t> width_bits, depth;  // from fifo_w<W>_d<D>
    resources::Resources measured;
    std::array<bool, resources::Resources::kCount> known{};
    std::optional<resources::FifoEstimate> model;  // the FIFO model of that shape (resources/fifo.cpp)
};

struct MeasuredTotal {  // a design's own figures: the table's first row, FINN's "(top)"
    std::string file, name;
    resources::Resources measured;
    std::array<bool, resources::Resources::kCount> known{};
};

struct MeasuredReports {
    std::vector<resources::CalibrationModule> modules;  // matched stages, reports in the order given
    std::vector<MeasuredFifo> fifos;
    std::vector<MeasuredTotal> totals;
    std::vector<std::string> skipped;   // "file:line: why" (FINN nodes nothing maps)
    std::vector<std::string> warnings;  // unused --map, URAM, sidecar entries naming no node
};

// InputError (exit 2) naming the file, line and value for: every reader error, a --map
// without '=' or naming no stage, a utilization report in which no row matches a stage, two
// rows (or nodes) for one stage, a bad sidecar entry (an unknown stage, kind or parameter).
MeasuredReports read_measured_reports(const graph::Graph& g, const resources::ResourceModel& m,
                                      const MeasuredReportOptions& o);

// The stage ident an instance name carries: "stage_s1_group_U0", "grp_stage_s1_group_fu_120"
// and "stage_s1_group" -> "s1_group"; "" for other names.
std::string stage_ident_of_instance(const std::string& instance);

// The sidecar of a FINN JSON: "post_synth_resources.json" -> "post_synth_resources_params.yaml".
std::string finn_sidecar_of(const std::string& json);

}  // namespace hls4pc::session
