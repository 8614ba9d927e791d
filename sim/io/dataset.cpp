#include "io/dataset.hpp"

#include <H5Cpp.h>
#include <fnmatch.h>
#include <glob.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "io/hdf5_errors.hpp"
#include "util/ascii.hpp"
#include "util/file_stamp.hpp"
#include "util/error.hpp"
#include "util/splitmix.hpp"

namespace hls4pc::io {

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------
// Small helpers

bool has_glob_chars(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

std::string dims_text(const std::vector<hsize_t>& d) {
    std::string s = "[";
    for (std::size_t i = 0; i < d.size(); ++i) s += (i ? ", " : "") + std::to_string(d[i]);
    return s + "]";
}



// ---------------------------------------------------------------------------------------
// Which files

struct Source {
    std::vector<std::string> files;
    std::vector<std::string> name_dirs;  // where to look for shape_names.txt, in order
};

std::vector<std::string> read_list_file(const fs::path& list) {
    std::ifstream in(list);
    if (!in) throw InputError(list.string() + ": cannot open the list file");
    const fs::path dir = list.parent_path();
    std::vector<std::string> out;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        const std::string entry = ascii_trim(line);
        if (entry.empty() || entry[0] == '#') continue;
        const fs::path p(entry);
        // As written (relative to the list file's folder), then its base name in that folder
        // (the original list files name "data/modelnet40_ply_hdf5_2048/ply_data_test0.h5").
        std::vector<fs::path> tried{p.is_absolute() ? p : dir / p};
        if (dir / p.filename() != tried[0]) tried.push_back(dir / p.filename());
        bool found = false;
        for (const auto& t : tried) {
            std::error_code ec;
            if (fs::is_regular_file(t, ec)) {
                out.push_back(t.string());
                found = true;
                break;
            }
        }
        if (!found) {
            std::string where;
            for (std::size_t i = 0; i < tried.size(); ++i) where += (i ? " or " : "") + tried[i].string();
            throw InputError(list.string() + ":" + std::to_string(n) + ": names '" + entry +
                             "', which does not exist (looked for " + where + ")");
        }
    }
    return out;
}

std::vector<std::string> files_matching(const fs::path& dir, const char* pattern) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (::fnmatch(pattern, name.c_str(), 0) == 0 && e.is_regular_file(ec)) out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

Source resolve(const std::string& path) {
    Source s;
    std::error_code ec;
    const fs::path p(path);
    if (fs::is_directory(p, ec)) {
        const fs::path list = p / "test_files.txt";
        if (fs::is_regular_file(list, ec)) {
            s.files = read_list_file(list);
            if (s.files.empty()) throw InputError(list.string() + ": the list file names no files");
        } else {
            s.files = files_matching(p, "ply_data_test*.h5");
            if (s.files.empty()) s.files = files_matching(p, "*.h5");
            if (s.files.empty())
                throw InputError(path + ": no data in this directory (expected test_files.txt, ply_data_test*.h5 "
                                        "or *.h5 files)");
        }
        s.name_dirs.push_back(p.string());
    } else if (fs::exists(p, ec)) {
        if (p.extension() == ".txt") {
            s.files = read_list_file(p);
            if (s.files.empty()) throw InputError(path + ": the list file names no files");
        } else {
            s.files.push_back(path);
        }
    } else if (has_glob_chars(path)) {
        glob_t g{};
        const int rc = ::glob(path.c_str(), 0, nullptr, &g);
        if (rc == 0)
            for (std::size_t i = 0; i < g.gl_pathc; ++i) s.files.push_back(g.gl_pathv[i]);
        ::globfree(&g);
        if (rc == GLOB_NOMATCH || (rc == 0 && s.files.empty()))
            throw InputError(path + ": no files match this pattern");
        if (rc != 0) throw InputError(path + ": cannot expand this pattern (glob error " + std::to_string(rc) + ")");
        std::sort(s.files.begin(), s.files.end());
    } else {
        throw InputError(path + ": no such data file or directory (expected an .h5 file, a list file, a "
                                "directory or a glob pattern)");
    }
    // shape_names.txt beside the files first, then beside the list file.
    std::vector<std::string> dirs;
    for (const auto& f : s.files) dirs.push_back(fs::path(f).parent_path().string());
    if (!fs::is_directory(p, ec) && p.extension() == ".txt") dirs.push_back(p.parent_path().string());
    for (auto& d : dirs) {
        if (d.empty()) d = ".";
        if (std::find(s.name_dirs.begin(), s.name_dirs.end(), d) == s.name_dirs.end()) s.name_dirs.push_back(d);
    }
    return s;
}

// ---------------------------------------------------------------------------------------
// One file

std::string type_text(const H5::DataType& t) {
    const std::string bits = std::to_string(t.getSize() * 8) + "-bit ";
    switch (t.getClass()) {
        case H5T_INTEGER: return bits + "integer";
        case H5T_FLOAT: return bits + "float";
        case H5T_STRING: return "string";
        case H5T_COMPOUND: return "compound";
        case H5T_ENUM: return "enum";
        case H5T_ARRAY: return "array";
        case H5T_BITFIELD: return "bitfield";
        case H5T_OPAQUE: return "opaque";
        default: return "unsupported";
    }
}

// "a, b, c" — the first 20 members of the root group, for error messages.
std::string member_list(const H5::H5File& f) {
    const hsize_t n = f.getNumObjs();
    std::string found;
    for (hsize_t i = 0; i < n && i < 20; ++i) found += (found.empty() ? "" : ", ") + f.getObjnameByIdx(i);
    if (n > 20) found += ", ... (" + std::to_string(n) + " in all)";
    return found;
}

struct FileContext {
    const std::string& file;
    [[noreturn]] void fail(const std::string& dataset, const std::string& what) const {
        throw InputError(file + ": dataset '" + dataset + "': " + what);
    }
};

H5::DataSet open_dataset(const H5::H5File& f, const FileContext& ctx, const std::string& name) {
    if (!f.nameExists(name)) {
        const std::string found = member_list(f);
        throw InputError(ctx.file + ": no dataset '" + name + "' (the file has: " + (found.empty() ? "nothing" : found) +
                         "); expected the ModelNet40 layout (data, label[, normal]) or ScanObjectNN's "
                         "(data, label[, mask])");
    }
    if (f.childObjType(name) != H5O_TYPE_DATASET) ctx.fail(name, "is not a dataset (a group or named type)");
    return f.openDataSet(name);
}

std::vector<hsize_t> dims_of(const H5::DataSet& ds) {
    const H5::DataSpace sp = ds.getSpace();
    if (!sp.isSimple()) return {};
    std::vector<hsize_t> d((std::size_t)sp.getSimpleExtentNdims());
    if (!d.empty()) sp.getSimpleExtentDims(d.data());
    return d;
}

struct FileReadState {
    std::size_t wanted;  // clouds still wanted (SIZE_MAX: all)
    int max_label = -1;
    std::string max_label_file;
};

std::string read_open_file(const H5::H5File& f, const std::string& file, const DatasetOptions& o, Dataset& out,
                           FileReadState& st);

// Reads one file into `out` (appending); returns its layout.
std::string read_file_once(const std::string& file, const DatasetOptions& o, Dataset& out, FileReadState& st) {
    std::error_code ec;
    if (!fs::exists(file, ec)) throw InputError(file + ": no such data file");
    if (fs::is_directory(file, ec)) throw InputError(file + ": is a directory, expected an HDF5 data file");
    try {
        bool is_hdf5 = false;
        try {
            is_hdf5 = H5::H5File::isHdf5(file);
        } catch (const H5::Exception&) {
            hdf5_reason();
            is_hdf5 = false;
        }
        if (!is_hdf5) {
            const auto size = fs::file_size(file, ec);
            throw InputError(file + ": not an HDF5 file (" + (ec ? std::string("unreadable") : std::to_string(size) + " bytes") +
                             " without the HDF5 signature)");
        }
        H5::H5File f;
        try {
            f.openFile(file, H5F_ACC_RDONLY);
        } catch (const H5::Exception& e) {
            throw InputError(file + ": cannot open this HDF5 file, it is truncated or damaged (HDF5: " + hdf5_detail(e) +
                             ")");
        }
        return read_open_file(f, file, o, out, st);
    } catch (const H5::Exception& e) {
        throw InputError(file + ": cannot read the data (the file may be truncated or damaged; HDF5: " +
                         hdf5_detail(e) + ")");
    }
}

// read_file_once, refused when the file changed while it was read.
std::string read_file(const std::string& file, const DatasetOptions& o, Dataset& out, FileReadState& st) {
    return read_unchanged(file, "data file", [&] { return read_file_once(file, o, out, st); });
}

// Whether a dataset has storage at all: one that was declared but never written reads as
// its fill value everywhere (a huge all-zero data set from a tiny file).
bool never_written(const H5::DataSet& ds) {
    H5D_space_status_t status = H5D_SPACE_STATUS_ERROR;
    if (H5Dget_space_status(ds.getId(), &status) < 0) {
        hdf5_reason();
        return false;
    }
    return status == H5D_SPACE_STATUS_NOT_ALLOCATED;
}

// Reads the clouds of one open file into `out` (appending); returns its layout.
std::string read_open_file(const H5::H5File& f, const std::string& file, const DatasetOptions& o, Dataset& out,
                           FileReadState& st) {
    const FileContext ctx{file};
    std::string layout;
    {
        layout = f.nameExists("mask") ? "scanobjectnn" : "modelnet40";

        // data: float [B, P, 3] (x y z per point); also [B, P, C] with more channels after
        // x y z (3 < C <= 9: normals, colours), and channel-first [B, C, P] (3 <= C <= 9,
        // P > 9): told apart by which dimension is the channels', and said once a file.
        H5::DataSet data = open_dataset(f, ctx, "data");
        const std::vector<hsize_t> dd = dims_of(data);
        constexpr hsize_t kMaxChannels = 9;
        bool channel_first = false;
        if (dd.size() == 3 && !(dd[2] >= 3 && dd[2] <= kMaxChannels) && dd[1] >= 3 && dd[1] <= kMaxChannels &&
            dd[2] > kMaxChannels)
            channel_first = true;
        if (dd.size() != 3 || (!channel_first && !(dd[2] >= 3 && dd[2] <= kMaxChannels)))
            ctx.fail("data", "has shape " + dims_text(dd) +
                                 ", expected [clouds, points, 3] (x y z per point; up to 9 channels, x y z first, "
                                 "or channel-first [clouds, 3..9, points])");
        const hsize_t C = channel_first ? dd[1] : dd[2];
        if (channel_first || C != 3)
            out.notes.push_back(file + ": 'data' is " + dims_text(dd) + ": " +
                                (channel_first ? "channel-first [clouds, channels, points]; " : "") +
                                "x y z are channels 0-2" +
                                (C > 3 ? ", the other " + std::to_string(C - 3) + " (normals?) are not read" : ""));
        const H5::DataType dt = data.getDataType();
        if (dt.getClass() != H5T_FLOAT)
            ctx.fail("data", "has " + type_text(dt) + " elements, expected float32 (or float64) coordinates");
        const hsize_t B = dd[0], P = channel_first ? dd[2] : dd[1];
        if (B > kMaxCloudsPerDataFile)
            ctx.fail("data", "has shape " + dims_text(dd) + ": " + std::to_string(B) + " clouds, expected at most " +
                                 std::to_string(kMaxCloudsPerDataFile) + " a file");
        if (P > kMaxPointsPerCloud)
            ctx.fail("data", "has shape " + dims_text(dd) + ": " + std::to_string(P) + " points a cloud, expected at most " +
                                 std::to_string(kMaxPointsPerCloud));
        if (P < (hsize_t)o.points)
            ctx.fail("data", "has " + std::to_string(P) + " points a cloud, the model needs " + std::to_string(o.points));
        if (B > 0 && never_written(data))
            ctx.fail("data", "has shape " + dims_text(dd) + " but no stored values (declared, never written), expected " +
                                 "the coordinates");

        // label: integer [B] or [B, 1]
        H5::DataSet label = open_dataset(f, ctx, "label");
        const std::vector<hsize_t> ld = dims_of(label);
        if (!(ld.size() == 1 || (ld.size() == 2 && ld[1] == 1)))
            ctx.fail("label", "has shape " + dims_text(ld) + ", expected [clouds] or [clouds, 1]");
        const H5::DataType lt = label.getDataType();
        if (lt.getClass() != H5T_INTEGER)
            ctx.fail("label", "has " + type_text(lt) + " elements, expected integer class indices (uint8 or int64)");
        if (ld[0] != B)
            ctx.fail("label", "has " + std::to_string(ld[0]) + " labels, but 'data' has " + std::to_string(B) +
                                  " clouds (shape " + dims_text(dd) + ")");

        if (B > 0 && never_written(label))
            ctx.fail("label", "has shape " + dims_text(ld) + " but no stored values (declared, never written), expected " +
                                  "the class indices");
        const hsize_t take = std::min<hsize_t>(B, st.wanted);
        // Bounded work and memory: the coordinates read from this file and those kept in all.
        if ((double)take * (double)P * (double)C > (double)kMaxDatasetValues)
            ctx.fail("data", "has shape " + dims_text(dd) + ": reading " + std::to_string(take) + " clouds of " +
                                 std::to_string(P) + " points is more than the " + std::to_string(kMaxDatasetValues) +
                                 " coordinates a run reads; expected fewer clouds (use --limit)");
        const hsize_t kept = (hsize_t)out.clouds.size() + take;
        if (kept * (hsize_t)o.points * 3 > kMaxDatasetValues)
            ctx.fail("data", "would bring the data set to " + std::to_string(kept) + " clouds of " +
                                 std::to_string(o.points) + " points, more than the " +
                                 std::to_string(kMaxDatasetValues) + " coordinates a run holds; expected fewer " +
                                 "clouds (use --limit)");
        std::vector<long long> labels((std::size_t)B);
        if (B > 0) label.read(labels.data(), H5::PredType::NATIVE_LLONG);
        for (hsize_t i = 0; i < take; ++i) {
            const long long v = labels[(std::size_t)i];
            if (v < 0 || v >= o.classes)
                ctx.fail("label", "label[" + std::to_string(i) + "] = " + std::to_string(v) +
                                      " is not a class index in [0, " + std::to_string(o.classes) + ")");
            if (v > st.max_label) {
                st.max_label = (int)v;
                st.max_label_file = file;
            }
        }

        // Coordinates, a block of clouds at a time (read as double: float32 and float64 both
        // convert exactly or check cleanly for range).
        const hsize_t per_cloud = P * 3, stored_per_cloud = P * C;
        const hsize_t block = std::max<hsize_t>(1, (hsize_t)(4u << 20) / std::max<hsize_t>(stored_per_cloud, 1));
        std::vector<double> buf, xyz;
        const H5::DataSpace file_space = data.getSpace();
        for (hsize_t start = 0; start < take; start += block) {
            const hsize_t n = std::min(block, take - start);
            buf.resize((std::size_t)(n * stored_per_cloud));
            const hsize_t off[3] = {start, 0, 0}, cnt[3] = {n, dd[1], dd[2]};
            H5::DataSpace fsel(file_space);
            fsel.selectHyperslab(H5S_SELECT_SET, cnt, off);
            const H5::DataSpace mem(3, cnt);
            data.read(buf.data(), H5::PredType::NATIVE_DOUBLE, mem, fsel);
            for (hsize_t c = 0; c < n; ++c) {
                const double* stored = buf.data() + c * stored_per_cloud;
                const double* src = stored;  // x y z per point
                if (channel_first || C != 3) {
                    xyz.resize((std::size_t)per_cloud);
                    for (hsize_t j = 0; j < P; ++j)
                        for (hsize_t a = 0; a < 3; ++a)
                            xyz[(std::size_t)(j * 3 + a)] = channel_first ? stored[a * P + j] : stored[j * C + a];
                    src = xyz.data();
                }
                for (hsize_t k = 0; k < per_cloud; ++k) {
                    const double v = src[k];
                    if (!std::isfinite(v) || std::fabs(v) > (double)std::numeric_limits<float>::max()) {
                        static const char* axis = "xyz";
                        ctx.fail("data", "cloud " + std::to_string(start + c) + ", point " + std::to_string(k / 3) +
                                             ": coordinate " + axis[k % 3] + " is " +
                                             (std::isnan(v) ? "NaN" : std::isinf(v) ? "Inf" : "out of float range") +
                                             ", expected finite coordinates");
                    }
                }
                const std::uint64_t index = out.clouds.size();
                std::vector<float> cloud((std::size_t)o.points * 3);
                if (o.selection == "random") {
                    const std::vector<int> pick = random_point_subset((int)P, o.points, o.seed, index);
                    for (int j = 0; j < o.points; ++j)
                        for (int a = 0; a < 3; ++a)
                            cloud[(std::size_t)j * 3 + a] = (float)src[(std::size_t)pick[(std::size_t)j] * 3 + a];
                } else {
                    for (std::size_t k = 0; k < cloud.size(); ++k) cloud[k] = (float)src[k];
                }
                out.clouds.push_back(std::move(cloud));
                out.labels.push_back((int)labels[(std::size_t)(start + c)]);
            }
        }
        st.wanted -= take;
    }
    return layout;
}

std::vector<std::string> read_class_names(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": cannot open the class names file");
    std::vector<std::string> names;
    std::string line;
    while (std::getline(in, line)) names.push_back(ascii_trim(line));
    while (!names.empty() && names.back().empty()) names.pop_back();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i].empty()) names[i] = "class" + std::to_string(i);
    return names;
}

}  // namespace

std::vector<int> random_point_subset(int available, int points, std::uint64_t seed, std::uint64_t cloud_index) {
    // Selection sampling (Knuth's algorithm S): each index is kept with probability
    // still-needed / still-available, which gives every subset the same chance, in order.
    SplitMix64 mix{seed ^ 0x6a09e667f3bcc909ull};
    SplitMix64 rng{mix.next() ^ (cloud_index * 0x9e3779b97f4a7c15ull + 0x3c6ef372fe94f82bull)};
    rng.next();
    std::vector<int> out;
    out.reserve((std::size_t)std::max(points, 0));
    std::uint64_t needed = (std::uint64_t)std::max(points, 0), remaining = (std::uint64_t)std::max(available, 0);
    for (int j = 0; j < available && needed > 0; ++j, --remaining) {
        if (rng.below(remaining) < needed) {
            out.push_back(j);
            --needed;
        }
    }
    return out;
}

std::string Dataset::describe() const {
    std::string s = std::to_string(clouds.size()) + " clouds from " + source + " (" + layout + ", " + selection + " " +
                    std::to_string(points) + " points";
    if (selection == "random") s += ", seed " + std::to_string(seed);
    return s + ")";
}

namespace {
void check_options(const DatasetOptions& options) {
    if (options.points <= 0)
        throw_bad_value("dataset option points", std::to_string(options.points), "at least 1 point a cloud");
    if (options.classes <= 0)
        throw_bad_value("dataset option classes", std::to_string(options.classes), "at least 1 class");
    if (options.selection != "first" && options.selection != "random")
        throw_bad_value("dataset option selection", options.selection, "'first' or 'random'");
    if (options.points > (int)kMaxPointsPerCloud)
        throw_bad_value("dataset option points", std::to_string(options.points),
                        "at most " + std::to_string(kMaxPointsPerCloud) + " points a cloud");
}
}  // namespace

Dataset load_dataset_image(const void* image, std::size_t size, const std::string& name,
                           const DatasetOptions& options) {
    silence_hdf5();
    check_options(options);
    Dataset ds;
    ds.source = name;
    ds.selection = options.selection;
    ds.points = options.points;
    ds.seed = options.seed;
    FileReadState st{options.limit == 0 ? std::numeric_limits<std::size_t>::max() : options.limit, -1, {}};
    try {
        H5::FileAccPropList fapl;
        fapl.setCore(1 << 16, false);
        if (size == 0 || H5Pset_file_image(fapl.getId(), const_cast<void*>(image), size) < 0)
            throw InputError(name + ": not an HDF5 file (" + std::to_string(size) + " bytes)");
        H5::H5File f;
        try {
            f = H5::H5File(name, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, fapl);
        } catch (const H5::Exception& e) {
            throw InputError(name + ": cannot open this HDF5 file, it is not HDF5, truncated or damaged (HDF5: " +
                             hdf5_detail(e) + ")");
        }
        ds.layout = read_open_file(f, name, options, ds, st);
    } catch (const H5::Exception& e) {
        throw InputError(name + ": cannot read the data (the file may be truncated or damaged; HDF5: " +
                         hdf5_detail(e) + ")");
    }
    ds.files.push_back(name);
    if (ds.clouds.empty()) throw InputError(name + ": no clouds (the data set is empty)");
    for (int i = 0; i < options.classes; ++i) ds.class_names.push_back("class" + std::to_string(i));
    return ds;
}

Dataset load_dataset(const std::string& path, const DatasetOptions& options) {
    silence_hdf5();
    check_options(options);

    const Source src = resolve(path);
    Dataset ds;
    ds.source = path;
    ds.selection = options.selection;
    ds.points = options.points;
    ds.seed = options.seed;
    FileReadState st{options.limit == 0 ? std::numeric_limits<std::size_t>::max() : options.limit, -1, {}};
    std::string first_layout_file;
    for (const auto& f : src.files) {
        if (st.wanted == 0) break;
        const std::string layout = read_file(f, options, ds, st);
        if (ds.layout.empty()) {
            ds.layout = layout;
            first_layout_file = f;
        } else if (layout != ds.layout) {
            throw InputError(f + ": has the " + layout + " layout, but " + first_layout_file + " has the " + ds.layout +
                             " layout; one data set cannot mix them");
        }
        ds.files.push_back(f);
    }
    if (ds.clouds.empty())
        throw InputError(path + ": no clouds (the data set is empty: " + std::to_string(ds.files.size()) +
                         " file(s) with 0 clouds)");

    std::error_code ec;
    for (const auto& d : src.name_dirs) {
        const fs::path names = fs::path(d) / "shape_names.txt";
        if (!fs::is_regular_file(names, ec)) continue;
        ds.class_names = read_class_names(names);
        if (st.max_label >= (int)ds.class_names.size())
            throw InputError(names.string() + ": has " + std::to_string(ds.class_names.size()) +
                             " class names, but label " + std::to_string(st.max_label) + " occurs in " +
                             st.max_label_file + " (label i is line i+1; expected at least " +
                             std::to_string(st.max_label + 1) + " lines)");
        break;
    }
    for (int i = (int)ds.class_names.size(); i < options.classes; ++i) ds.class_names.push_back("class" + std::to_string(i));
    return ds;
}

}  // namespace hls4pc::io
