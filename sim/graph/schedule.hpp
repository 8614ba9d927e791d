// Where a stage's cycles come from (issue 15, docs/schedules.md):
//   ideal      spec section 8: every loop pipelined at II 1 (today's loop model);
//   as-written the kernel's loops as the library writes them, scheduled as `hls_tool` would
//              (pragmas, partitions against access patterns, recurrences, operator latencies);
//   report     the numbers of an HLS synthesis (csynth.xml) or co-simulation report, written
//              into the hw config by `calibrate --csynth`.
// Plus the operator latency table the as-written schedule times unpipelined bodies and
// recurrences with (hw_config/operator_latency.yaml, each value with its source).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hls4pc::graph {

enum class ScheduleSource { Ideal, AsWritten, Report };
enum class HlsTool { VivadoHls2019_2, VitisHls2022_2 };

const char* schedule_name(ScheduleSource s);  // "ideal", "as-written", "report"
const char* tool_name(HlsTool t);             // "vivado-hls-2019.2", "vitis-hls-2022.2"
const char* tool_title(HlsTool t);            // "Vivado HLS 2019.2", "Vitis HLS 2022.2"
// Parse the names above; nullopt for anything else (callers name the field in their error).
std::optional<ScheduleSource> parse_schedule(const std::string& s);
std::optional<HlsTool> parse_tool(const std::string& s);

// One loop of a synthesis report, as calibrate recorded it in the hw config.
struct ReportedLoop {
    std::string name;                  // the report's loop name ("Loop 5.2.1", "loop_dim")
    std::uint64_t trip_count = 0;      // the report's (max when a range)
    std::uint64_t ii = 0;              // PipelineII; 0 = not pipelined
    std::uint64_t iteration_latency = 0;  // unpipelined: IterationLatency; pipelined: PipelineDepth
    std::uint64_t latency = 0;         // the loop's Latency, all trips of one entry (max when a range)
};

// A stage's schedule as an HLS report gives it (`latency.<stage>.report` in a hw config).
struct ReportedSchedule {
    std::string file, tool, version, module;  // where it came from
    std::optional<std::uint64_t> latency, interval;  // the module's (worst case)
    std::vector<ReportedLoop> loops;
    std::string cosim_file;
    std::optional<std::uint64_t> cosim_latency, cosim_interval;  // measured, when given
    const ReportedLoop* loop(const std::string& name) const;
};

// Delays and latencies of the operators HLS builds, at the table's clock.
struct OperatorLatency {
    std::string file;
    std::string device;
    double period_ns = 10.0, uncertainty_ns = 1.25;
    // By operand width: the smallest listed width >= the operand's, else the largest.
    struct ByWidth {
        std::map<int, double> values;
        double at(int width) const;
    };
    std::map<std::string, ByWidth> delay_ns;  // combinational: add, compare, select, mux_level, mul_lut, mem_read
    std::map<std::string, ByWidth> latency;   // registered cycles: mul_dsp, urem, udiv, mem_read, mem_write, stream_*
    int ports_per_bank = 2;
    std::uint64_t loop_entry_exit = 1;
    bool trip_one_vanishes = true;
    bool flatten_perfect_nests = true;
    struct Tool {
        std::uint64_t auto_pipeline_min_trip_count = 0;  // 0 = never
        bool innermost_only = true;
        std::optional<double> uncertainty_ns;  // the tool's default when it differs from the table's
    };
    std::map<std::string, Tool> tools;  // by tool_name()

    double delay(const std::string& op, int width) const;            // InputError-free: logic_error if absent
    std::uint64_t cycles(const std::string& op, int width) const;    // a registered operator's latency
    const Tool& tool(HlsTool t) const;
    // Usable part of a clock period at `clock_mhz`: the period less the table's uncertainty
    // fraction (Vivado HLS's default 12.5 %).
    double usable_ns(double clock_mhz, HlsTool t) const;
};

// Reads hw_config/operator_latency.yaml (or another file of that schema); InputError naming
// the file and field for anything missing, unknown or out of range.
std::shared_ptr<const OperatorLatency> load_operator_latency(const std::string& path);
std::string default_operator_latency_path();  // hw_config/operator_latency.yaml

}  // namespace hls4pc::graph
