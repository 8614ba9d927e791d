// What `run` reports: a text table for people (stdout) and the JSON document of
// docs/run-report.md for scripts (--report). One summary struct feeds both.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "accuracy/evaluation.hpp"
#include "report/accuracy_report.hpp"
#include "functional/functional_run.hpp"
#include "graph/graph.hpp"
#include "systemc/sim_result.hpp"
#include "timing/estimate.hpp"

namespace hls4pc::report {

struct RunSummary {
    const graph::Graph* graph = nullptr;
    std::string mode;         // "systemc" or "functional"
    std::string data_source;  // where the clouds came from
    std::vector<std::int64_t> labels;  // true labels, when the data has them
    timing::Estimate estimate;
    std::optional<systemc::SimResult> sim;               // systemc mode
    // Functional mode: every frame's result, held by the run (the accuracy run's, not a
    // copy: a run over many clouds holds them once); empty otherwise.
    const std::vector<functional::FrameResult>* functional = nullptr;
    std::string fifo_sizing;  // how depths and min depths were found
    double wall_seconds = 0;
    const accuracy::Evaluation* evaluation = nullptr;  // accuracy runs (a data set)
    bool timing = true;  // false: --float, no fixed-point pipeline at all
    std::vector<std::string> class_names;  // of the labels, when the data names them
    // Why a run without SystemC has no timing of its own ("" : --functional's reason).
    std::string no_systemc_reason;
    // Printed beside the accuracy: what the model's authors published, and how these
    // weights were made.
    AccuracyContext accuracy_context;
};

nlohmann::json run_report_json(const RunSummary& s);
void print_run_report(std::ostream& out, const RunSummary& s);

// Shared with `estimate`.
nlohmann::json estimate_json(const timing::Estimate& e, const graph::Graph& g);
void print_estimate(std::ostream& out, const timing::Estimate& e, const graph::Graph& g);
std::string ii_text(const graph::LatencyParams& l);

}  // namespace hls4pc::report
