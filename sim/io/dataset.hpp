// Point-cloud data sets in HDF5 (docs/data.md): the modelnet40_ply_hdf5_2048 layout
// (`data` float [B, P, 3], `label` integer [B, 1] or [B], optional `normal`) and the
// ScanObjectNN one (`data` [B, P, 3], `label` [B], optional `mask`), read through the
// HDF5 C++ API. Every problem with a file is an InputError naming the file, the dataset
// and what is wrong; HDF5's own error printing is switched off.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hls4pc::io {

// Limits every file is checked against before anything is allocated (docs/robustness.md):
// ModelNet40's test split is 2468 clouds of 2048 points, ScanObjectNN's 2882 of 2048.
inline constexpr unsigned long long kMaxCloudsPerDataFile = 1000000;
inline constexpr unsigned long long kMaxPointsPerCloud = 1000000;
// Coordinates (clouds x points x 3) one file may make a run read, and a loaded data set
// hold (4 GiB of float): 70 times ModelNet40's test split.
inline constexpr unsigned long long kMaxDatasetValues = 1ull << 30;

struct DatasetOptions {
    int points = 512;                 // points a cloud the model needs
    std::string selection = "first";  // "first": the first `points`; "random": a seeded subsample
                                      // (without replacement, order kept)
    std::uint64_t seed = 0;           // for "random" (own integer RNG: the same on every machine)
    std::size_t limit = 0;            // 0 = all clouds, else the first `limit`
    int classes = 40;                 // labels must be in [0, classes)
};

struct Dataset {
    std::vector<std::vector<float>> clouds;  // each points*3 floats, x y z per point
    std::vector<int> labels;                 // one per cloud
    std::vector<std::string> class_names;    // from shape_names.txt when found (else "class<i>"),
                                             // at least `classes` entries
    std::vector<std::string> files;          // the .h5 files read, in order
    std::string layout;                      // "modelnet40" or "scanobjectnn"
    // What a reader should be told about how files were read (one line each; e.g. a
    // channel-first or more-channel `data`): the io layer does not log, its caller does.
    std::vector<std::string> notes;
    // What describe() reports: the path given to load_dataset and the selection used.
    std::string source;
    std::string selection;
    int points = 0;
    std::uint64_t seed = 0;
    // One line for reports: "N clouds from <path> (layout, first/random P points)".
    std::string describe() const;
};

// `path`: one .h5 file; a list file (*.txt, one .h5 per line: each line is tried relative
// to the list file's folder, then its base name there); a directory (its test_files.txt,
// else all ply_data_test*.h5, else all *.h5, sorted); or a glob(3) pattern (sorted).
// shape_names.txt is looked for beside the files, then beside the list file.
Dataset load_dataset(const std::string& path, const DatasetOptions& options);

// One HDF5 file image in memory (the same checks; no list files, no shape_names.txt: class
// names are "class<i>"). `name` is what errors quote. For tests and the fuzz target.
Dataset load_dataset_image(const void* image, std::size_t size, const std::string& name,
                           const DatasetOptions& options);

// The subsample `selection == "random"` takes of cloud `cloud_index` (its place in the
// loaded order): `points` indices in [0, available), increasing, without repetition.
std::vector<int> random_point_subset(int available, int points, std::uint64_t seed, std::uint64_t cloud_index);

}  // namespace hls4pc::io
