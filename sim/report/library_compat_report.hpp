// The library-compatibility summary of a graph (check/library_compat.hpp,
// docs/library-compat.md) in `run` and `estimate`: the counts, the inexpressible stages one a
// line, the glue stages counted by kind (their reasons are in the JSON report).
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>

#include "check/library_compat.hpp"

namespace hls4pc::report {

// "library_compat": {mode, ap_int_max_w, counts {library, glue, inexpressible},
// stages[] {stage, kind, function, level, reasons[] {level, what, remedy}}} — every stage.
nlohmann::json library_compat_json(const graph::Graph& g, const check::CompatReport& r, int ap_int_max_w = 1024);
void print_library_compat(std::ostream& out, const graph::Graph& g, const check::CompatReport& r);

}  // namespace hls4pc::report
