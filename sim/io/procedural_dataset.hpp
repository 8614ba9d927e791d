// A procedural stand-in for ModelNet40 (docs/data.md): clouds of the procedural shape
// classes (shapes/procedural_shapes.hpp) written in exactly the modelnet40_ply_hdf5_2048
// layout.
//
// Deterministic: the same options give byte-identical files on every run and machine — each
// cloud's seed follows from the options alone, the clouds are bit-identical everywhere
// (shapes/), and HDF5 object timestamps are off.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shapes/procedural_shapes.hpp"

namespace hls4pc::io {

inline constexpr int kMaxCloudsPerFile = 2048;  // as the original files

struct ProceduralOptions {
    int classes = 40;           // 1..40: the first `classes` shapes
    int per_class = 0;          // train clouds a class (>= 1)
    int test_per_class = -1;    // test clouds a class (>= 1); -1: ceil(per_class / 4)
    int points = 2048;          // points a cloud
    std::uint64_t seed = 0;
    int files_per_split = 0;    // 0: as few as hold 2048 clouds a file
    int compression = 4;        // gzip level 0..9 for `data` (0: contiguous, uncompressed)
};

struct ProceduralSummary {
    std::vector<std::string> train_files, test_files;  // names relative to the output dir
    std::size_t train_clouds = 0, test_clouds = 0;
};

// Writes DIR/ply_data_train<i>.h5, DIR/ply_data_test<i>.h5, train_files.txt, test_files.txt
// and shape_names.txt. Everything is written into a staging directory beside DIR first and
// moved in only when complete (stale ply_data_train*/ply_data_test*.h5 of an earlier run in
// DIR are removed), so a failure leaves DIR as it was. Bad options or an unwritable DIR ->
// InputError naming the option (--out, --classes, ...) and the value.
ProceduralSummary write_procedural_dataset(const std::string& out_dir, const ProceduralOptions& options);

}  // namespace hls4pc::io
