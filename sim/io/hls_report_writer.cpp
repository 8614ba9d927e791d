// write_csynth_xml (hls_report.hpp): one module in the layout of a real report (the
// elements and their order as in hls_report.cpp's evidence: Vivado HLS 2019.2 as
// teozax/fishery's, Vitis HLS 2022.2 as boyiwei/Sort-Acceleration's), through tinyxml2's
// printer. Only what HlsModuleReport knows is written; what the tools write beside it
// (interfaces, bind nodes, available resources) is left out.
#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "io/hls_report.hpp"
#include "io/hls_report_detail.hpp"
#include "util/error.hpp"

namespace hls4pc::io {

namespace {

// Vivado HLS writes one element a line without indenting; Vitis HLS indents by four spaces,
// tinyxml2's own indent.
class Printer : public tinyxml2::XMLPrinter {
public:
    explicit Printer(bool indent) : indent_(indent) {}

protected:
    void PrintSpace(int depth) override {
        if (indent_) tinyxml2::XMLPrinter::PrintSpace(depth);
    }

private:
    bool indent_;
};

// The tools' digits ("10.00", "8.510") when they give back the value; else enough for it.
std::string number(double v, int decimals) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    if (std::strtod(b, nullptr) == v) return b;
    for (int p = 1; p <= 17; ++p) {
        std::snprintf(b, sizeof b, "%.*g", p, v);
        if (std::strtod(b, nullptr) == v) break;
    }
    return b;
}

std::string cycles(const std::optional<std::uint64_t>& v) { return v ? std::to_string(*v) : "undef"; }

class Writer {
public:
    Writer(const HlsModuleReport& m, ReportLayout layout)
        : m_(m), vitis_(layout == ReportLayout::VitisHls2022_2), p_(vitis_) {}

    std::string write() {
        open("profile");
        open("ReportVersion");
        leaf("Version", m_.version.empty() ? (vitis_ ? "2022.2" : "2019.2") : m_.version);
        close();
        open("UserAssignments");
        leaf("unit", "ns");
        leaf("Part", m_.part);
        leaf("TopModelName", m_.module);
        if (m_.target_clock_ns) leaf("TargetClockPeriod", number(*m_.target_clock_ns, 2));
        if (vitis_) leaf("FlowTarget", "vivado");
        close();
        open("PerformanceEstimates");
        leaf("PipelineType", vitis_ ? "no" : "none");
        open("SummaryOfTimingAnalysis");
        leaf("unit", "ns");
        if (m_.estimated_clock_ns) leaf("EstimatedClockPeriod", number(*m_.estimated_clock_ns, 3));
        close();
        open("SummaryOfOverallLatency");
        leaf("unit", "clock cycles");
        overall_latency();
        leaf("Interval-min", cycles(m_.interval.min));
        leaf("Interval-max", cycles(m_.interval.max));
        close();
        loops(false);
        close();  // PerformanceEstimates
        open("AreaEstimates");
        resources();
        close();
        if (vitis_) module_block();
        close();  // profile
        return p_.CStr();
    }

private:
    // tinyxml2's printer holds on to `name` (not a copy) until the element is closed.
    void open(const char* name) { p_.OpenElement(name); }
    void close() { p_.CloseElement(); }
    void leaf(const std::string& name, const std::string& text) {
        p_.OpenElement(name.c_str());
        p_.PushText(text.c_str());
        p_.CloseElement();
    }
    void empty(const std::string& name) {
        p_.OpenElement(name.c_str());
        p_.CloseElement();
    }
    // A loop's number or pair: csynth's summary writes <range>, a Vitis HLS module block
    // writes Latency as "a ~ b" (module_text) but TripCount/IterationLatency as <range>.
    void range(const char* name, const CycleRange& r, bool module_text = false) {
        if (r.min == r.max) return leaf(name, cycles(r.min));
        if (module_text) return leaf(name, cycles(r.min) + " ~ " + cycles(r.max));
        open(name);
        open("range");
        leaf("min", cycles(r.min));
        leaf("max", cycles(r.max));
        close();
        close();
    }
    void overall_latency() {
        leaf("Best-caseLatency", cycles(m_.latency.min));
        // The average is not the model's to know, unless there is no spread.
        leaf("Average-caseLatency", m_.latency.min == m_.latency.max ? cycles(m_.latency.min) : "undef");
        leaf("Worst-caseLatency", cycles(m_.latency.max));
    }

    static std::string element_of(const HlsLoopReport& l) {
        const std::string e = detail::loop_element_of_name(l.name);
        if (e.empty())
            throw InputError("write_csynth_xml: loop name '" + l.name +
                             "' cannot be a report element (a C label, 'a_b' or 'Loop 1.2' can)");
        return e;
    }

    void loop(const HlsLoopReport& l, bool module) {
        const std::string e = element_of(l);
        open(e.c_str());
        if (module) leaf("Name", l.name);
        range("TripCount", l.trip_count);
        range("Latency", l.latency, module);
        // Latency x target clock in ns, as the summary of Vitis HLS gives it.
        if (vitis_ && !module && l.latency.known() && m_.target_clock_ns) {
            auto ns = [&](std::uint64_t c) {
                return std::optional<std::uint64_t>((std::uint64_t)std::llround((double)c * *m_.target_clock_ns));
            };
            range("AbsoluteTimeLatency", CycleRange{ns(*l.latency.min), ns(*l.latency.max)});
        }
        if (l.pipelined()) {
            leaf("PipelineII", cycles(l.pipeline_ii));
            leaf("PipelineDepth", cycles(l.pipeline_depth));
        } else if (l.iteration_latency_range.known() && l.iteration_latency_range.min != l.iteration_latency_range.max) {
            range("IterationLatency", l.iteration_latency_range);
        } else {
            leaf("IterationLatency", cycles(l.iteration_latency));
        }
        if (module) leaf("PipelineType", l.pipelined() ? "yes" : "no");
        if (vitis_) empty("InstanceList");
        for (const auto& c : l.loops) loop(c, module);
        close();
    }
    void loops(bool module) {
        if (m_.loops.empty()) return;
        open("SummaryOfLoopLatency");
        for (const auto& l : m_.loops) loop(l, module);
        close();
    }
    void loop_names(const std::vector<HlsLoopReport>& ls) {
        for (const auto& l : ls) {
            const std::string e = element_of(l);  // the printer keeps the pointer until close()
            open(e.c_str());
            loop_names(l.loops);
            close();
        }
    }

    void resources(bool module = false) {
        open("Resources");
        auto put = [&](const char* name, const std::optional<double>& v) {
            if (v) leaf(name, number(*v, 0));
        };
        if (module) {  // a module block's order
            put("FF", m_.ff);
            put("LUT", m_.lut);
            put("BRAM_18K", m_.bram18);
            put("DSP", m_.dsp);
        } else {
            put("BRAM_18K", m_.bram18);
            put(vitis_ ? "DSP" : "DSP48E", m_.dsp);
            put("FF", m_.ff);
            put("LUT", m_.lut);
        }
        close();
    }

    // The top's own block, as Vitis HLS repeats it in ModuleInformation.
    void module_block() {
        open("ModuleInformation");
        open("Module");
        leaf("Name", m_.module);
        if (!m_.loops.empty()) {
            open("Loops");
            loop_names(m_.loops);
            close();
        }
        open("PerformanceEstimates");
        open("SummaryOfTimingAnalysis");
        if (m_.target_clock_ns) leaf("TargetClockPeriod", number(*m_.target_clock_ns, 2));
        if (m_.estimated_clock_ns) leaf("EstimatedClockPeriod", number(*m_.estimated_clock_ns, 3));
        close();
        open("SummaryOfOverallLatency");
        overall_latency();
        range("PipelineInitiationInterval", m_.interval, true);
        leaf("PipelineType", "no");
        close();
        loops(true);
        close();  // PerformanceEstimates
        open("AreaEstimates");
        resources(true);
        close();
        close();  // Module
        close();  // ModuleInformation
    }

    const HlsModuleReport& m_;
    bool vitis_;
    Printer p_;
};

}  // namespace

std::string write_csynth_xml(const HlsModuleReport& m, ReportLayout layout) { return Writer(m, layout).write(); }

}  // namespace hls4pc::io
