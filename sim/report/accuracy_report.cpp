#include "report/accuracy_report.hpp"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "report/svg_plot.hpp"
#include "report/text_layout.hpp"

namespace hls4pc::report {

using nlohmann::json;


namespace {

// null when not published
json fraction_or_null(double v) { return v >= 0 ? json(v) : json(nullptr); }

}  // namespace

json accuracy_json(const accuracy::Evaluation& e, const AccuracyContext& context) {
    const auto& m = e.fixed_metrics;
    json j;
    j["samples"] = e.fixed.size();
    j["labelled"] = m.samples > 0;
    j["oa"] = m.oa();
    j["ma"] = m.ma();
    j["correct"] = m.correct;
    j["per_class"] = json::array();
    for (const auto& c : m.per_class)
        j["per_class"].push_back({{"name", c.name}, {"correct", c.correct}, {"total", c.total}});
    j["confusion"] = m.confusion;  // [true class][predicted class], per_class's order
    j["input_overflows"] = e.input_overflows;
    if (e.has_float) {
        j["agreement_fixed_float"] = e.agreement;
        j["max_logit_diff"] = e.max_logit_diff;
        j["float"] = {{"oa", e.float_metrics.oa()}, {"ma", e.float_metrics.ma()}, {"correct", e.float_metrics.correct}};
    } else {
        j["agreement_fixed_float"] = nullptr;
        j["max_logit_diff"] = nullptr;
    }
    if (context.published.known())
        j["published"] = {{"oa_float", fraction_or_null(context.published.oa_float)},
                          {"oa_fixed", fraction_or_null(context.published.oa_fixed)},
                          {"data", context.published.data}};
    else
        j["published"] = nullptr;
    j["weights_training"] = context.weights_training;
    j["seconds"] = e.seconds;
    return j;
}

json layer_errors_json(const accuracy::Evaluation& e) {
    json j = json::array();
    for (const auto& l : e.layers)
        j.push_back({{"name", l.name},
                     {"rms_error", l.rms_error},
                     {"max_error", l.max_error},
                     {"rms_float", l.rms_float},
                     {"values", l.values}});
    return j;
}

void print_per_class(std::ostream& o, const accuracy::ClassificationMetrics& m) {
    std::vector<const accuracy::ClassAccuracy*> shown;
    std::size_t name_w = 5;
    for (const auto& c : m.per_class)
        if (c.total) shown.push_back(&c), name_w = std::max(name_w, std::min<std::size_t>(c.name.size(), 20));
    if (shown.empty()) return;
    // As many columns of "name correct/total pct" as 100 columns hold, filled down.
    const std::size_t cell = name_w + 17, cols = std::max<std::size_t>(1, (kTextWidth - 2) / cell);
    const std::size_t rows = (shown.size() + cols - 1) / cols;
    o << "  per class (fixed point, correct/total; " << shown.size() << " of " << m.per_class.size()
      << " classes have clouds)\n";
    for (std::size_t r = 0; r < rows; ++r) {
        std::string line = "  ";
        for (std::size_t c = 0; c < cols && c * rows + r < shown.size(); ++c) {
            const auto& a = *shown[c * rows + r];
            const std::string name = a.name.empty() ? "class " + std::to_string(&a - m.per_class.data()) : a.name;
            char b[96];
            std::snprintf(b, sizeof b, "%-*.*s %5s %7s   ", (int)name_w, (int)name_w, name.c_str(),
                          (std::to_string(a.correct) + "/" + std::to_string(a.total)).c_str(),
                          percent_text((double)a.correct / (double)a.total, 2).c_str());
            line += b;
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        o << line << "\n";
    }
}

void print_accuracy(std::ostream& o, const accuracy::Evaluation& e, const AccuracyContext& context) {
    const auto& m = e.fixed_metrics;
    o << "accuracy (" << e.fixed.size() << " clouds, fixed point"
      << (e.has_float ? " and the float reference on the same groups" : "") << ", " << std::fixed
      << std::setprecision(1) << e.seconds << " s)\n";
    if (m.samples) {
        o << "  fixed point  OA " << percent_text(m.oa(), 2) << "  mA " << percent_text(m.ma(), 2) << "  (" << m.correct << "/" << m.samples
          << ")\n";
        if (e.has_float)
            o << "  float        OA " << percent_text(e.float_metrics.oa(), 2) << "  mA " << percent_text(e.float_metrics.ma(), 2) << "  ("
              << e.float_metrics.correct << "/" << e.float_metrics.samples << ")\n";
    } else {
        o << "  (no labels: predictions only)\n";
    }
    if (e.has_float) {
        o << "  top-1 agreement fixed/float " << percent_text(e.agreement, 2) << ", largest logit difference " << std::setprecision(4)
          << e.max_logit_diff << "\n";
    }
    const auto& pub = context.published;
    if (m.samples && pub.known()) {
        std::string figures;
        if (pub.oa_fixed >= 0) figures += "OA " + percent_text(pub.oa_fixed, 2) + " quantized";
        if (pub.oa_float >= 0)
            figures += (figures.empty() ? "OA " : ", ") + percent_text(pub.oa_float, 2) + " float";
        o << wrap(figures + ": " + pub.data + "; other test objects and other training than this run's, so compare "
                  "the fixed/float gap, not the OA",
                  "  published    ", "               ");
        if (!context.weights_training.empty())
            o << wrap(context.weights_training, "  trained by   ", "               ");
    }
    if (e.input_overflows) o << "  input coordinates saturated by the point format: " << e.input_overflows << "\n";
    if (m.samples) print_per_class(o, m);
    if (!e.layers.empty()) {
        o << "\n  " << std::left << std::setw(18) << "layer" << std::right << std::setw(12) << "rms error"
          << std::setw(12) << "max error" << std::setw(12) << "rms float" << "   (fixed - float, the first "
          << e.compared_frames << (e.compared_frames == 1 ? " frame)\n" : " frames)\n");
        for (const auto& l : e.layers)
            o << "  " << std::left << std::setw(18) << l.name << std::right << std::setprecision(5) << std::setw(12)
              << l.rms_error << std::setw(12) << l.max_error << std::setw(12) << l.rms_float << "\n";
    }
    o << std::defaultfloat << "\n";
}

std::string sweep_csv(const std::vector<SweepRow>& rows) {
    std::ostringstream o;
    o << "precision,weight_bits,act_bits,model_kib,oa,ma,agreement_fixed_float\n";
    for (const auto& r : rows) {
        o << r.precision << "," << r.weight_bits << "," << r.act_bits << "," << r.model_kib << "," << r.oa << ","
          << r.ma << ",";
        if (r.agreement) o << *r.agreement;  // empty: no float reference ran
        o << "\n";
    }
    return o.str();
}

std::string sweep_svg(const std::vector<SweepRow>& given, double float_oa, const std::string& title, std::size_t clouds) {
    // Joined in W/A order (by weight bits, then activation bits): 8/4 and 8/8 share a model
    // size, so an order by x would zigzag between them.
    std::vector<SweepRow> rows = given;
    std::stable_sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) {
        return a.weight_bits != b.weight_bits ? a.weight_bits < b.weight_bits : a.act_bits < b.act_bits;
    });
    std::vector<PlotSeries> s(1);
    s[0].name = "fixed point (W/A), in W/A order";
    s[0].sort_by_x = false;
    for (const auto& r : rows) {
        char tip[128];
        std::snprintf(tip, sizeof tip, "%s: %.1f KiB, OA %.2f%%, mA %.2f%%", r.precision.c_str(), r.model_kib,
                      100 * r.oa, 100 * r.ma);
        s[0].points.push_back({r.model_kib, 100 * r.oa, r.precision, tip});
    }
    if (float_oa >= 0 && !rows.empty()) {
        PlotSeries f;
        f.name = "float reference";
        f.color = "#d62728";
        double lo = rows[0].model_kib, hi = lo;
        for (const auto& r : rows) lo = std::min(lo, r.model_kib), hi = std::max(hi, r.model_kib);
        f.points = {{lo, 100 * float_oa, "", ""}, {hi, 100 * float_oa, "float", ""}};
        s.push_back(f);
    }
    return svg_plot(title + " (" + std::to_string(clouds) + (clouds == 1 ? " cloud)" : " clouds)"),
                    "model size (KiB of weights and biases)", "overall accuracy (%)", s);
}

void print_sweep(std::ostream& o, const std::vector<SweepRow>& rows) {
    o << "precision sweep\n  " << std::left << std::setw(8) << "W/A" << std::right << std::setw(12) << "model KiB"
      << std::setw(10) << "OA" << std::setw(10) << "mA" << std::setw(12) << "agreement" << "\n";
    for (const auto& r : rows)
        o << "  " << std::left << std::setw(8) << r.precision << std::right << std::fixed << std::setprecision(1)
          << std::setw(12) << r.model_kib << std::setw(10) << percent_text(r.oa, 2) << std::setw(10) << percent_text(r.ma, 2) << std::setw(12)
          << (r.agreement ? percent_text(*r.agreement, 2) : std::string("n/a")) << "\n";
    o << std::defaultfloat << "\n";
}

}  // namespace hls4pc::report
