// `hls4pc-sim make-dataset` end to end: byte-identical output for the same arguments, the
// layout read back by io::load_dataset and by h5py, the bundled data/procedural40, and
// bad options (exit 2 naming the option and the value).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "io/dataset.hpp"
#include "io/procedural_dataset.hpp"
#include "support/paths.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using Catch::Contains;
using testsupport::run_cli;
namespace fs = std::filesystem;

namespace {

std::string bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::map<std::string, std::string> dir_bytes(const fs::path& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = bytes(e.path());
    return out;
}

std::vector<std::string> lines(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::string> v;
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
}

hls4pc::io::DatasetOptions opts(int points, int classes) {
    hls4pc::io::DatasetOptions o;
    o.points = points;
    o.classes = classes;
    return o;
}

bool no_staging_left(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp.") != std::string::npos) return false;
    return true;
}

}  // namespace

TEST_CASE("make-dataset CLI: deterministic bytes, the ModelNet40 layout read back", "[app][make-dataset]") {
    testsupport::ScratchDir d("make-dataset");
    const std::string args = " --classes 5 --per-class 6 --test-per-class 2 --points 256";
    auto r = run_cli("make-dataset --out " + d.file("a") + args + " --seed 7");
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("30 train clouds") && Contains("10 test clouds"));
    r = run_cli("make-dataset --out " + d.file("b") + args + " --seed 7");
    REQUIRE(r.exit_code == 0);
    r = run_cli("make-dataset --out " + d.file("c") + args + " --seed 8");
    REQUIRE(r.exit_code == 0);

    const auto a = dir_bytes(d.path / "a"), b = dir_bytes(d.path / "b"), c = dir_bytes(d.path / "c");
    CHECK(a.size() == 5);
    for (const char* name : {"ply_data_train0.h5", "ply_data_test0.h5", "train_files.txt", "test_files.txt",
                             "shape_names.txt"})
        CHECK(a.count(name) == 1);
    CHECK(a == b);  // same arguments: the same bytes
    CHECK(a.at("ply_data_train0.h5") != c.at("ply_data_train0.h5"));
    CHECK(a.at("ply_data_test0.h5") != c.at("ply_data_test0.h5"));
    CHECK(a.at("shape_names.txt") == c.at("shape_names.txt"));
    CHECK(no_staging_left(d.path));

    CHECK(lines(d.path / "a" / "train_files.txt") == std::vector<std::string>{"ply_data_train0.h5"});
    CHECK(lines(d.path / "a" / "test_files.txt") == std::vector<std::string>{"ply_data_test0.h5"});
    const auto names = lines(d.path / "a" / "shape_names.txt");
    REQUIRE(names.size() == 5);
    CHECK(names == std::vector<std::string>(hls4pc::shapes::procedural_class_names().begin(),
                                            hls4pc::shapes::procedural_class_names().begin() + 5));
    CHECK(std::set<std::string>(hls4pc::shapes::procedural_class_names().begin(),
                                hls4pc::shapes::procedural_class_names().end())
              .size() == 40);  // 40 distinct names

    // Read back: the directory gives the test split, the list files each split.
    const auto test = hls4pc::io::load_dataset(d.file("a"), opts(256, 5));
    CHECK(test.clouds.size() == 10);
    CHECK(test.layout == "modelnet40");
    CHECK(test.class_names == names);
    const auto train = hls4pc::io::load_dataset(d.file("a/train_files.txt"), opts(256, 5));
    CHECK(train.clouds.size() == 30);
    std::map<int, int> per_class;
    for (int l : train.labels) ++per_class[l];
    CHECK(per_class == std::map<int, int>{{0, 6}, {1, 6}, {2, 6}, {3, 6}, {4, 6}});
    CHECK(train.labels != std::vector<int>{0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3,
                                           4, 4, 4, 4, 4, 4});  // shuffled, as ModelNet40
    per_class.clear();
    for (int l : test.labels) ++per_class[l];
    CHECK(per_class == std::map<int, int>{{0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}});
    // Centred and inside the unit sphere, the farthest point on it.
    for (const auto* ds : {&train, &test})
        for (const auto& cloud : ds->clouds) {
            double mx = 0, my = 0, mz = 0, far = 0;
            for (std::size_t p = 0; p < 256; ++p) {
                const double x = cloud[p * 3], y = cloud[p * 3 + 1], z = cloud[p * 3 + 2];
                mx += x, my += y, mz += z;
                far = std::max(far, std::sqrt(x * x + y * y + z * z));
            }
            CHECK(std::fabs(mx / 256) < 1e-5);
            CHECK(std::fabs(my / 256) < 1e-5);
            CHECK(std::fabs(mz / 256) < 1e-5);
            CHECK(far <= 1.0 + 1e-6);
            CHECK(far >= 1.0 - 1e-6);
        }
    // Train and test clouds differ; no two clouds are the same.
    std::set<std::vector<float>> distinct(train.clouds.begin(), train.clouds.end());
    distinct.insert(test.clouds.begin(), test.clouds.end());
    CHECK(distinct.size() == 40);

    // h5py sees exactly the modelnet40_ply_hdf5_2048 layout (when it is there).
    const std::string py = d.file("py.txt");
    const std::string cmd = "/usr/bin/python3 -c \"import h5py,sys; f=h5py.File(sys.argv[1],'r'); "
                            "print(sorted(f.keys()), f['data'].dtype, f['data'].shape, f['label'].dtype, "
                            "f['label'].shape)\" " +
                            d.file("a/ply_data_train0.h5") + " >" + py + " 2>/dev/null";
    if (std::system(cmd.c_str()) == 0)
        CHECK(testsupport::slurp(py) == "['data', 'label'] float32 (30, 256, 3) uint8 (30, 1)\n");
    else
        WARN("h5py check skipped: /usr/bin/python3 with h5py is not available");

    // Uncompressed, contiguous like the original files: also deterministic, the same clouds.
    REQUIRE(run_cli("make-dataset --out " + d.file("u1") + args + " --seed 7 --compress 0").exit_code == 0);
    REQUIRE(run_cli("make-dataset --out " + d.file("u2") + args + " --seed 7 --compress 0").exit_code == 0);
    CHECK(dir_bytes(d.path / "u1") == dir_bytes(d.path / "u2"));
    const auto u = hls4pc::io::load_dataset(d.file("u1/train_files.txt"), opts(256, 5));
    CHECK(u.clouds == train.clouds);
    CHECK(fs::file_size(d.path / "u1" / "ply_data_train0.h5") >= 30 * 256 * 12);
}

TEST_CASE("make-dataset CLI: files a split, 2048 clouds a file, re-running into a directory",
          "[app][make-dataset]") {
    testsupport::ScratchDir d("make-dataset-files");
    auto r = run_cli("make-dataset --out " + d.file("k") +
                     " --classes 3 --per-class 10 --test-per-class 3 --points 16 --seed 1 --files-per-split 3");
    REQUIRE(r.exit_code == 0);
    CHECK(lines(d.path / "k" / "train_files.txt") ==
          std::vector<std::string>{"ply_data_train0.h5", "ply_data_train1.h5", "ply_data_train2.h5"});
    CHECK(lines(d.path / "k" / "test_files.txt") ==
          std::vector<std::string>{"ply_data_test0.h5", "ply_data_test1.h5", "ply_data_test2.h5"});
    const auto train = hls4pc::io::load_dataset(d.file("k/train_files.txt"), opts(16, 3));
    CHECK(train.clouds.size() == 30);
    CHECK(train.files.size() == 3);
    CHECK(hls4pc::io::load_dataset(d.file("k/ply_data_train1.h5"), opts(16, 3)).clouds.size() == 10);

    // Re-running into it: new files in place, stale data files gone, other files kept.
    std::ofstream(d.path / "k" / "README.md") << "mine\n";
    r = run_cli("make-dataset --out " + d.file("k") + " --classes 3 --per-class 10 --test-per-class 3 --points 16 --seed 1");
    REQUIRE(r.exit_code == 0);
    CHECK(fs::exists(d.path / "k" / "README.md"));
    CHECK_FALSE(fs::exists(d.path / "k" / "ply_data_train1.h5"));
    CHECK_FALSE(fs::exists(d.path / "k" / "ply_data_test2.h5"));
    CHECK(lines(d.path / "k" / "train_files.txt") == std::vector<std::string>{"ply_data_train0.h5"});
    CHECK(hls4pc::io::load_dataset(d.file("k/train_files.txt"), opts(16, 3)).clouds == train.clouds);
    CHECK(no_staging_left(d.path));

    // More than 2048 clouds: split over files of at most 2048.
    r = run_cli("make-dataset --out " + d.file("big") + " --classes 1 --per-class 2049 --test-per-class 1 --points 4");
    REQUIRE(r.exit_code == 0);
    CHECK(lines(d.path / "big" / "train_files.txt").size() == 2);
    CHECK(hls4pc::io::load_dataset(d.file("big/ply_data_train0.h5"), opts(4, 1)).clouds.size() == 1024);
    CHECK(hls4pc::io::load_dataset(d.file("big/ply_data_train1.h5"), opts(4, 1)).clouds.size() == 1025);
    r = run_cli("make-dataset --out " + d.file("big1") + " --classes 1 --per-class 2049 --test-per-class 1 --points 4 "
                "--files-per-split 1");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--files-per-split 1") && Contains("2048"));
}

TEST_CASE("make-dataset CLI: bad options exit 2 naming the option and the value", "[app][make-dataset]") {
    testsupport::ScratchDir d("make-dataset-bad");
    const std::string out = " --out " + d.file("o");
    struct Case {
        std::string args, option, value;
    };
    const std::vector<Case> cases = {
        {out + " --per-class 0", "--per-class", "0"},
        {out + " --per-class 2 --classes 41", "--classes", "41"},
        {out + " --per-class 2 --classes 0", "--classes", "0"},
        {out + " --per-class 2 --points 0", "--points", "0"},
        {out + " --per-class 2 --test-per-class 0", "--test-per-class", "0"},
        {out + " --per-class 2 --compress 10", "--compress", "10"},
        {out + " --per-class 2 --seed -3", "--seed", "-3"},
        {out + " --classes 2 --per-class 2 --files-per-split 5", "--files-per-split", "5"},
        {" --per-class 2", "--out", ""},
    };
    for (const auto& c : cases) {
        INFO(c.args);
        const auto r = run_cli("make-dataset" + c.args);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains(c.option) && Contains(c.value));
        CHECK_FALSE(fs::exists(d.path / "o"));
    }
    // Unwritable: the parent is a file (fails for root too), or --out is a file.
    std::ofstream(d.path / "plain") << "x";
    auto r = run_cli("make-dataset --out " + d.file("plain/sub") + " --per-class 1 --points 4");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--out " + d.file("plain/sub")));
    r = run_cli("make-dataset --out " + d.file("plain") + " --per-class 1 --points 4");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--out " + d.file("plain")) && Contains("not a directory"));
    CHECK(testsupport::slurp(d.file("plain")) == "x");
    CHECK(no_staging_left(d.path));
}

TEST_CASE("make-dataset CLI: the command in data/procedural40/README.md remakes the bundled set byte for byte",
          "[app][make-dataset]") {
    const fs::path bundled = fs::path(HLS4PC_SOURCE_DIR) / "data" / "procedural40";
    REQUIRE(fs::exists(bundled / "test_files.txt"));
    const std::string readme = testsupport::slurp((bundled / "README.md").string());
    const std::string args = "--classes 40 --per-class 12 --test-per-class 5 --points 1024 --seed 2026";
    REQUIRE_THAT(readme, Contains("make-dataset --out data/procedural40 " + args));
    testsupport::ScratchDir d("make-dataset-bundled");
    const auto r = run_cli("make-dataset --out " + d.file("p40") + " " + args);
    REQUIRE(r.exit_code == 0);
    auto expected = dir_bytes(bundled);
    expected.erase("README.md");
    expected.erase("pointmlp_lite_w8a8.h5");  // the weights trained on it (docs/training.md)
    const auto made = dir_bytes(d.path / "p40");
    REQUIRE(made.size() == expected.size());
    for (const auto& [name, content] : made) {
        INFO(name);
        CHECK(expected.count(name) == 1);
        CHECK((expected.count(name) && expected.at(name) == content));
    }

    const auto test = hls4pc::io::load_dataset(bundled.string(), opts(1024, 40));
    CHECK(test.clouds.size() == 200);
    CHECK(test.class_names == hls4pc::shapes::procedural_class_names());
    const auto train = hls4pc::io::load_dataset((bundled / "train_files.txt").string(), opts(512, 40));
    CHECK(train.clouds.size() == 480);
    std::uintmax_t total = 0;
    for (const auto& e : fs::directory_iterator(bundled))
        if (e.path().filename() != "pointmlp_lite_w8a8.h5") total += fs::file_size(e.path());
    CHECK(total < 8u * 1024 * 1024);  // the data set itself (the trained weights are beside it)
}
