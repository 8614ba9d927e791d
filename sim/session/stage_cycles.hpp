// Each stage's latency-model figures (the schedule source the hw config gives it) in the
// form a dump manifest carries them, so a trace compared with the dump later is held against
// the configuration that wrote it (crosscheck --rtl-vcd, docs/crosscheck.md).
#pragma once

#include <vector>

#include "check/dump_directory.hpp"
#include "graph/graph.hpp"

namespace hls4pc::session {

// The point source first ("input"), then every stage in graph order.
std::vector<check::StageCycles> stage_cycles(const graph::Graph& g);

}  // namespace hls4pc::session
