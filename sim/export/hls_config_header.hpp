// config.h of an HLS export: one block of #defines a stage, the way HLS projects of
// finn-hlslib / HLS4PC layers carry their template arguments (docs/export-hls.md).
#pragma once

#include <string>

#include "graph/graph.hpp"
#include "timing/estimate.hpp"

namespace hls4pc::hls {

std::string config_header(const graph::Graph& g, const timing::Estimate& e);

}  // namespace hls4pc::hls
