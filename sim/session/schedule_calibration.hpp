// `calibrate --csynth DIR --write-hw OUT.yaml`: synthesis (csynth.xml) and co-simulation
// (<top>_cosim.rpt) reports matched to the stages of a graph and turned into the
// `latency.<stage>: {schedule: report, report: {...}}` entries of a hw config that has the
// input config as its `base:` (docs/calibrate.md, "Schedules from synthesis reports").
//
// Matching a report's module to a stage: a `--map MODULE=STAGE` first, else the module's
// name equals the stage's C identifier ('.' -> '_', export/hls_export.hpp c_identifier),
// case-insensitively, an optional `_top` suffix ignored. Every top module must match; a Vitis
// HLS csynth.xml's other modules (<ModuleInformation>) are used for a stage no top matched
// and ignored when they match nothing.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "graph/schedule.hpp"
#include "io/hls_report.hpp"

namespace hls4pc::session {

struct ScheduleCalibrationOptions {
    std::string csynth_dir;               // searched recursively (io::find_csynth_reports)
    std::vector<std::string> cosim;       // <top>_cosim.rpt files
    std::vector<std::string> maps;        // "MODULE=STAGE"
    // An RTL trace (calibrate --rtl-vcd): each stage the trace measures whole frames of,
    // never waiting on its neighbours, gets its measured cycles a frame as a cosim interval.
    std::string rtl_vcd, rtl_map, rtl_expected_dir, rtl_clock;
    std::string relative_to;              // report paths are recorded relative to this directory when possible
};

struct StageReport {
    std::string stage;                    // the graph's stage name
    graph::ReportedSchedule schedule;     // what the hw config records (paths as recorded)
    std::string csynth_file, cosim_file;  // as found ("" = none; an RTL trace is a cosim_file)
    std::string how;                      // "name", "--map", "sub-module of <file>"
};

struct ScheduleCalibration {
    std::vector<std::string> csynth_files;  // every report read, sorted
    std::vector<StageReport> stages;        // in the graph's stage order
    std::vector<std::string> warnings;      // loops left out, sub-modules ignored
};

// InputError (exit 2) naming the file and element or option for: a missing directory or
// report, a malformed report, a top module matching no stage, two reports for one stage, a
// report without any latency figure, a failed or empty cosim run, a bad or unknown --map.
ScheduleCalibration calibrate_schedules(const graph::Graph& g, const ScheduleCalibrationOptions& o);

// `path` as a file in `dir` names it: relative when the two share a top-level folder, else
// absolute (how OUT records its base and the reports).
std::string config_path(const std::string& path, const std::string& dir);

// `--map MODULE=STAGE` options (calibrate --write-hw, --utilization, --finn-json), checked
// against the graph when made: InputError for one without '=', a stage the graph has not,
// a module mapped to two stages. Modules are compared case-insensitively.
class ModuleMaps {
public:
    ModuleMaps(const graph::Graph& g, const std::vector<std::string>& maps);
    // The stage `module` is mapped to, "" if none; a map found counts as used.
    std::string find(const std::string& module);
    // "module=STAGE" of every map find() never returned (a warning: a typo in a name).
    std::vector<std::string> unused() const;

private:
    std::map<std::string, std::string> stage_of_;  // lower(module) -> stage
    std::map<std::string, bool> used_;
};

// The stage a module name matches by the naming rule (no --map), or "".
std::string stage_of_module(const graph::Graph& g, const std::string& module);

// The tool whose loop names the reports use (Vitis HLS names unlabeled loops
// VITIS_LOOP_<line>_<n>, Vivado HLS "Loop 1.2"): nullopt when no report states one, and
// `mixed` set when they disagree.
std::optional<graph::HlsTool> reports_tool(const ScheduleCalibration& c, bool* mixed = nullptr);

// The hw config text: a comment header (`header_lines`, each written as "# ..."), `base:`,
// `hls_tool:` when given (the reports' tool, so the model names its loops as they do) and
// `latency:` with one `{schedule: report, report: {...}}` a matched stage.
std::string calibrated_hw_yaml(const ScheduleCalibration& c, const std::string& base,
                               const std::vector<std::string>& header_lines,
                               std::optional<graph::HlsTool> hls_tool = std::nullopt);

}  // namespace hls4pc::session
