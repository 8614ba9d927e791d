// io::load_dataset: the real ModelNet40 subset in ../shared (checked against h5py and the
// facts its README states), the layouts and path forms on small files written here with
// the HDF5 C++ API, and every broken-file error.
#include <catch2/catch.hpp>

#include <H5Cpp.h>
#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "io/dataset.hpp"
#include "support/paths.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "util/error.hpp"

using Catch::Contains;
using hls4pc::InputError;
using hls4pc::io::Dataset;
using hls4pc::io::DatasetOptions;
using hls4pc::io::load_dataset;

namespace {

const std::string kReal = "data/modelnet40-real";

DatasetOptions opts(int points = 512, const std::string& selection = "first", std::uint64_t seed = 0,
                    std::size_t limit = 0, int classes = 40) {
    DatasetOptions o;
    o.points = points;
    o.selection = selection;
    o.seed = seed;
    o.limit = limit;
    o.classes = classes;
    return o;
}

// Coordinates of cloud b, point p, axis a: distinct, exact in float32, inside [-1, 1].
double coord(hsize_t b, hsize_t p, hsize_t a) { return ((double)((b * 131 + p * 7 + a * 3) % 255) - 127.0) / 128.0; }

std::vector<double> coords(hsize_t B, hsize_t P, hsize_t D = 3) {
    std::vector<double> v;
    for (hsize_t b = 0; b < B; ++b)
        for (hsize_t p = 0; p < P; ++p)
            for (hsize_t a = 0; a < D; ++a) v.push_back(coord(b, p, a));
    return v;
}

struct H5Writer {
    H5::H5File file;
    explicit H5Writer(const std::string& path) : file(path, H5F_ACC_TRUNC) {}
    void doubles(const std::string& name, const std::vector<hsize_t>& dims, const std::vector<double>& v,
                 const H5::PredType& type = H5::PredType::IEEE_F32LE) {
        H5::DataSpace sp((int)dims.size(), dims.data());
        H5::DataSet ds = file.createDataSet(name, type, sp);
        if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
    }
    void ints(const std::string& name, const std::vector<hsize_t>& dims, const std::vector<long long>& v,
              const H5::PredType& type = H5::PredType::STD_U8LE) {
        H5::DataSpace sp((int)dims.size(), dims.data());
        H5::DataSet ds = file.createDataSet(name, type, sp);
        if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_LLONG);
    }
};

// A valid ModelNet40-layout file: B clouds of P points, labels as given ([B, 1] uint8).
void write_valid(const std::string& path, hsize_t B, hsize_t P, const std::vector<long long>& labels) {
    H5Writer w(path);
    w.doubles("data", {B, P, 3}, coords(B, P));
    w.ints("label", {B, 1}, labels);
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string error_of(const std::string& path, const DatasetOptions& o) {
    try {
        load_dataset(path, o);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

// Captures what is written to file descriptor 2 (stderr) while it lives.
struct StderrCapture {
    std::string path;
    int saved = -1;
    explicit StderrCapture(const std::string& p) : path(p) {
        std::fflush(stderr);
        saved = ::dup(2);
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 2);
        ::close(fd);
    }
    std::string finish() {
        std::fflush(stderr);
        ::dup2(saved, 2);
        ::close(saved);
        return testsupport::slurp(path);
    }
};

}  // namespace

TEST_CASE("dataset: the real ModelNet40 subset, against h5py and its README", "[io][dataset]") {
    if (!testsupport::shared_present(kReal)) {
        WARN("skipped: ../shared/" << kReal << " is absent (set HLS4PC_SHARED_DIR)");
        return;
    }
    const std::string dir = testsupport::shared_dir() + "/" + kReal;
    const std::string test0 = dir + "/ply_data_test0.h5";

    const Dataset t0 = load_dataset(test0, opts());
    REQUIRE(t0.clouds.size() == 128);
    REQUIRE(t0.labels.size() == 128);
    CHECK(t0.layout == "modelnet40");
    CHECK(t0.files == std::vector<std::string>{test0});
    for (const auto& c : t0.clouds) CHECK(c.size() == 512 * 3);
    REQUIRE(t0.class_names.size() == 40);
    CHECK(t0.class_names[0] == "airplane");
    CHECK(t0.class_names[1] == "bathtub");
    CHECK(t0.class_names[39] == "xbox");
    CHECK_THAT(t0.describe(), Contains("128 clouds from " + test0) && Contains("(modelnet40, first 512 points)"));
    std::map<int, int> count0;
    for (int l : t0.labels) ++count0[l];
    CHECK(count0[0] == 100);  // README: the test split has 100 airplanes (all in test0) ...
    CHECK(count0[1] == 28);   // ... and 50 bathtubs, 28 of them in test0 (h5py)

    // Labels and coordinates independently through h5py, when it is there.
    testsupport::ScratchDir scratch("dataset-real");
    const std::string py = scratch.file("h5py.txt");
    const std::string cmd = "/usr/bin/python3 -c \"import h5py,sys; f=h5py.File(sys.argv[1],'r'); "
                            "print(' '.join(str(int(x)) for x in f['label'][:].ravel())); "
                            "print(' '.join(repr(float(x)) for x in f['data'][5,:4,:].ravel())); "
                            "print(' '.join(repr(float(x)) for x in f['data'][127,2047,:]))\" " +
                            test0 + " >" + py + " 2>/dev/null";
    if (std::system(cmd.c_str()) == 0) {
        std::ifstream in(py);
        std::string line;
        std::getline(in, line);
        std::istringstream labels(line);
        std::vector<int> expected;
        for (int v; labels >> v;) expected.push_back(v);
        CHECK(expected == t0.labels);
        std::getline(in, line);
        std::istringstream c5(line);
        std::vector<float> first4;
        for (double v; c5 >> v;) first4.push_back((float)v);
        REQUIRE(first4.size() == 12);
        CHECK(std::vector<float>(t0.clouds[5].begin(), t0.clouds[5].begin() + 12) == first4);
        std::getline(in, line);
        std::istringstream last(line);
        std::vector<float> lastp;
        for (double v; last >> v;) lastp.push_back((float)v);
        const Dataset all = load_dataset(test0, opts(2048));
        REQUIRE(lastp.size() == 3);
        CHECK(std::vector<float>(all.clouds[127].end() - 3, all.clouds[127].end()) == lastp);
    } else {
        WARN("h5py cross-check skipped: /usr/bin/python3 with h5py is not available");
    }

    // The test split: list file, directory (its test_files.txt) and glob agree.
    const Dataset list = load_dataset(dir + "/test_files.txt", opts());
    CHECK(list.clouds.size() == 197);
    CHECK(list.files.size() == 2);
    CHECK(list.class_names.size() == 40);
    std::map<int, int> count;
    for (int l : list.labels) ++count[l];
    CHECK(count[0] == 100);  // README: airplane 100, bathtub 50, bench 20
    CHECK(count[1] == 50);
    CHECK(count[3] == 20);
    const Dataset by_dir = load_dataset(dir, opts());
    CHECK(by_dir.clouds == list.clouds);
    CHECK(by_dir.labels == list.labels);
    const Dataset by_glob = load_dataset(dir + "/ply_data_test*.h5", opts());
    CHECK(by_glob.labels == list.labels);
    CHECK(by_glob.files == list.files);
    CHECK_THAT(list.describe(), Contains("197 clouds from"));

    // limit: the first clouds, across files.
    const Dataset lim = load_dataset(dir + "/test_files.txt", opts(512, "first", 0, 150));
    CHECK(lim.clouds.size() == 150);
    CHECK(lim.files.size() == 2);
    CHECK(std::vector<int>(list.labels.begin(), list.labels.begin() + 150) == lim.labels);
    const Dataset lim1 = load_dataset(dir + "/test_files.txt", opts(512, "first", 0, 10));
    CHECK(lim1.files.size() == 1);

    // first: a prefix of the file's points; random: an ordered subset, deterministic per seed.
    const Dataset full = load_dataset(test0, opts(2048, "first", 0, 8));
    const Dataset r1 = load_dataset(test0, opts(512, "random", 1, 8));
    const Dataset r1b = load_dataset(test0, opts(512, "random", 1, 8));
    const Dataset r2 = load_dataset(test0, opts(512, "random", 2, 8));
    CHECK(r1.clouds == r1b.clouds);
    CHECK(r1.clouds != r2.clouds);
    CHECK(r1.labels == full.labels);
    CHECK_THAT(r1.describe(), Contains("random 512 points, seed 1"));
    for (std::size_t c = 0; c < 8; ++c) {
        CHECK(std::equal(t0.clouds[c].begin(), t0.clouds[c].end(), full.clouds[c].begin()));
        CHECK(r1.clouds[c] != t0.clouds[c]);
        CHECK(r1.clouds[c] != r1.clouds[(c + 1) % 8]);  // each cloud its own subsample (labels aside)
        // r1's points appear in the full cloud in the same order (a subsequence).
        std::size_t j = 0;
        for (std::size_t p = 0; p < 2048 && j < 512; ++p)
            if (std::equal(full.clouds[c].begin() + p * 3, full.clouds[c].begin() + p * 3 + 3, r1.clouds[c].begin() + j * 3))
                ++j;
        CHECK(j == 512);
    }

    CHECK_THAT(error_of(test0, opts(4096)), Contains(test0) && Contains("has 2048 points a cloud, the model needs 4096"));
    CHECK_THAT(error_of(dir + "/test_files.txt", opts(512, "first", 0, 0, 1)),
               Contains("ply_data_test0.h5") && Contains("label[") && Contains("[0, 1)"));
}

TEST_CASE("dataset: random_point_subset is an ordered, uniform subset", "[io][dataset]") {
    std::vector<int> hits(100, 0);
    for (std::uint64_t cloud = 0; cloud < 2000; ++cloud) {
        const auto s = hls4pc::io::random_point_subset(100, 25, 42, cloud);
        REQUIRE(s.size() == 25);
        for (std::size_t i = 0; i < s.size(); ++i) {
            REQUIRE(s[i] >= 0);
            REQUIRE(s[i] < 100);
            if (i) REQUIRE(s[i] > s[i - 1]);
            ++hits[(std::size_t)s[i]];
        }
    }
    for (int h : hits) {  // expected 500 each; 6 sigma is about 116
        CHECK(h > 380);
        CHECK(h < 620);
    }
    CHECK(hls4pc::io::random_point_subset(100, 25, 42, 7) == hls4pc::io::random_point_subset(100, 25, 42, 7));
    CHECK(hls4pc::io::random_point_subset(100, 25, 42, 7) != hls4pc::io::random_point_subset(100, 25, 43, 7));
    CHECK(hls4pc::io::random_point_subset(10, 10, 1, 0) == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
    // Pinned values: the subsample must not change between versions or machines.
    CHECK(hls4pc::io::random_point_subset(20, 5, 2026, 3) == std::vector<int>{3, 6, 8, 9, 16});
    CHECK(hls4pc::io::random_point_subset(2048, 8, 0, 0) == std::vector<int>{35, 384, 629, 983, 1009, 1386, 1452, 1617});
}

TEST_CASE("dataset: layouts, dtypes and path forms of files written here", "[io][dataset]") {
    H5::Exception::dontPrint();
    testsupport::ScratchDir d("dataset-forms");
    namespace fs = std::filesystem;

    // modelnet40: float32 data, uint8 [B, 1] labels, a `normal` dataset (ignored).
    {
        H5Writer w(d.file("ply_data_test0.h5"));
        w.doubles("data", {3, 8, 3}, coords(3, 8));
        w.ints("label", {3, 1}, {2, 0, 1});
        w.doubles("normal", {3, 8, 3}, coords(3, 8));
    }
    // float64 data, int32 [B] labels.
    {
        H5Writer w(d.file("ply_data_test1.h5"));
        w.doubles("data", {2, 8, 3}, coords(2, 8), H5::PredType::IEEE_F64LE);
        w.ints("label", {2}, {4, 3}, H5::PredType::STD_I32LE);
    }
    write_text(d.file("shape_names.txt"), "zero\none\ntwo\nthree\nfour\n");
    write_text(d.file("other.h5.txt"), "");  // not picked by the directory rule

    Dataset a = load_dataset(d.file("ply_data_test0.h5"), opts(8, "first", 0, 0, 5));
    REQUIRE(a.clouds.size() == 3);
    CHECK(a.labels == std::vector<int>{2, 0, 1});
    CHECK(a.layout == "modelnet40");
    CHECK(a.class_names == std::vector<std::string>{"zero", "one", "two", "three", "four"});
    CHECK(a.clouds[1][0] == (float)coord(1, 0, 0));
    CHECK(a.clouds[2][7 * 3 + 2] == (float)coord(2, 7, 2));

    // The directory: no test_files.txt, so ply_data_test*.h5 sorted.
    Dataset dir = load_dataset(d.path.string(), opts(4, "first", 0, 0, 5));
    CHECK(dir.clouds.size() == 5);
    CHECK(dir.labels == std::vector<int>{2, 0, 1, 4, 3});
    CHECK(dir.files.size() == 2);
    CHECK(dir.clouds[4][5] == (float)coord(1, 1, 2));  // float64 read back

    // A list file in the original data set's form: base names in the list file's folder.
    write_text(d.file("test_files.txt"),
               "data/modelnet40_ply_hdf5_2048/ply_data_test1.h5\r\n\nply_data_test0.h5\n");
    Dataset list = load_dataset(d.file("test_files.txt"), opts(8, "first", 0, 0, 5));
    CHECK(list.labels == std::vector<int>{4, 3, 2, 0, 1});
    // ... and the directory now uses it.
    CHECK(load_dataset(d.path.string(), opts(8, "first", 0, 0, 5)).labels == list.labels);
    // A list file elsewhere naming files by absolute path; shape_names beside the files.
    fs::create_directories(d.path / "lists");
    write_text(d.file("lists/mine.txt"), d.file("ply_data_test0.h5") + "\n");
    Dataset abs = load_dataset(d.file("lists/mine.txt"), opts(8, "first", 0, 0, 5));
    CHECK(abs.labels == std::vector<int>{2, 0, 1});
    CHECK(abs.class_names[4] == "four");

    // ScanObjectNN: data, int64 [B] labels, a mask; no shape_names.txt -> class<i>.
    fs::create_directories(d.path / "scan");
    {
        H5Writer w(d.file("scan/test_objectdataset.h5"));
        w.doubles("data", {4, 16, 3}, coords(4, 16));
        w.ints("label", {4}, {14, 0, 7, 3}, H5::PredType::STD_I64LE);
        w.ints("mask", {4, 16}, std::vector<long long>(64, 1), H5::PredType::STD_I64LE);
    }
    Dataset scan = load_dataset(d.file("scan"), opts(16, "random", 3, 0, 15));
    CHECK(scan.layout == "scanobjectnn");
    CHECK(scan.labels == std::vector<int>{14, 0, 7, 3});
    REQUIRE(scan.class_names.size() == 15);
    CHECK(scan.class_names[14] == "class14");
    CHECK(scan.clouds[2] == load_dataset(d.file("scan/test_objectdataset.h5"), opts(16, "first", 0, 0, 15)).clouds[2]);
    CHECK_THAT(scan.describe(), Contains("4 clouds from") && Contains("scanobjectnn, random 16 points, seed 3"));

    // Mixing the layouts is an error.
    write_text(d.file("mixed.txt"), "ply_data_test0.h5\nscan/test_objectdataset.h5\n");
    CHECK_THAT(error_of(d.file("mixed.txt"), opts(8, "first", 0, 0, 15)),
               Contains("test_objectdataset.h5") && Contains("cannot mix"));

    // A directory with neither the list file nor ply_data_test*: all *.h5 sorted.
    fs::create_directories(d.path / "plain");
    write_valid(d.file("plain/b.h5"), 1, 4, {1});
    write_valid(d.file("plain/a.h5"), 2, 4, {0, 0});
    Dataset plain = load_dataset(d.file("plain"), opts(4, "first", 0, 0, 2));
    CHECK(plain.labels == std::vector<int>{0, 0, 1});
    CHECK(plain.class_names == std::vector<std::string>{"class0", "class1"});
}

TEST_CASE("dataset: extra channels after x y z and channel-first clouds read as x y z", "[io][dataset]") {
    testsupport::ScratchDir dir("dataset-channels");
    const hsize_t B = 3, P = 40;
    const std::vector<long long> labels = {1, 2, 3};
    write_valid(dir.file("xyz.h5"), B, P, labels);
    const Dataset want = load_dataset(dir.file("xyz.h5"), opts(32));
    CHECK(want.notes.empty());
    const double nan = std::nan("");
    for (hsize_t C : {6, 4}) {  // [B, P, C]: x y z, then normals (NaN here: they must not be read)
        std::vector<double> v;
        for (hsize_t b = 0; b < B; ++b)
            for (hsize_t p = 0; p < P; ++p)
                for (hsize_t a = 0; a < C; ++a) v.push_back(a < 3 ? coord(b, p, a) : nan);
        const std::string f = dir.file("last" + std::to_string(C) + ".h5");
        {
            H5Writer w(f);
            w.doubles("data", {B, P, C}, v);
            w.ints("label", {B, 1}, labels);
        }
        const Dataset got = load_dataset(f, opts(32));
        CHECK(got.clouds == want.clouds);
        CHECK(got.labels == want.labels);
        REQUIRE(got.notes.size() == 1);
        CHECK_THAT(got.notes[0], Contains("not read"));
    }
    for (hsize_t C : {3, 6}) {  // channel-first [B, C, P]
        std::vector<double> v;
        for (hsize_t b = 0; b < B; ++b)
            for (hsize_t a = 0; a < C; ++a)
                for (hsize_t p = 0; p < P; ++p) v.push_back(a < 3 ? coord(b, p, a) : nan);
        const std::string f = dir.file("first" + std::to_string(C) + ".h5");
        {
            H5Writer w(f);
            w.doubles("data", {B, C, P}, v);
            w.ints("label", {B, 1}, labels);
        }
        const Dataset got = load_dataset(f, opts(32, "random", 5));
        CHECK(got.clouds == load_dataset(dir.file("xyz.h5"), opts(32, "random", 5)).clouds);
        REQUIRE(got.notes.size() == 1);  // said once, by the caller (the io layer does not log)
        CHECK_THAT(got.notes[0], Contains("channel-first"));
    }
    {
        H5Writer w(dir.file("ten.h5"));
        w.doubles("data", {B, P, 10}, std::vector<double>(B * P * 10, 0.5));
        w.ints("label", {B, 1}, labels);
    }
    CHECK_THAT(error_of(dir.file("ten.h5"), opts(32)),
               Contains("ten.h5") && Contains("[3, 40, 10]") && Contains("up to 9 channels"));
}

TEST_CASE("dataset: broken files name the file and the problem, and print nothing", "[io][dataset]") {
    H5::Exception::dontPrint();
    testsupport::ScratchDir d("dataset-broken");
    auto f = [&](const std::string& n) { return d.file(n); };

    write_valid(f("good.h5"), 4, 16, {0, 1, 2, 3});
    { H5Writer w(f("no_label.h5")); w.doubles("data", {4, 16, 3}, coords(4, 16)); }
    { H5Writer w(f("no_data.h5")); w.ints("label", {4, 1}, {0, 1, 2, 3}); }
    { H5Writer w(f("rank2.h5")); w.doubles("data", {4, 48}, coords(4, 16)); w.ints("label", {4, 1}, {0, 1, 2, 3}); }
    { H5Writer w(f("dim2.h5")); w.doubles("data", {4, 16, 2}, coords(4, 16, 2)); w.ints("label", {4, 1}, {0, 1, 2, 3}); }
    {
        H5Writer w(f("int_data.h5"));
        w.ints("data", {4, 16, 3}, std::vector<long long>(4 * 16 * 3, 1), H5::PredType::STD_I32LE);
        w.ints("label", {4, 1}, {0, 1, 2, 3});
    }
    {
        H5Writer w(f("float_label.h5"));
        w.doubles("data", {4, 16, 3}, coords(4, 16));
        w.doubles("label", {4, 1}, {0, 1, 2, 3}, H5::PredType::IEEE_F32LE);
    }
    write_valid(f("label_range.h5"), 4, 16, {0, 1, 40, 3});
    {
        H5Writer w(f("label_negative.h5"));
        w.doubles("data", {4, 16, 3}, coords(4, 16));
        w.ints("label", {4}, {0, -1, 2, 3}, H5::PredType::STD_I64LE);
    }
    { H5Writer w(f("label_count.h5")); w.doubles("data", {4, 16, 3}, coords(4, 16)); w.ints("label", {3, 1}, {0, 1, 2}); }
    { H5Writer w(f("label_rank.h5")); w.doubles("data", {4, 16, 3}, coords(4, 16)); w.ints("label", {4, 2}, std::vector<long long>(8, 0)); }
    {
        auto v = coords(4, 16);
        v[(2 * 16 + 5) * 3 + 1] = std::numeric_limits<double>::quiet_NaN();
        H5Writer w(f("nan.h5"));
        w.doubles("data", {4, 16, 3}, v);
        w.ints("label", {4, 1}, {0, 1, 2, 3});
    }
    {
        auto v = coords(4, 16);
        v[(3 * 16 + 15) * 3 + 0] = -std::numeric_limits<double>::infinity();
        H5Writer w(f("inf.h5"));
        w.doubles("data", {4, 16, 3}, v);
        w.ints("label", {4, 1}, {0, 1, 2, 3});
    }
    {
        H5Writer w(f("group.h5"));
        w.file.createGroup("data");
        w.ints("label", {4, 1}, {0, 1, 2, 3});
    }
    { H5Writer w(f("empty_b.h5")); w.doubles("data", {0, 16, 3}, {}); w.ints("label", {0, 1}, {}); }
    const std::string good = testsupport::slurp(f("good.h5"));
    REQUIRE(good.size() > 1000);
    write_text(f("truncated.h5"), good.substr(0, good.size() / 2));
    write_text(f("truncated_head.h5"), good.substr(0, 100));
    write_text(f("text.h5"), "this is not an HDF5 file\n");
    write_text(f("empty.h5"), "");
    write_text(f("list.txt"), "good.h5\nnope.h5\n");
    write_text(f("empty_list.txt"), "\n# nothing\n");
    std::filesystem::create_directories(d.path / "names");
    write_valid(f("names/ply_data_test0.h5"), 4, 16, {0, 1, 5, 3});
    write_text(f("names/shape_names.txt"), "a\nb\nc\n");

    StderrCapture err(f("stderr.txt"));
    const DatasetOptions o = opts(16);
    const std::string e_good = error_of(f("good.h5"), o);
    const std::string e_no_label = error_of(f("no_label.h5"), o);
    const std::string e_no_data = error_of(f("no_data.h5"), o);
    const std::string e_rank2 = error_of(f("rank2.h5"), o);
    const std::string e_dim2 = error_of(f("dim2.h5"), o);
    const std::string e_int = error_of(f("int_data.h5"), o);
    const std::string e_float_label = error_of(f("float_label.h5"), o);
    const std::string e_range = error_of(f("label_range.h5"), o);
    const std::string e_negative = error_of(f("label_negative.h5"), o);
    const std::string e_count = error_of(f("label_count.h5"), o);
    const std::string e_label_rank = error_of(f("label_rank.h5"), o);
    const std::string e_points = error_of(f("good.h5"), opts(32));
    const std::string e_nan = error_of(f("nan.h5"), o);
    const std::string e_inf = error_of(f("inf.h5"), o);
    const std::string e_group = error_of(f("group.h5"), o);
    const std::string e_empty_b = error_of(f("empty_b.h5"), o);
    const std::string e_trunc = error_of(f("truncated.h5"), o);
    const std::string e_trunc_head = error_of(f("truncated_head.h5"), o);
    const std::string e_text = error_of(f("text.h5"), o);
    const std::string e_empty = error_of(f("empty.h5"), o);
    const std::string e_missing = error_of(f("missing.h5"), o);
    const std::string e_list = error_of(f("list.txt"), o);
    const std::string e_empty_list = error_of(f("empty_list.txt"), o);
    const std::string e_glob = error_of(f("zz*.h5"), o);
    const std::string e_names = error_of(f("names"), o);
    const std::string e_selection = error_of(f("good.h5"), opts(16, "middle"));
    const std::string e_zero_points = error_of(f("good.h5"), opts(0));
    const std::string stderr_text = err.finish();

    CHECK(e_good == "(no error)");
    CHECK_THAT(e_no_label, Contains("no_label.h5") && Contains("no dataset 'label'") && Contains("the file has: data"));
    CHECK_THAT(e_no_data, Contains("no_data.h5") && Contains("no dataset 'data'"));
    CHECK_THAT(e_rank2, Contains("rank2.h5") && Contains("'data'") && Contains("[4, 48]") &&
                            Contains("expected [clouds, points, 3]"));
    CHECK_THAT(e_dim2, Contains("dim2.h5") && Contains("'data'") && Contains("[4, 16, 2]"));
    CHECK_THAT(e_int, Contains("int_data.h5") && Contains("'data'") && Contains("32-bit integer") &&
                          Contains("expected float32"));
    CHECK_THAT(e_float_label, Contains("float_label.h5") && Contains("'label'") && Contains("32-bit float") &&
                                  Contains("expected integer"));
    CHECK_THAT(e_range, Contains("label_range.h5") && Contains("label[2] = 40") && Contains("[0, 40)"));
    CHECK_THAT(e_negative, Contains("label_negative.h5") && Contains("label[1] = -1"));
    CHECK_THAT(e_count, Contains("label_count.h5") && Contains("3 labels") && Contains("4 clouds"));
    CHECK_THAT(e_label_rank, Contains("label_rank.h5") && Contains("[4, 2]") && Contains("expected [clouds]"));
    CHECK_THAT(e_points, Contains("good.h5") && Contains("has 16 points a cloud, the model needs 32"));
    CHECK_THAT(e_nan, Contains("nan.h5") && Contains("cloud 2, point 5") && Contains("y is NaN"));
    CHECK_THAT(e_inf, Contains("inf.h5") && Contains("cloud 3, point 15") && Contains("x is Inf"));
    CHECK_THAT(e_group, Contains("group.h5") && Contains("'data'") && Contains("not a dataset"));
    CHECK_THAT(e_empty_b, Contains("empty_b.h5") && Contains("no clouds"));
    CHECK_THAT(e_trunc, Contains("truncated.h5") && Contains("truncated or damaged"));
    CHECK_THAT(e_trunc_head, Contains("truncated_head.h5") && (Contains("truncated") || Contains("not an HDF5")));
    CHECK_THAT(e_text, Contains("text.h5") && Contains("not an HDF5 file"));
    CHECK_THAT(e_empty, Contains("empty.h5") && Contains("not an HDF5 file") && Contains("0 bytes"));
    CHECK_THAT(e_missing, Contains("missing.h5") && Contains("no such data file"));
    CHECK_THAT(e_list, Contains("list.txt:2") && Contains("'nope.h5'") && Contains("does not exist"));
    CHECK_THAT(e_empty_list, Contains("empty_list.txt") && Contains("names no files"));
    CHECK_THAT(e_glob, Contains("zz*.h5") && Contains("no files match"));
    CHECK_THAT(e_names, Contains("shape_names.txt") && Contains("has 3 class names") && Contains("label 5"));
    CHECK_THAT(e_selection, Contains("selection") && Contains("'middle'"));
    CHECK_THAT(e_zero_points, Contains("points") && Contains("'0'"));
    CHECK(stderr_text.empty());  // no HDF5 error stack
    INFO(stderr_text);

    // The limit stops before a broken part: only the clouds read are checked.
    CHECK(load_dataset(f("label_range.h5"), opts(16, "first", 0, 2)).labels == std::vector<int>{0, 1});
}
