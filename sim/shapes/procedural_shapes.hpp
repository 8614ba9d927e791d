// The procedural stand-in for ModelNet40's classes (docs/data.md): 40 geometric shapes and
// the clouds sampled on their surfaces (procedural_shapes.cpp). io/procedural_dataset writes
// them in the ModelNet40 file layout.
//
// Deterministic: the same label, point count and seed give the same floats on every run and
// machine (one integer RNG, own sin/cos, no FMA contraction: shapes/surface_sampling.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hls4pc::shapes {

inline constexpr int kProceduralClassCount = 40;

// The 40 class names, label i = entry i (shape_names.txt).
const std::vector<std::string>& procedural_class_names();

// One cloud of class `label` in [0, 40): points sampled on the shape's surface, a random
// anisotropic scale, a random rotation about the up axis (y) with a small tilt, a little
// noise, then centred and scaled into the unit sphere as ModelNet40 is. points*3 floats
// (x y z), max norm 1. `cloud_seed` fully determines it.
std::vector<float> procedural_cloud(int label, int points, std::uint64_t cloud_seed);

}  // namespace hls4pc::shapes
