#include "report/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "report/html_dataflow.hpp"
#include "report/html_markup.hpp"
#include "report/html_sections.hpp"
#include "report/html_timeline.hpp"
#include "report/text_layout.hpp"

namespace hls4pc::report {

using nlohmann::json;
using namespace html;

namespace {

const char* kStyle = R"(body{font-family:sans-serif;margin:24px;color:#222;max-width:1500px}
h1{font-size:20px}h2{font-size:16px;margin-top:32px;border-bottom:1px solid #ccc;padding-bottom:4px}
table{border-collapse:collapse;font-size:12px}td,th{padding:2px 8px;text-align:right;border-bottom:1px solid #eee}
td:first-child,th:first-child{text-align:left}th{background:#f4f4f4}.note{color:#555;font-size:12px}
.scroll{overflow:auto;border:1px solid #ddd;max-height:900px}.bar{display:inline-block;height:9px;vertical-align:middle}
.over{color:#d64040;font-weight:bold}.summary td{font-size:13px}.estimate{color:#555;font-style:italic}
)";

std::string value_text(const json& j, const char* key, int decimals = 0) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number()) return "n/a";
    return grouped(it->get<double>(), decimals);
}

// Rates as the text reports print them (rate_text: 4 significant digits).
std::string rate_value(const json& j, const char* key) {
    const auto it = j.find(key);
    return it == j.end() || !it->is_number() ? "n/a" : rate_text(it->get<double>());
}

void summary(std::ostream& o, const json& r, bool is_run) {
    const json& t = r.value("throughput", json::object());
    o << "<table class=\"summary\">";
    auto row = [&](const std::string& k, const std::string& v) { o << "<tr><td>" << k << "</td><td>" << v << "</td></tr>"; };
    row("model", escape(r.value("model", "")));
    row("hardware", escape(r.value("hw", "")) + " at " + value_text(r, "clock_mhz", 0) + " MHz");
    if (is_run) {
        row("run", escape(r.value("mode", "")) + " \u00b7 " + escape(r.value("data", "")));
        row("weights", escape(r.value("weights", "")));
    } else {
        row("run", "estimate: the latency models alone, no simulation");
    }
    const bool estimated = !is_run || t.value("source", "estimate") == "estimate";
    const std::string src = estimated ? " <span class=\"estimate\">(estimate)</span>" : " (SystemC)";
    row("cycles a frame", value_text(t, "cycles_per_frame") + src + " \u00b7 ideal schedule " +
                              value_text(t, "cycles_per_frame_ideal"));
    row("samples/s", rate_value(t, "samples_per_second") + src + " \u00b7 ideal " +
                         rate_value(t, "samples_per_second_ideal"));
    row("latency", value_text(t, "latency_cycles") + " cycles, first input word to last output word");
    row("GOPS", rate_value(t, "gops") + " (one op a MAC, " + value_text(t, "macs_per_frame") + " MAC a frame)");
    row("bottleneck", escape(t.value("bottleneck", "")));
    row("schedule", escape(t.value("schedule", "")));
    if (t.contains("note")) row("note", escape(t.value("note", "")));
    if (r.contains("resources") && r["resources"].contains("published")) {
        const json& p = r["resources"]["published"];
        row("the paper's figures", value_text(p, "samples_per_second", 0) + " samples/s, " + value_text(p, "gops", 0) +
                                       " GOPS (published; not inputs to any model)");
    }
    o << "</table>\n";
}

}  // namespace

std::string html_report(const json& r) {
    const bool is_run = r.contains("mode");
    std::ostringstream o;
    o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>hls4pc-sim "
      << (is_run ? "run" : "estimate") << ": " << escape(r.value("model", "")) << " on " << escape(r.value("hw", ""))
      << "</title><style>" << kStyle << "</style></head><body>\n";
    o << "<h1>hls4pc-sim " << (is_run ? "run" : "estimate") << ": " << escape(r.value("model", "")) << " on "
      << escape(r.value("hw", "")) << "</h1>\n";
    summary(o, r, is_run);

    o << "<h2 id=\"dataflow\">Dataflow graph</h2>\n<p class=\"note\">"
      << r.at("stages").size() << " stages, " << (r.contains("fifos") ? r["fifos"].size() : 0)
      << " FIFOs. Hover a box or an arrow for its figures.</p>\n<div class=\"scroll\">" << dataflow_svg(r) << "</div>\n";

    if (const std::string g = gantt_svg(r); !g.empty())
        o << "<h2 id=\"timeline\">Stages over time</h2>\n<div class=\"scroll\">" << g << "</div>\n";
    if (const std::string occ = occupancy_svg(r); !occ.empty())
        o << "<h2 id=\"fifos\">The fullest FIFOs over time</h2>\n<div>" << occ << "</div>\n";
    if (r.contains("resources")) resources_section(o, r["resources"]);
    if (r.contains("accuracy")) accuracy_section(o, r["accuracy"]);
    schedule_section(o, r);
    if (r.contains("precision_sweep")) precision_section(o, r["precision_sweep"]);
    o << "<p class=\"note\">Made by hls4pc-sim from the numbers of its JSON report (--report). Cycles and samples/s "
         "marked estimate come from the latency models; resources are the resource model's estimates until calibrated "
         "against real reports (docs/resources.md).</p>\n</body></html>\n";
    return o.str();
}

}  // namespace hls4pc::report
