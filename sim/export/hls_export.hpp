// `export-hls`: what an HLS project of the accelerator needs from a trained model and a
// folding (docs/export-hls.md):
//   config.h                 #defines per stage: channels, pixels, PE, SIMD, every format
//                            (bits, int bits, sign, AP_ quantization and overflow mode),
//                            memory depths, expected cycles from the latency models
//   weights.h                includes every layer's header
//   <ident>_params.h         one MVAU layer's memories as initialised arrays:
//                            weights ap_uint<P> [PE][SIMD][WMEM], biases ap_uint<P> [PE][TMEM]
//   hex/<ident>_weights.hex  the same memories, one entry a line, in pe, simd, tile order
//   hex/<ident>_bias.hex     (biases: pe, then nf) — the dump format, raw two's complement
//   manifest.json            what each layer's files hold (read back by read_hls_export)
// <ident> is the stage name as a C identifier ("s1.pre0.net1" -> s1_pre0_net1); macros use
// it in upper case. The layout is spec section 3's: weight (o, c) at
// [o % PE][c % SIMD][(o / PE) * SF + c / SIMD], bias o at [o % PE][o / PE].
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "kernels/mvau.hpp"
#include "timing/estimate.hpp"
#include "util/staged_directory.hpp"

namespace hls4pc::hls {

inline constexpr const char* kExportManifest = "manifest.json";
inline constexpr const char* kExportSchema = "hls4pc-sim/hls-export/1";

// "s1.pre0.net1" -> "s1_pre0_net1": every character outside [A-Za-z0-9_] becomes '_', a
// leading digit gets a 'L' before it.
std::string c_identifier(const std::string& stage_name);
// The identifier in upper case: the prefix of the stage's macros ("S1_PRE0_NET1").
std::string macro_prefix(const std::string& stage_name);

// Writes the files above into `out` (the caller commits). `e` is timing::estimate(g).
// `layer_headers` false: no weights.h / <ident>_params.h (a project writes its own,
// weights/<ident>.h, which the manifest then names).
void write_hls_export(StagedDirectory& out, const graph::Graph& g, const timing::Estimate& e,
                      bool layer_headers = true);

// A [rows][cols][depth] memory of raws as a nested C initialiser, 16 entries a line, each
// `bits` wide in hex ("0x1f"); `col_name` nullptr: [rows][depth].
void write_c_array(std::ostream& o, const std::vector<std::int64_t>& mem, int bits, std::size_t rows,
                   std::size_t cols, std::size_t depth, const char* row_name, const char* col_name);
// "0x1f": the low `bits` bits of raw, zero-padded to ceil(bits/4) digits.
std::string hex_entry(std::int64_t raw, int bits);

// One layer as read back from an export: its shape and formats from the manifest, its
// memories from the hex files (raws sign-extended as their formats say).
struct ExportedLayer {
    std::string stage, layer;
    kernels::MvauConfig config;  // channels, PE, SIMD and the six formats
    kernels::MvauWeights memories;
};
// Throws InputError naming the file (and line) that does not match the manifest.
std::vector<ExportedLayer> read_hls_export(const std::string& dir);

}  // namespace hls4pc::hls
