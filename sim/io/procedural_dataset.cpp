#include "io/procedural_dataset.hpp"

#include <H5Cpp.h>
#include <fcntl.h>  // AT_FDCWD
#include <stdio.h>  // renameat2, RENAME_EXCHANGE
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fnmatch.h>
#include <fstream>
#include <set>

#include "io/hdf5_errors.hpp"
#include "shapes/procedural_shapes.hpp"
#include "util/error.hpp"
#include "util/interrupt_cleanup.hpp"
#include "util/splitmix.hpp"

namespace hls4pc::io {

namespace fs = std::filesystem;

namespace {

std::uint64_t mix64(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// The seed of cloud `index` of class `label` in a split: independent of the clouds around it,
// so a data set's clouds do not change with the number a class has.
std::uint64_t cloud_seed(std::uint64_t seed, int split, int label, std::uint64_t index) {
    std::uint64_t h = mix64(seed ^ 0x243f6a8885a308d3ull);
    h = mix64(h ^ (std::uint64_t)(split + 1));
    h = mix64(h ^ (std::uint64_t)(label + 1) * 0x100000001b3ull);
    return mix64(h ^ (index + 1) * 0xc2b2ae3d27d4eb4full);
}

struct SplitPlan {
    const char* name;  // "train" / "test"
    int id;
    int per_class;
};

// One split: clouds (label, index) shuffled with the seed, in `files` files.
std::vector<std::string> write_split(const fs::path& dir, const SplitPlan& sp, const ProceduralOptions& o, int files) {
    std::vector<std::pair<int, int>> order;
    for (int c = 0; c < o.classes; ++c)
        for (int i = 0; i < sp.per_class; ++i) order.push_back({c, i});
    SplitMix64 shuffle{mix64(o.seed ^ 0x13198a2e03707344ull) ^ (std::uint64_t)sp.id};
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[(std::size_t)shuffle.below(i)]);

    std::vector<std::string> names;
    const std::size_t n = order.size();
    const hsize_t P = (hsize_t)o.points;
    for (int f = 0; f < files; ++f) {
        const std::size_t begin = n * (std::size_t)f / (std::size_t)files, end = n * (std::size_t)(f + 1) / (std::size_t)files;
        const hsize_t B = end - begin;
        const std::string name = std::string("ply_data_") + sp.name + std::to_string(f) + ".h5";
        const std::string path = (dir / name).string();
        try {
            H5::FileCreatPropList fcpl;
            H5Pset_obj_track_times(fcpl.getId(), 0);  // the root group: no timestamps either
            H5::H5File file(path, H5F_ACC_TRUNC, fcpl);

            const hsize_t ddims[3] = {B, P, 3};
            H5::DataSpace dspace(3, ddims);
            H5::DSetCreatPropList dcpl;
            H5Pset_obj_track_times(dcpl.getId(), 0);
            if (o.compression > 0 && B > 0) {
                const hsize_t chunk[3] = {1, P, 3};
                dcpl.setChunk(3, chunk);
                dcpl.setShuffle();
                dcpl.setDeflate(o.compression);
            }
            H5::DataSet data = file.createDataSet("data", H5::PredType::IEEE_F32LE, dspace, dcpl);
            std::vector<std::uint8_t> labels;
            const hsize_t cdims[3] = {1, P, 3};
            H5::DataSpace mem(3, cdims);
            for (std::size_t k = begin; k < end; ++k) {
                const auto [label, index] = order[k];
                const std::vector<float> cloud =
                    shapes::procedural_cloud(label, o.points, cloud_seed(o.seed, sp.id, label, (std::uint64_t)index));
                const hsize_t off[3] = {(hsize_t)(k - begin), 0, 0};
                H5::DataSpace sel(dspace);
                sel.selectHyperslab(H5S_SELECT_SET, cdims, off);
                data.write(cloud.data(), H5::PredType::NATIVE_FLOAT, mem, sel);
                labels.push_back((std::uint8_t)label);
            }

            const hsize_t ldims[2] = {B, 1};
            H5::DataSpace lspace(2, ldims);
            H5::DSetCreatPropList lcpl;
            H5Pset_obj_track_times(lcpl.getId(), 0);
            H5::DataSet lab = file.createDataSet("label", H5::PredType::STD_U8LE, lspace, lcpl);
            if (B > 0) lab.write(labels.data(), H5::PredType::NATIVE_UINT8);
            file.close();
        } catch (const H5::Exception& e) {
            std::string why = hdf5_reason();
            if (why.empty()) why = e.getDetailMsg();
            throw InputError("--out " + dir.string() + ": cannot write " + path + " (HDF5: " + why + ")");
        }
        names.push_back(name);
    }
    return names;
}

void write_text(const fs::path& path, const std::vector<std::string>& lines) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    for (const auto& l : lines) out << l << '\n';
    out.flush();
    if (!out) throw InputError(path.string() + ": cannot write: " + std::strerror(errno));
}

int files_for(const char* option_split, std::size_t clouds, int requested) {
    if (requested == 0) return (int)std::max<std::size_t>(1, (clouds + kMaxCloudsPerFile - 1) / kMaxCloudsPerFile);
    if ((std::size_t)requested > clouds)
        throw InputError("--files-per-split " + std::to_string(requested) + ": the " + option_split + " split has only " +
                         std::to_string(clouds) + " clouds, expected at most " + std::to_string(clouds) + " files");
    if ((clouds + (std::size_t)requested - 1) / (std::size_t)requested > (std::size_t)kMaxCloudsPerFile)
        throw InputError("--files-per-split " + std::to_string(requested) + ": the " + option_split + " split's " +
                         std::to_string(clouds) + " clouds would need more than " + std::to_string(kMaxCloudsPerFile) +
                         " a file, expected at least " +
                         std::to_string((clouds + kMaxCloudsPerFile - 1) / kMaxCloudsPerFile) + " files");
    return requested;
}

}  // namespace

ProceduralSummary write_procedural_dataset(const std::string& out_dir, const ProceduralOptions& options) {
    ProceduralOptions o = options;
    auto bad = [](const std::string& opt, long long v, const std::string& expected) {
        throw_bad_value(opt, std::to_string(v), expected);
    };
    if (o.classes < 1 || o.classes > shapes::kProceduralClassCount) bad("--classes", o.classes, "1..40");
    if (o.per_class < 1 || o.per_class > 100000) bad("--per-class", o.per_class, "1..100000 clouds a class");
    if (o.test_per_class == -1) o.test_per_class = (o.per_class + 3) / 4;
    if (o.test_per_class < 1 || o.test_per_class > 100000)
        bad("--test-per-class", o.test_per_class, "1..100000 clouds a class");
    if (o.points < 1 || o.points > 100000) bad("--points", o.points, "1..100000 points a cloud");
    if (o.files_per_split < 0) bad("--files-per-split", o.files_per_split, "0 (automatic) or more");
    if (o.compression < 0 || o.compression > 9) bad("--compress", o.compression, "a gzip level 0..9");
    const std::size_t n_train = (std::size_t)o.classes * (std::size_t)o.per_class;
    const std::size_t n_test = (std::size_t)o.classes * (std::size_t)o.test_per_class;
    const int train_files = files_for("train", n_train, o.files_per_split);
    const int test_files = files_for("test", n_test, o.files_per_split);
    silence_hdf5();

    if (out_dir.empty()) throw_bad_value("--out", out_dir, "a directory");
    fs::path out = fs::path(out_dir).lexically_normal();
    if (out.filename().empty()) out = out.parent_path();  // a trailing '/'
    const std::string where = "--out " + out_dir;
    std::error_code ec;
    if (fs::exists(out, ec) && !fs::is_directory(out, ec))
        throw InputError(where + ": exists and is not a directory");
    if (!out.parent_path().empty()) {
        fs::create_directories(out.parent_path(), ec);
        if (ec) throw InputError(where + ": cannot create " + out.parent_path().string() + ": " + ec.message());
    }
    const fs::path staging = out.string() + ".tmp." + std::to_string(::getpid());
    InterruptCleanup staging_cleanup(staging.string());  // Ctrl-C removes it and its partial .h5
    fs::remove_all(staging, ec);
    if (!fs::create_directory(staging, ec) || ec)
        throw InputError(where + ": cannot create the staging directory " + staging.string() + ": " +
                         (ec ? ec.message() : std::string("it exists")));

    ProceduralSummary sum;
    try {
        sum.train_files = write_split(staging, {"train", 0, o.per_class}, o, train_files);
        sum.test_files = write_split(staging, {"test", 1, o.test_per_class}, o, test_files);
        sum.train_clouds = n_train;
        sum.test_clouds = n_test;
        write_text(staging / "train_files.txt", sum.train_files);
        write_text(staging / "test_files.txt", sum.test_files);
        const auto& all_names = shapes::procedural_class_names();
        std::vector<std::string> names(all_names.begin(), all_names.begin() + o.classes);
        write_text(staging / "shape_names.txt", names);

        // Move into place: the whole directory when DIR is new (or empty). Else DIR's other
        // files join the new data set as hard links in the staging directory, which then
        // swaps names with DIR in one step (renameat2 RENAME_EXCHANGE): even kill -9 finds
        // one whole data set, never a mix; the earlier one goes with the staging name.
        // Where that cannot be done (subdirectories, another file system's rules), file by
        // file (each rename atomic), then stale data files of an earlier run go; an
        // interrupt amid those renames would leave a mix of two data sets.
        const InterruptShield shield;
        const bool fresh = !fs::exists(out, ec) || fs::is_empty(out, ec);
        const auto ours = [](const std::string& name) {
            return ::fnmatch("ply_data_train*.h5", name.c_str(), 0) == 0 ||
                   ::fnmatch("ply_data_test*.h5", name.c_str(), 0) == 0;
        };
        std::set<std::string> written;
        for (const auto& e : fs::directory_iterator(staging)) written.insert(e.path().filename().string());
        bool swapped = false;
        if (!fresh) {
            bool linked = true;
            for (const auto& e : fs::directory_iterator(out)) {
                const std::string name = e.path().filename().string();
                if (written.count(name) || ours(name)) continue;  // replaced, or stale
                if (!e.is_regular_file(ec) || ::link(e.path().c_str(), (staging / name).c_str()) != 0) {
                    linked = false;
                    break;
                }
            }
            swapped = linked && ::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, out.c_str(), RENAME_EXCHANGE) == 0;
            if (swapped) fs::remove_all(staging, ec);  // the earlier data set
        }
        if (!swapped && fresh) {
            fs::rename(staging, out, ec);  // replaces an empty directory
            if (ec) throw InputError(where + ": cannot move " + staging.string() + " into place: " + ec.message());
        } else if (!swapped) {
            for (const auto& name : written) {
                fs::rename(staging / name, out / name, ec);
                if (ec) throw InputError(where + ": cannot move " + name + " into place: " + ec.message());
            }
            std::vector<fs::path> stale;
            for (const auto& e : fs::directory_iterator(out)) {
                const std::string name = e.path().filename().string();
                if (ours(name) && !written.count(name)) stale.push_back(e.path());
            }
            for (const auto& p : stale) fs::remove(p, ec);
            fs::remove_all(staging, ec);
        }
    } catch (...) {
        fs::remove_all(staging, ec);
        throw;
    }
    return sum;
}

}  // namespace hls4pc::io