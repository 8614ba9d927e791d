// Post-synthesis (or post-route) utilisation measured by Vivado, as calibrate reads it
// (docs/calibrate.md, "Measured reports"):
//  - the text table of `report_utilization -hierarchical` (.rpt), Vivado 2019.2 and 2022.2
//    layouts (utilization_report.cpp names the public reports the layouts were taken from);
//  - FINN's `post_synth_resources.json` (finn/builder/build_dataflow_steps.py writes the dict
//    finn/analysis/fpgadataflow/post_synth_res.py returns: node name -> resource counts).
// Every malformed input is an InputError naming the file, the line (or JSON key), the value
// and what was expected.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hls4pc::io {

struct UtilizationRow {
    int line = 0;          // 1-based line of the row in the file
    int depth = 0;         // hierarchy depth from the Instance column's indentation (the first row: 0)
    std::string instance;  // the cell, trimmed: "stage_s1_group_U0", "(hls4pc_top)" (the level's own primitives)
    std::string path;      // the instances from the first row down, '/'-joined
    std::string module;    // the Module column ("(top)" for the first row); "" when the table has none
    int parent = -1;       // index of the enclosing row, -1 for the first
    double total_luts = 0, ffs = 0, ramb36 = 0, ramb18 = 0;
    std::optional<double> logic_luts, lutrams, srls, uram, dsp;  // columns a layout may lack
};

struct UtilizationReport {
    std::string file;
    std::string version;       // "2019.2" from "| Tool Version : Vivado v.2019.2 ..." ("" if absent)
    std::string design, device, design_state;
    std::vector<std::string> columns;  // the header's cells, in file order
    std::string dsp_column;            // "DSP48 Blocks" (2019.2) or "DSP Blocks" (2020.1 on); "" if none
    std::vector<UtilizationRow> rows;  // file order (depth first)
};

// InputError (file:line and what was expected) for: an unreadable file, no hierarchical
// table, a header without Instance / Total LUTs / FFs / RAMB36 / RAMB18, a row whose cell
// count is not the header's, a cell that is not a non-negative integer (a
// `-hierarchical_percentage` suffix "(1.23%)" is allowed), an indentation that is not a
// level below an earlier row.
UtilizationReport read_utilization_report(const std::string& path);

struct FinnNodeResources {
    std::string name;  // the node ("MVAU_hls_0") or "(top)", the whole design
    int line = 0;      // where its key is in the file
    double lut = 0, ff = 0, bram36 = 0, bram18 = 0;
    std::optional<double> srl, uram, dsp;  // "DSP" (FINN since 2024) or "DSP48" (before)
};

struct FinnResourceReport {
    std::string file;
    std::optional<FinnNodeResources> top;  // "(top)"
    std::vector<FinnNodeResources> nodes;  // the others, in file order
};

// InputError naming the file (and nlohmann's line/column, or the node and key with its
// line) for: not JSON, not an object of objects, a missing LUT / FF / BRAM_36K / BRAM_18K,
// a count that is not a non-negative integer. Keys FINN does not write are ignored.
FinnResourceReport read_finn_post_synth(const std::string& path);

}  // namespace hls4pc::io
