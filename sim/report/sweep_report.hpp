// Sweep results as CSV (one row per config), JSON, a Pareto SVG, and the merge of shard
// CSVs back into the unsharded file (docs/sweep.md lists the columns).
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

#include "dse/parameter_space.hpp"
#include "dse/sweep.hpp"

namespace hls4pc::report {

// config, configs, <every column of the space>, cycles_per_frame, samples_per_second,
// latency_cycles, bottleneck, lut, ff, bram18, lutram, dsp, lut_util, ff_util, bram18_util,
// lutram_util, dsp_util, fits, fits_safe, [timed_cycles_per_frame, timed_samples_per_second,
// timed_latency_cycles,] status, reason
std::vector<std::string> sweep_csv_header(const dse::ParameterSpace& space, bool timed);
// `configs`: the size of the whole space (every row carries it, so sweep-merge can tell a
// missing shard).
void write_sweep_csv(std::ostream& out, const dse::ParameterSpace& space, std::size_t configs,
                     const std::vector<dse::SweepRow>& rows, bool timed);
nlohmann::json sweep_json(const dse::ParameterSpace& space, std::size_t configs, const std::string& shard,
                          const std::vector<dse::SweepRow>& rows, bool timed);

// A config as the Pareto plot needs it.
struct ParetoPoint {
    std::size_t config = 0;
    double samples_per_second = 0, lut = 0, bram18 = 0;
    double lut_util = 0, bram18_util = 0;  // of the device: where its limit lies (lut / lut_util)
    bool fits = true;
    std::string parameters;  // "path=value ..." of the columns the config sets
};
// The valid rows; `columns`: the space's (ParameterSpace::columns), aligned to each row's values.
std::vector<ParetoPoint> pareto_points(const std::vector<dse::SweepRow>& rows, const std::vector<std::string>& columns);
// The parameter columns are those between `configs` and `cycles_per_frame`.
std::vector<ParetoPoint> pareto_points_from_csv(const std::string& csv_text, const std::string& file);
// Two panels: throughput against LUTs and against BRAM18. The Pareto front (dse::pareto_front)
// is over the configs that fit the device (blue, joined, labelled #<config>); the others are
// grey dots, those over the device red, and the device's limit a dashed line. Every point's
// tooltip names its config and parameters; a legend under the panels maps each #n on a front
// to its parameter values.
std::string pareto_svg(const std::vector<ParetoPoint>& points, const std::string& title);

// The shard CSVs (their texts, `names` for errors) merged into the unsharded CSV: one header
// (every file's must be the same), rows ordered by `config`, each row byte for byte as in
// its shard. InputError on a mismatched header, a row of another sweep (`configs` differs),
// a duplicate or a missing config index.
std::string merge_sweep_csvs(const std::vector<std::string>& texts, const std::vector<std::string>& names);

// RFC 4180 fields of one CSV line (quotes doubled inside quoted fields).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace hls4pc::report
