// Accuracy results for people and programs: OA/mA, per class, fixed against float,
// per-layer errors (docs/accuracy.md), and precision sweeps as CSV and an SVG chart.
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include "accuracy/evaluation.hpp"
#include "graph/model_spec.hpp"

namespace hls4pc::report {

// What the accuracy is set beside: the model authors' published figures and how the weights
// were made (the weights file's `source`; "" when unknown).
struct AccuracyContext {
    graph::PublishedAccuracy published;
    std::string weights_training;
};

// "accuracy" block (schema in docs/run-report.md) and the "layers" array.
nlohmann::json accuracy_json(const accuracy::Evaluation& e, const AccuracyContext& context = {});
nlohmann::json layer_errors_json(const accuracy::Evaluation& e);
void print_accuracy(std::ostream& out, const accuracy::Evaluation& e, const AccuracyContext& context = {});
// Each class that has clouds: correct/total and its accuracy, in as many columns as fit.
void print_per_class(std::ostream& out, const accuracy::ClassificationMetrics& m);

struct SweepRow {
    std::string precision;  // "W/A"
    int weight_bits = 0, act_bits = 0;
    double model_kib = 0;   // weights and biases
    double oa = 0, ma = 0;
    // Top-1 agreement with the base run's float reference; none when no float reference ran
    // (a --functional base): n/a in the table, an empty CSV field, null in JSON.
    std::optional<double> agreement;
};
std::string sweep_csv(const std::vector<SweepRow>& rows);
// OA against model size, one labelled point per precision, joined in W/A order; `float_oa`
// as a reference line when >= 0; `clouds` (the data the OA is over) in the title.
std::string sweep_svg(const std::vector<SweepRow>& rows, double float_oa, const std::string& title, std::size_t clouds);
void print_sweep(std::ostream& out, const std::vector<SweepRow>& rows);

}  // namespace hls4pc::report
