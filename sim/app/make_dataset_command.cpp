// `hls4pc-sim make-dataset`: a procedural ModelNet40 stand-in in the modelnet40_ply_hdf5_2048
// layout (docs/data.md), byte-identical for the same arguments.
#include <iostream>
#include <memory>

#include "app/command.hpp"
#include "io/procedural_dataset.hpp"

namespace hls4pc::app {

namespace {
struct MakeDatasetOptions {
    std::string out;
    io::ProceduralOptions p;
};

int run_make_dataset(const MakeDatasetOptions& o) {
    const io::ProceduralSummary s = io::write_procedural_dataset(o.out, o.p);
    std::cout << "wrote " << o.out << ": " << s.train_clouds << " train clouds in " << s.train_files.size()
              << " file(s), " << s.test_clouds << " test clouds in " << s.test_files.size() << " file(s), "
              << o.p.classes << " classes, " << o.p.points << " points a cloud, seed " << o.p.seed << "\n";
    return 0;
}
}  // namespace

void add_make_dataset_command(CLI::App& parent, CommandRun& run) {
    auto opts = std::make_shared<MakeDatasetOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "make-dataset", "write a procedural 40-class point-cloud data set in the ModelNet40 HDF5 layout");
    cmd->add_option("--out", opts->out, "output directory (created; written atomically)")->required();
    cmd->add_option("--classes", opts->p.classes, "number of shape classes (the first N of the 40)")
        ->check(CLI::Range(1, shapes::kProceduralClassCount))
        ->capture_default_str();
    cmd->add_option("--per-class", opts->p.per_class, "train clouds a class")->required()->check(CLI::Range(1, 100000));
    cmd->add_option("--test-per-class", opts->p.test_per_class, "test clouds a class (default: per-class / 4, rounded up)")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--points", opts->p.points, "points a cloud")->check(CLI::Range(1, 100000))->capture_default_str();
    cmd->add_option("--seed", opts->p.seed, "seed (the same seed gives byte-identical files)")
        ->check(CLI::Validator(
            [](std::string& v) {
                return !v.empty() && v.size() <= 20 && v.find_first_not_of("0123456789") == std::string::npos
                           ? std::string()
                           : "Value " + v + " is not an integer in [0, 2^64)";
            },
            "0..2^64-1"))
        ->capture_default_str();
    cmd->add_option("--files-per-split", opts->p.files_per_split,
                    "files a split (default: as few as hold 2048 clouds a file)")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--compress", opts->p.compression, "gzip level of 'data' (0: uncompressed, contiguous)")
        ->check(CLI::Range(0, 9))
        ->capture_default_str();
    cmd->callback([&run, opts] { run = [opts] { return run_make_dataset(*opts); }; });
}

}  // namespace hls4pc::app
