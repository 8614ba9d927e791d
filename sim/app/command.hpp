// Each subcommand lives in its own file and registers itself with the CLI: it declares its
// options on a CLI11 subcommand and sets `run`, which returns the process exit code
// (0 success, 1 "compared and different" where that applies; InputError becomes 2).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace hls4pc::app {

using CommandRun = std::function<int()>;
using CommandAdder = void (*)(CLI::App& parent, CommandRun& run);

// The list of subcommands, in the order `--help` shows them.
void add_crosscheck_command(CLI::App& parent, CommandRun& run);
void add_stage_command(CLI::App& parent, CommandRun& run);
void add_run_command(CLI::App& parent, CommandRun& run);
void add_estimate_command(CLI::App& parent, CommandRun& run);
void add_make_dataset_command(CLI::App& parent, CommandRun& run);
void add_sweep_command(CLI::App& parent, CommandRun& run);
void add_sweep_merge_command(CLI::App& parent, CommandRun& run);
void add_fold_command(CLI::App& parent, CommandRun& run);
void add_calibrate_command(CLI::App& parent, CommandRun& run);
void add_export_hls_command(CLI::App& parent, CommandRun& run);
void add_info_command(CLI::App& parent, CommandRun& run);

inline constexpr CommandAdder kCommands[] = {
    &add_run_command,
    &add_estimate_command,
    &add_crosscheck_command,
    &add_export_hls_command,
    &add_stage_command,
    &add_info_command,
    &add_make_dataset_command,
    &add_sweep_command,
    &add_sweep_merge_command,
    &add_fold_command,
    &add_calibrate_command,
};

}  // namespace hls4pc::app
