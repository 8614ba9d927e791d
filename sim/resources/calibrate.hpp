// `calibrate`: fits resource-model coefficients (hw_config/resource_model.yaml) to Vivado HLS
// synthesis reports of single modules (docs/calibrate.md).
//
// Each report (csynth.xml or <module>_csynth.xml, read by io/hls_report.hpp) is one stage: its kind
// and parameters come from a sidecar YAML beside it (the report's name with "csynth.xml"
// replaced by "params.yaml": csynth.xml -> params.yaml, mvau_a_csynth.xml ->
// mvau_a_params.yaml), else from the top module's name (`relu_ch64_simd16`: the kind, then
// <key><integer> tokens). Per kind and resource (LUT, FF) the model is affine in a set of
// coefficients (the others held fixed); the features are taken from the stage's own
// resource model (model(c_j = 1) - model(all = 0)), so the fit uses the very formulas the
// estimates use. Non-negative least squares over the reports of that kind; coefficients
// whose feature columns the reports cannot separate (linearly dependent on earlier ones,
// in the schema's order, or more coefficients than reports) keep their values. Which
// coefficients a kind's LUT and FF fits move is its schema's `fit` (resources/<kind>.cpp;
// `hls4pc-sim info KIND` lists them); the parameters a report's stage takes are the kind's
// calibration_stage (sim/stages/<kind>.cpp, docs/calibrate.md).
// BRAM18 and DSP are structural (memory tiling, DSP tiles): compared, not fitted.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "resources/resources.hpp"

namespace hls4pc::resources {

struct CalibrationModule {
    std::string file;     // the report
    std::string name;     // its top module name, else the file name
    std::string kind;     // stage kind
    std::string source;   // where kind and parameters came from: the sidecar file or "module name"
    std::string params;   // the parameters, one line ("pe 4, simd 8, ...")
    graph::StageNode node;
    Resources measured;   // lut, ff, bram18, dsp (csynth reports no LUTRAM split)
    Resources before, after;  // the model's estimate with the old and the new coefficients
};

struct FittedCoefficient {
    std::string path;      // "mvau.base_lut"
    double before = 0, after = 0;
    bool fitted = false;   // false: kept (not separable in these reports)
};

struct CalibrationFit {
    std::string kind, resource;  // "mvau", "lut"
    std::size_t reports = 0;
    std::vector<FittedCoefficient> coefficients;
    std::string note;
};

struct CalibrationResult {
    std::vector<CalibrationModule> modules;
    std::vector<std::string> skipped;  // "file: why" (kind unknown: no sidecar, no recognisable name)
    std::vector<CalibrationFit> fits;
    ResourceModel before, after;       // `after` with the coefficients as written (6 significant digits)
};

// The part of a Vivado HLS / Vitis HLS synthesis report calibrate fits to: the top module's
// resources (io::read_csynth_modules' first module).
struct CsynthReport {
    std::string file;
    std::string top;   // UserAssignments/TopModelName ("" if absent)
    std::string part;  // UserAssignments/Part
    double lut = 0, ff = 0, bram18 = 0, dsp = 0;  // AreaEstimates/Resources: LUT, FF, BRAM_18K, DSP48E|DSP
};

// LUT, FF and BRAM_18K are required (an InputError naming the file and the element when one
// is absent), DSP48E (Vivado HLS) or DSP (Vitis HLS) taken when present (else 0).
CsynthReport read_csynth(const std::string& path);

// Reads every report under `dir` (io::find_csynth_reports), maps each to a stage, fits. A
// malformed report or sidecar is an InputError naming the file; no usable report is one too.
CalibrationResult calibrate(const std::string& dir, const ResourceModel& model);

// The model file's text with each fitted coefficient's value replaced in place (block-style
// YAML `section:` / `  key: value  # comment`), everything else byte for byte. InputError
// when a key cannot be found that way.
std::string update_model_text(const std::string& text, const std::string& file, const CalibrationResult& r);

// The number as calibrate writes it (6 significant digits), and its value.
std::string coefficient_text(double v);

}  // namespace hls4pc::resources
