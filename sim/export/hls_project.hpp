// `export-hls --project DIR`: an HLS project of the whole accelerator built from the
// library's unmodified kernels (docs/export-hls.md). It holds, beside export-hls' files
// (config.h, hex/, manifest.json):
//   top.cpp, top.h        hls4pc_top: one DATAFLOW region, one stage function a graph stage,
//                         `#pragma HLS STREAM depth=` from the simulator's FIFO sizing,
//                         AXI-stream points in, label out
//   stages.h, stages_<k>.cpp  the stage functions (each kind's descriptor writes its body:
//                         library kernels, MaxPool1D chains, glue), split over translation
//                         units so g++ and the HLS front end compile them in parallel
//   glue.hpp              what the library has no kernel for (split, DWC, requant, add,
//                         label select, the grouper's word <-> struct conversions)
//   weights/<ident>.{h,cpp}, weights/<ident>_rom.h
//                         each MVAU's memories: for C simulation packed FINN-style (SIMD
//                         lanes a word, per PE and tile) as plain 64-bit integers, unpacked
//                         at start-up into the library's [PE][SIMD][tile] arrays (g++ compiles
//                         them in seconds); for synthesis the same memory as one
//                         `static const ap_uint<W>` ROM initialiser (_rom.h)
//   tb.cpp, tb_streams.h  the testbench: a `run --dump-dir` directory's points in, every
//                         inter-stage stream out as a dump directory (manifest.json)
//   csim/hls_stream.h, csim_tap.hpp   the C-sim stream model (g++ only) and the stream tap
//   Makefile.csim, run_csim.sh DUMP_DIR OUT_DIR    g++ C simulation
//   run_hls.tcl           csim, csynth, cosim, export (Vivado HLS 2019.2 / Vitis HLS)
//   README.md
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "timing/estimate.hpp"
#include "util/staged_directory.hpp"

namespace hls4pc::hls {

struct ProjectOptions {
    std::vector<std::uint64_t> depths;  // per graph channel, words (STREAM depth)
    std::string depths_method;          // how they were sized, for the comments
    std::string part = "xc7z045ffg900-2";
    int stage_units = 6;                // translation units the stage functions spread over
};

// Throws InputError naming every stage the unmodified library cannot build (and why), or
// a graph the project cannot wire (not one point input and one label output).
void write_hls_project(StagedDirectory& out, const graph::Graph& g, const timing::Estimate& e,
                       const ProjectOptions& o);

}  // namespace hls4pc::hls
