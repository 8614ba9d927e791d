// The command-line options `run`, `estimate`, `export-hls`, `fold` and `sweep` share:
// which model, which hardware config, which weights (session::PipelineOptions, which also
// loads them and builds the graph).
#pragma once

#include <CLI/CLI.hpp>

#include "session/pipeline_setup.hpp"

namespace hls4pc::app {

void add_pipeline_options(CLI::App* cmd, session::PipelineOptions& o);
// --schedule, --hls-tool and --library-strict alone (fold and sweep, which take their own
// other options); add_pipeline_options includes them.
void add_schedule_options(CLI::App* cmd, session::PipelineOptions& o);

}  // namespace hls4pc::app
