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
// Post-synthesis measurements (Vivado's hierarchical utilisation report, FINN's
// post_synth_resources.json) are matched to stages by session/measured_calibration.hpp and
// fitted here by fit_modules, beside or instead of csynth modules.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "io/yaml_config.hpp"
#include "resources/resources.hpp"

namespace hls4pc::resources {

struct CalibrationModule {
    std::string file;     // the report
    int line = 0;         // the row / key in it (measured reports; 0 for csynth)
    std::string name;     // its top module name, else the file name; a measured report's instance or node
    std::string stage;    // the graph stage it was matched to ("" for csynth and sidecar kinds)
    std::string kind;     // stage kind
    std::string source;   // where kind and parameters came from: the sidecar file, "module name", "instance name", "--map"
    std::string params;   // the parameters, one line ("pe 4, simd 8, ..."), or "stage <name> of <hw>"
    graph::StageNode node;
    Resources measured;   // what the report gives, per `known`
    // Which of measured's fields (Resources::kFields order: lut, ff, bram18, lutram, dsp) the
    // report states: csynth has no LUTRAM split, FINN's JSON only SRLs (no LUTRAMs).
    std::array<bool, Resources::kCount> known{true, true, true, false, true};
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

// The modules of every report under `dir` (io::find_csynth_reports), each mapped to a stage
// kind and parameters; reports that name no kind are appended to `skipped`. A malformed
// report or sidecar is an InputError naming the file.
std::vector<CalibrationModule> csynth_modules(const std::string& dir, std::vector<std::string>& skipped);

// The stage a kind's calibrate parameters describe (a csynth sidecar, a name's tokens, a FINN
// sidecar entry): the kind's descriptor builds it and checks the values; an unknown key, a
// missing required one or a value the kernel refuses is an InputError at p's place.
// `summary` gets the parameters in one line.
graph::StageNode calibration_stage(const std::string& kind, io::ConfigNode& p, std::string* summary);

// Every stage kind's name (the descriptors', in registry order).
std::vector<std::string> stage_kinds();

// Fits every kind that has modules (of any report source) and fills each module's before /
// after. `modules` must not be empty (std::logic_error); the caller says why none was found.
CalibrationResult fit_modules(std::vector<CalibrationModule> modules, std::vector<std::string> skipped,
                              const ResourceModel& model);

// csynth_modules + fit_modules; no usable report under `dir` is an InputError.
CalibrationResult calibrate(const std::string& dir, const ResourceModel& model);

// The rms relative error (model - measured) / measured of one kind and resource over the
// kind's modules whose report states that resource as non-zero (a zero cannot be divided
// by; those are counted in `zero` and the estimate printed beside them).
struct KindError {
    std::string kind, resource;  // resource: Resources::kNames
    std::size_t n = 0, zero = 0;
    std::size_t zero_but_modelled = 0;  // of `zero`: the model (after) gives more than 0 (a structural miss)
    double before = 0, after = 0;
    bool fitted = false;         // lut and ff are fitted; bram18, lutram, dsp compared
};
// Per kind (registry order), per resource in Resources::kNames order; only the pairs some
// report states (n + zero > 0).
std::vector<KindError> per_kind_errors(const CalibrationResult& r);

// The model file's text with each fitted coefficient's value replaced in place (block-style
// YAML `section:` / `  key: value  # comment`), everything else byte for byte. InputError
// when a key cannot be found that way.
std::string update_model_text(const std::string& text, const std::string& file, const CalibrationResult& r);

// The number as calibrate writes it (6 significant digits), and its value.
std::string coefficient_text(double v);

}  // namespace hls4pc::resources
