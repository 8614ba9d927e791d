// The HTML report's dataflow graph, as the Vitis HLS dataflow viewer draws one: a box a stage
// (its busy / stalled-on-input / stalled-on-output share as a bar, the bottleneck outlined),
// an arrow a FIFO labelled with its depth, its most words held and its smallest depth of
// the same throughput. Laid out in layers (a stage one right of its furthest producer),
// the layers snaking in bands so a long pipeline stays on a page.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace hls4pc::report::html {

// From a run or estimate JSON report (its stages[], fifos[] with producer and consumer, and
// throughput.bottleneck). Every stage is one <g class="stage-node">, every FIFO one
// <g class="fifo-edge">; the source and the sink are <g class="io-node">.
std::string dataflow_svg(const nlohmann::json& report);

}  // namespace hls4pc::report::html
