// Vivado HLS / Vitis HLS reports: the synthesis report (csynth.xml, <module>_csynth.xml),
// read through tinyxml2, and the C/RTL co-simulation table (<top>_cosim.rpt, text). The
// layouts are the tools' own (hls_report.cpp names the real reports they were taken from);
// every bad number is an InputError naming the file, the line and the element.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hls4pc::io {

struct CycleRange {  // a report's number or min/max pair; "undef" = unknown
    std::optional<std::uint64_t> min, max;
    bool known() const { return min && max; }
    bool operator==(const CycleRange& o) const { return min == o.min && max == o.max; }
    bool operator!=(const CycleRange& o) const { return !(*this == o); }
};

struct HlsLoopReport {
    // As reported: "Loop 1" (the tools' element <Loop1> or <Name>Loop 1</Name>),
    // "loop_dim", "VITIS_LOOP_12_1", "a_b" (flattened), "exloop2.2" (unlabelled in a label).
    std::string name;
    CycleRange trip_count, latency;
    // An unpipelined loop's iteration latency; the reports give "11 ~ 87" for loops over
    // variable-length inner loops, kept whole in iteration_latency_range, and
    // iteration_latency is then its maximum (the worst case).
    std::optional<std::uint64_t> iteration_latency, pipeline_ii, pipeline_depth;
    CycleRange iteration_latency_range;
    bool pipelined() const { return pipeline_ii.has_value(); }
    std::vector<HlsLoopReport> loops;  // nested loops, in report order
    int line = 0;                      // line in the XML file
};

struct HlsModuleReport {
    std::string file;     // the report's path
    std::string tool;     // "Vivado HLS" or "Vitis HLS" (from the layout/version; "" if neither tells)
    std::string version;  // ReportVersion/Version, e.g. "2019.2", "2022.2"
    std::string module;   // the module this block describes (top: UserAssignments/TopModelName)
    std::string part;
    std::optional<double> target_clock_ns, estimated_clock_ns;
    CycleRange latency, interval;       // Best/Worst-caseLatency, Interval-min/max
    std::vector<HlsLoopReport> loops;   // SummaryOfLoopLatency
    std::optional<double> lut, ff, bram18, dsp;  // AreaEstimates/Resources (DSP48E or DSP)
};

// Every module a report file describes: the top first (the file's own summary), then, for a
// Vitis HLS csynth.xml, each other module of its <ModuleInformation> in report order.
// InputError naming the file, line and element for: a missing/unreadable file, malformed XML
// (tinyxml2's error and line), no <profile>, a number that is negative, non-numeric (other
// than "undef"), absurd (> 1e15) or a fraction of a cycle, min > max.
std::vector<HlsModuleReport> read_csynth_modules(const std::string& path);

// Files named csynth.xml or *_csynth.xml under a directory, recursively, sorted by path;
// InputError if the directory does not exist.
std::vector<std::string> find_csynth_reports(const std::string& dir);

struct CosimReport {  // <top>_cosim.rpt (text): the table of RTL runs
    std::string file;
    std::string module;   // from the file name (<top>_cosim.rpt)
    std::string tool;     // from the table's layout: "Vitis HLS" has "Latency(Clock Cycles)"
    std::string version;  // the reports seen state none: "" unless a "Version" line is there
    struct Run {
        std::string language, status;  // "Verilog" / "VHDL"; "Pass" / "Fail"
        CycleRange latency, interval;
        std::optional<std::uint64_t> latency_avg, interval_avg;
    };
    std::vector<Run> runs;  // one per language that was simulated (status other than "NA")
};

// InputError (file and line) when there is no table, a number is bad, or min > max.
// "NA" cells are unknown values; a "Fail" run is kept with what numbers it has.
CosimReport read_cosim(const std::string& path);

enum class ReportLayout { VivadoHls2019_2, VitisHls2022_2 };

// A csynth.xml for one module in the given tool's layout (for round-trip tests and for
// users who want a report-shaped file from the model); read_csynth_modules of it gives back
// the same numbers. InputError for a loop name that cannot be an XML element name.
std::string write_csynth_xml(const HlsModuleReport& m, ReportLayout layout);

}  // namespace hls4pc::io
