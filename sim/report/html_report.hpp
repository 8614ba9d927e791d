// `run --html R.html` and `estimate --html R.html`: one self-contained page (inline CSS and
// SVG, no script, nothing fetched) for an FPGA engineer to look at — the dataflow graph, the
// stages' frames over time, the fullest FIFOs, resources against the device, accuracy and
// the confusion matrix, the schedule's gaps — drawn from the command's JSON report, so the
// page shows exactly the numbers programs read (docs/html-report.md).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace hls4pc::report {

// `report`: what --report writes (run: run_report_json with "resources" and any
// "precision_sweep"; estimate: estimate_json with "resources").
std::string html_report(const nlohmann::json& report);

}  // namespace hls4pc::report
