// The parts of export-hls --project (hls_project.hpp) that do not depend on the stage
// functions: each MVAU's memories (weights/), the build and run scripts and the README.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "export/hls_project.hpp"

namespace hls4pc::hls {

struct ProjectLayout {
    int in_bits = 0, out_bits = 0;         // the top's point and label words
    std::uint64_t in_words = 0, out_words = 0;  // a frame
    std::string input_file;                 // the points' dump file name
    std::vector<std::string> stage_units;   // stages_<k>.cpp
};

// weights/<ident>.h, weights/<ident>.cpp (C simulation: packed words unpacked at start-up),
// weights/<ident>_rom.h (synthesis: the library-shaped ROM initialiser).
void write_project_weights(StagedDirectory& out, const graph::Graph& g);

// Makefile.csim, run_csim.sh, run_hls.tcl, README.md.
void write_project_scripts(StagedDirectory& out, const graph::Graph& g, const ProjectLayout& layout,
                           const ProjectOptions& o);

}  // namespace hls4pc::hls
