#include "report/html_sections.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "report/html_markup.hpp"

namespace hls4pc::report::html {

using nlohmann::json;

namespace {

double num(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : 0;
}

// A bar of `fraction` (capped at 100% of `width` pixels, red past `limit`).
std::string bar(double fraction, double width, const char* color, double limit = 1) {
    const double w = std::clamp(fraction, 0.0, 1.0) * width;
    return "<span class=\"bar\" style=\"width:" + grouped(std::max(w, fraction > 0 ? 1.0 : 0.0)) + "px;background:" +
           (fraction > limit ? kStallOutColor : color) + "\"></span>";
}

const char* kResourceNames[][2] = {{"lut", "LUT"}, {"ff", "FF"}, {"bram18", "BRAM18"}, {"dsp", "DSP"}};

}  // namespace

void resources_section(std::ostream& o, const json& res) {
    const json& total = res.value("total", json::object());
    const json& device = res.value("device", json::object());
    const double safe = res.value("safe_fraction", 0.8);
    o << "<h2 id=\"resources\">Resources against the " << escape(device.value("name", "device")) << " ("
      << escape(device.value("part", "")) << ")</h2>\n<p class=\"note\">Estimates of the resource model "
      << escape(res.value("model_file", "")) << "; fits: " << escape(res.value("fits", "")) << " (safe fraction "
      << percent(safe, 0) << ": " << escape(res.value("fits_safe", "")) << ").</p>\n<table><tr><th>resource</th><th>total</th>"
         "<th>device</th><th>used</th><th></th></tr>\n";
    for (const auto& [key, name] : kResourceNames) {
        const double t = num(total, key), d = num(device, key), f = d > 0 ? t / d : 0;
        o << "<tr><td>" << name << "</td><td>" << grouped(t) << "</td><td>" << grouped(d) << "</td><td"
          << (f > 1 ? " class=\"over\"" : "") << ">" << percent(f) << (f > 1 ? " OVER" : "") << "</td><td>"
          << bar(f, 300, kBusyColor, safe) << "</td></tr>\n";
    }
    o << "</table>\n";
    if (!res.contains("stages")) return;
    o << "<p class=\"note\">Per stage, as a share of the device (bars: 0 to 25% of the device).</p>\n"
         "<div class=\"scroll\" style=\"max-height:500px\"><table class=\"stage-resources\"><tr><th>stage</th><th>kind</th>";
    for (const auto& [key, name] : kResourceNames) o << "<th>" << name << "</th><th></th>";
    o << "</tr>\n";
    for (const auto& s : res["stages"]) {
        o << "<tr><td>" << escape(s.value("name", "")) << "</td><td>" << escape(s.value("kind", "")) << "</td>";
        for (const auto& [key, name] : kResourceNames) {
            const double d = num(device, key), v = num(s, key);
            o << "<td>" << grouped(v) << "</td><td>" << bar(d > 0 ? v / d * 4 : 0, 80, "#3b75af") << "</td>";
        }
        o << "</tr>\n";
    }
    o << "</table></div>\n";
}

void accuracy_section(std::ostream& o, const json& acc) {
    o << "<h2 id=\"accuracy\">Accuracy</h2>\n<table><tr><th></th><th>OA</th><th>mA</th><th>correct</th></tr>";
    o << "<tr><td>fixed point (the hardware)</td><td>" << percent(num(acc, "oa")) << "</td><td>" << percent(num(acc, "ma"))
      << "</td><td>" << grouped(num(acc, "correct")) << " / " << grouped(num(acc, "samples")) << "</td></tr>";
    if (acc.contains("float") && acc["float"].is_object())
        o << "<tr><td>float reference</td><td>" << percent(num(acc["float"], "oa")) << "</td><td>"
          << percent(num(acc["float"], "ma")) << "</td><td>" << grouped(num(acc["float"], "correct")) << "</td></tr>";
    o << "</table>\n";
    if (acc.contains("agreement_fixed_float") && acc["agreement_fixed_float"].is_number())
        o << "<p class=\"note\">Fixed point and float agree on " << percent(num(acc, "agreement_fixed_float"))
          << " of the clouds.</p>\n";
    const json& classes = acc.value("per_class", json::array());
    if (classes.empty()) return;
    o << "<h2 id=\"classes\">Accuracy per class</h2>\n<table class=\"per-class\"><tr><th>class</th><th>correct</th>"
         "<th>clouds</th><th>accuracy</th><th></th></tr>\n";
    for (const auto& c : classes) {
        const double total = num(c, "total"), correct = num(c, "correct");
        o << "<tr><td>" << escape(c.value("name", "")) << "</td><td>" << grouped(correct) << "</td><td>" << grouped(total)
          << "</td><td>" << (total > 0 ? percent(correct / total) : "-") << "</td><td>"
          << bar(total > 0 ? correct / total : 0, 200, kBusyColor) << "</td></tr>\n";
    }
    o << "</table>\n";
    const json& m = acc.value("confusion", json::array());
    if (m.empty()) return;
    const std::size_t n = m.size();
    const double cell = n > 20 ? 12 : 22, label = 130;
    o << "<h2 id=\"confusion\">Confusion matrix</h2>\n<p class=\"note\">Rows: true class; columns: predicted; the "
         "shade is the share of the row.</p>\n<svg class=\"confusion\" xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << label + cell * (double)n + 10 << "\" height=\"" << label + cell * (double)n + 10
      << "\" font-family=\"sans-serif\" font-size=\"" << (n > 20 ? 9 : 11) << "\">\n";
    for (std::size_t i = 0; i < n; ++i) {
        const std::string name = i < classes.size() ? classes[i].value("name", "") : std::to_string(i);
        o << "<text x=\"" << label - 4 << "\" y=\"" << label + cell * ((double)i + 0.75) << "\" text-anchor=\"end\">"
          << escape(name) << "</text><text transform=\"translate(" << label + cell * ((double)i + 0.75) << "," << label - 4
          << ") rotate(-60)\">" << escape(name) << "</text>";
    }
    for (std::size_t i = 0; i < n; ++i) {
        double row = 0;
        for (const auto& v : m[i]) row += v.get<double>();
        for (std::size_t j = 0; j < m[i].size(); ++j) {
            const double v = m[i][j].get<double>(), share = row > 0 ? v / row : 0;
            if (v == 0) continue;
            const int shade = (int)std::lround(255 * (1 - share));
            o << "<rect x=\"" << label + cell * (double)j << "\" y=\"" << label + cell * (double)i << "\" width=\"" << cell
              << "\" height=\"" << cell << "\" fill=\"rgb(" << (i == j ? shade : 255) << "," << shade << ","
              << (i == j ? 255 : shade) << ")\" stroke=\"#ddd\"><title>true "
              << escape(i < classes.size() ? classes[i].value("name", "") : "") << ", predicted "
              << escape(j < classes.size() ? classes[j].value("name", "") : "") << ": " << grouped(v) << "</title></rect>";
        }
    }
    o << "<rect x=\"" << label << "\" y=\"" << label << "\" width=\"" << cell * (double)n << "\" height=\""
      << cell * (double)n << "\" fill=\"none\" stroke=\"#999\"/></svg>\n";
}

void schedule_section(std::ostream& o, const json& r) {
    struct Gap {
        std::string name, kind, schedule;
        double cycles, ideal;
    };
    std::vector<Gap> gaps;
    for (const auto& s : r.at("stages")) {
        const double c = s.contains("cycles_per_frame") ? num(s, "cycles_per_frame") : num(s, "schedule_cycles_per_frame");
        const double ideal = num(s, "cycles_ideal");
        if (c > ideal) gaps.push_back(Gap{s.value("name", ""), s.value("kind", ""), s.value("schedule", ""), c, ideal});
    }
    if (gaps.empty()) return;
    std::stable_sort(gaps.begin(), gaps.end(), [](const Gap& a, const Gap& b) { return a.cycles - a.ideal > b.cycles - b.ideal; });
    const double worst = gaps.front().cycles;
    const json& t = r.value("throughput", json::object());
    o << "<h2 id=\"schedule\">Schedule against the ideal</h2>\n<p class=\"note\">" << gaps.size()
      << " stages take more cycles a frame under their schedule (" << escape(t.value("schedule", ""))
      << ") than the ideal (every loop at II 1 over its fold): the pipeline's " << grouped(num(t, "cycles_per_frame"))
      << " cycles a frame against " << grouped(num(t, "cycles_per_frame_ideal"))
      << " ideal. Largest gaps first; blue: the ideal, red: the rest.</p>\n<div class=\"scroll\" style=\"max-height:500px\">"
         "<table class=\"schedule\"><tr><th>stage</th><th>kind</th><th>schedule</th><th>cycles/frame</th><th>ideal</th>"
         "<th>x ideal</th><th></th></tr>\n";
    for (const auto& g : gaps) {
        const double w = 300 / worst;
        o << "<tr><td>" << escape(g.name) << "</td><td>" << escape(g.kind) << "</td><td>" << escape(g.schedule) << "</td><td>"
          << grouped(g.cycles) << "</td><td>" << grouped(g.ideal) << "</td><td>"
          << (g.ideal > 0 ? grouped(g.cycles / g.ideal, 2) : "-") << "</td><td><span class=\"bar\" style=\"width:"
          << grouped(std::max(1.0, g.ideal * w)) << "px;background:#3b75af\"></span><span class=\"bar\" style=\"width:"
          << grouped(std::max(1.0, (g.cycles - g.ideal) * w)) << "px;background:" << kStallOutColor << "\"></span></td></tr>\n";
    }
    o << "</table></div>\n";
}

void precision_section(std::ostream& o, const json& sweep) {
    o << "<h2 id=\"precision\">Precision sweep</h2>\n<table><tr><th>W/A</th><th>model KiB</th><th>OA</th><th>mA</th>"
         "<th>agreement with float</th></tr>\n";
    for (const auto& row : sweep)
        o << "<tr><td>" << escape(row.value("precision", "")) << "</td><td>" << grouped(num(row, "model_kib"), 1) << "</td><td>"
          << percent(num(row, "oa")) << "</td><td>" << percent(num(row, "ma")) << "</td><td>"
          << (row.contains("agreement_fixed_float") && row["agreement_fixed_float"].is_number()
                  ? percent(num(row, "agreement_fixed_float"))
                  : std::string("n/a"))
          << "</td></tr>\n";
    o << "</table>\n";
}

}  // namespace hls4pc::report::html
