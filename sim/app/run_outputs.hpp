// Files `run` writes besides its report (CSV, SVG, the sized FIFO depths), each atomically.
#pragma once

#include <string>

#include "session/run_session.hpp"

namespace hls4pc::app {

void write_text_file(const std::string& path, const std::string& text);

// `run --write-depths`: a hw config that is the run's hw config (`base:`, absolute) with
// every FIFO's depth (`fifo.depths`, graph order) set to what the SystemC run sized, and
// `model:` when the run's model was given by --model; the comments say which run sized them.
// `run --hw` on it runs at exactly those depths (docs/pipeline.md, "--write-depths").
std::string fifo_depths_config_yaml(const session::RunOptions& options, const session::RunResult& result);

}  // namespace hls4pc::app
