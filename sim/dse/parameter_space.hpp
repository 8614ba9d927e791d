// Design-space parameters: paths into a hardware config (graph::HwSpec) and the sets of
// configs a sweep (or fold, calibrate) evaluates. docs/sweep.md describes the paths, the
// wildcards, `--set` and the grid file.
//
// A path names one field of the hardware config:
//   <layer>.pe | <layer>.simd | <layer>.relu_simd     integers (pe, simd >= 1; relu_simd >= 0)
//   <layer>.res_type                                   lut | dsp
//   <layer>.ram_style                                  auto | block | distributed
//   knn.pes                                            integer >= 1
//   clock_mhz                                          number in [1, 2000]
//   fifo.default_depth                                 auto | integer >= 1
//   latency.<kind or stage>.ii                         fold | integer >= 1
//   latency.<kind or stage>.depth                      integer >= 0
// <layer> is an MVAU layer name (docs/model-config.md: embed, s1.transfer, s1.pre0.net1,
// fc1, ...) or `default`. Wildcards (need the model's layer names):
//   *.<field>        every MVAU layer of the model
//   <prefix>.*.<field>  every layer whose name starts with "<prefix>." (s1.*.simd: stage s1's
//                    layers; s3.pre1.*.pe: both layers of block s3.pre1)
// Every error is an InputError naming the path and the value and what was expected.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "graph/hw_spec.hpp"
#include "graph/model_spec.hpp"

namespace hls4pc::dse {

// True for a path with a `*` layer wildcard.
bool is_wildcard(const std::string& path);

// The concrete paths a path stands for: itself, or one per matching layer for a wildcard
// (InputError when a wildcard matches no layer).
std::vector<std::string> expand_path(const std::string& path, const std::vector<std::string>& layers);

// Checks a path's shape (field known, layer known when `layers` is given — `default` is
// always accepted; latency keys are the builder's to check, against the graph's stages)
// without a value.
void validate_path(const std::string& path, const std::vector<std::string>* layers = nullptr);

// Sets one field. A layer without its own entry starts from the `default` entry (else the
// builder's default folding, PE = SIMD = 1) so only the named field changes. Wildcard paths
// throw here: use the overload with the layer names.
void apply(graph::HwSpec& hw, const std::string& path, const std::string& value);
void apply(graph::HwSpec& hw, const std::string& path, const std::string& value,
           const std::vector<std::string>& layers);

// One swept parameter: a path and the values it takes, in the order given.
struct Axis {
    std::string path;
    std::vector<std::string> values;
};

// "PATH=V1,V2,..." (values trimmed, none empty) -> an axis. A value may be an integer range:
// "A..B" (every integer), "A..B:S" (every S-th from A), "A..B:xF" (A, A*F, ... up to B), so
// "pe=1,2,4..64:x2" is 1, 2, 4, 8, 16, 32, 64. InputError on a malformed spec.
Axis parse_set(const std::string& spec);

// A set of configs: the listed `points` (each sets some of the columns) crossed with the
// `axes` (the cross product, first axis slowest). No points = one empty point; no axes = the
// points alone. Config i = points[i / P] combined with the axes' combination i % P, where P
// is the product of the axes' sizes. Columns: the points' paths (first-seen order), then the
// axes' paths; a path appears once (a path in both, or twice, is an InputError when built).
struct ParameterSpace {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> points;  // values aligned to `columns`, "" = unset
    std::vector<Axis> axes;                        // axes[j].path == columns[point_columns + j]

    std::size_t size() const;
    // The values of config `index` aligned to `columns` ("" = left as the base config has it).
    std::vector<std::string> values(std::size_t index) const;
    // Applies config `index` to `hw`: wildcard paths first (`*.` before `prefix.*.`), then
    // concrete paths, each group in column order, so `*.pe=4` with `embed.pe=1` gives embed 1.
    void apply_to(graph::HwSpec& hw, std::size_t index, const std::vector<std::string>& layers) const;

    // Adds an axis (a `--set`); InputError if its path is already a column.
    void add_axis(Axis axis);
    // Validates every column's path and every value (by applying it to a copy of `hw`), so a
    // typo fails before the sweep starts rather than as thousands of invalid points.
    void validate(const graph::HwSpec& hw, const std::vector<std::string>& layers) const;
};

// Reads a grid file:  set: {path: [v, ...] | v, ...}   and/or   points: [{path: v, ...}, ...]
// Unknown fields are errors; errors name the file and field.
ParameterSpace load_grid(const std::string& path);

// The grid file (optional, "" = none) and then the `--set` axes, in order.
ParameterSpace make_space(const std::string& grid_file, const std::vector<std::string>& set_specs);

}  // namespace hls4pc::dse
