// `hls4pc-sim stage` for the sampling kinds, end to end: outputs compared with the sc_fixed
// golden models and, where ../shared is present, with the S1 reference vectors.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "fixed/hex_dump.hpp"
#include "fixed/quantize.hpp"
#include "golden/sampling_reference.hpp"
#include "kernels/kernel_common.hpp"
#include "support/dump_edit.hpp"
#include "support/paths.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using namespace hls4pc;
using testsupport::run_cli;
using testsupport::write_json;
using Dir = testsupport::ScratchDir;
using testsupport::read_dump;

namespace {

const fx::Format kIndex = fx::Format::make(16, 16, false);

std::vector<std::int64_t> small_points(std::mt19937_64& rng, int n, const fx::Format& f, bool ties) {
    std::vector<std::int64_t> p((std::size_t)n * 3);
    for (auto& v : p) v = ties ? (std::int64_t)(rng() % 5) - 2 : f.min_raw() + (std::int64_t)(rng() % 4096);
    return p;
}

std::vector<std::vector<double>> read_rows(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream ss(line);
        std::vector<double> row;
        double v;
        while (ss >> v) row.push_back(v);
        if (!row.empty()) rows.push_back(row);
    }
    return rows;
}

}  // namespace

TEST_CASE("stage CLI: urs gives the golden LFSR shuffle, per frame or free running", "[app][stage][urs]") {
    Dir d("stage-urs");
    write_json(d.file("urs.json"), {{"MAX_N", 512}, {"MAX_NPOINT", 256}, {"INDEX_WIDTH", 16}, {"SEED_WIDTH", 16},
                                    {"Frames", 2}});
    auto r = run_cli("stage urs --params " + d.file("urs.json") + " --out " + d.file("urs.hex"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    golden::LfsrBits lfsr(16, {0, 2, 3, 5}, 42);
    const auto want = golden::urs(512, 256, 16, 512, lfsr);
    const auto got = read_dump(d.file("urs.hex"), 1, kIndex);
    REQUIRE(got.size() == 512);
    CHECK(std::vector<std::int64_t>(got.begin(), got.begin() + 256) == want);
    CHECK(std::vector<std::int64_t>(got.begin() + 256, got.end()) == want);  // reset every frame

    write_json(d.file("free.json"), {{"MAX_N", 512}, {"MAX_NPOINT", 256}, {"SEED_WIDTH", 16}, {"Frames", 2},
                                     {"LfsrReset", "free_running"}});
    r = run_cli("stage urs --params " + d.file("free.json") + " --out " + d.file("free.hex"));
    REQUIRE(r.exit_code == 0);
    // Sizes are checked before anything is allocated.
    write_json(d.file("huge.json"), {{"MAX_N", 100000000}, {"MAX_NPOINT", 256}});
    auto bad = run_cli("stage urs --params " + d.file("huge.json") + " --out " + d.file("huge.hex"));
    CHECK(bad.exit_code == 2);
    CHECK_THAT(bad.err, Catch::Contains("MAX_N 100000000 is out of range"));
    write_json(d.file("many.json"), {{"MAX_N", 512}, {"MAX_NPOINT", 256}, {"Frames", 1000000}});
    bad = run_cli("stage urs --params " + d.file("many.json") + " --out " + d.file("huge.hex"));
    CHECK(bad.exit_code == 2);
    CHECK_THAT(bad.err, Catch::Contains("key 'Frames': got '1000000'"));
    CHECK_FALSE(std::filesystem::exists(d.file("huge.hex")));

    const auto second = golden::urs(512, 256, 16, 512, lfsr);  // the golden LFSR carries on
    const auto free = read_dump(d.file("free.hex"), 1, kIndex);
    CHECK(std::vector<std::int64_t>(free.begin() + 256, free.end()) == second);
    CHECK(second != want);
}

TEST_CASE("stage CLI: urs-knn and grouper-fps match the golden sampling models", "[app][stage][knn][grouper]") {
    Dir d("stage-knn");
    std::mt19937_64 rng(5);
    const int wl = 12, iwl = 4, n = 40, npoint = 8, k = 5, frames = 2;
    const fx::Format pt = fx::Format::make(wl, iwl, true);
    std::vector<std::int64_t> points;
    for (int f = 0; f < frames; ++f) {
        const auto p = small_points(rng, n, pt, f == 1);  // frame 1: many ties
        points.insert(points.end(), p.begin(), p.end());
    }
    fx::write_hex_dump(d.file("pts.hex"), kernels::pack(points, 3, pt));

    for (const std::string sort : {"selection", "insertion"}) {
        write_json(d.file("knn.json"), {{"WL", wl}, {"IWL", iwl}, {"N", n}, {"NPOINT", npoint}, {"K", k}, {"PEs", 4},
                                        {"SEED_WIDTH", 16}});
        auto r = run_cli("stage urs-knn-" + sort + " --params " + d.file("knn.json") + " --in " + d.file("pts.hex") +
                         " --out " + d.file("grouped.hex"));
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        std::vector<std::int64_t> want;
        for (int f = 0; f < frames; ++f) {
            const std::vector<std::int64_t> frame(points.begin() + f * n * 3, points.begin() + (f + 1) * n * 3);
            golden::LfsrBits lfsr(16, {0, 2, 3, 5}, 42);
            const auto centers = golden::urs(n, npoint, 16, n - 1, lfsr);
            golden::Counts c;
            const auto nb = golden::knn(golden::DistSpec{}, wl, iwl, frame, n, k, sort == "selection", false, centers, c);
            for (auto i : nb)
                for (int x = 0; x < 3; ++x) want.push_back(frame[(std::size_t)i * 3 + x]);
        }
        CHECK(read_dump(d.file("grouped.hex"), 3, pt) == want);
    }

    // grouper-fps with 8-bit features carried unchanged (the pipeline's choice).
    const int dch = 4;
    const fx::Format feat = fx::Format::make(8, 1, true);
    std::vector<std::int64_t> features((std::size_t)n * dch * frames);
    for (auto& v : features) v = (std::int64_t)(rng() % 256) - 128;
    fx::write_hex_dump(d.file("feat.hex"), kernels::pack(features, dch, feat));
    write_json(d.file("grp.json"), {{"WL", wl}, {"IWL", iwl}, {"N", n}, {"G", npoint}, {"S", k}, {"PEs", 4}, {"D", dch},
                                    {"init_farthest", 3}, {"FeaturePrecision", 8}, {"FeatureIntPrecision", 1},
                                    {"FpsFloatSwap", false}});
    auto r = run_cli("stage grouper-fps --params " + d.file("grp.json") + " --in " + d.file("pts.hex") + " --in2 " +
                     d.file("feat.hex") + " --out " + d.file("np.hex") + " --out2 " + d.file("xyz.hex"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    std::vector<std::int64_t> want_np, want_xyz;
    for (int f = 0; f < frames; ++f) {
        const std::vector<std::int64_t> frame(points.begin() + f * n * 3, points.begin() + (f + 1) * n * 3);
        const std::vector<std::int64_t> ff(features.begin() + f * n * dch, features.begin() + (f + 1) * n * dch);
        golden::Counts c;
        const auto centers = golden::fps(golden::DistSpec{}, wl, iwl, frame, n, npoint, 3, c);
        const auto nb = golden::knn(golden::DistSpec{}, wl, iwl, frame, n, k, true, false, centers, c);
        const auto g = golden::grouper(centers, nb, frame, ff, dch, 7, false, nullptr, c, k);
        want_np.insert(want_np.end(), g.new_points.begin(), g.new_points.end());
        want_xyz.insert(want_xyz.end(), g.new_xyz.begin(), g.new_xyz.end());
    }
    CHECK(read_dump(d.file("np.hex"), 2 * dch, feat) == want_np);
    CHECK(read_dump(d.file("xyz.hex"), 3, pt) == want_xyz);

    // A feature stream with another frame count than the points is refused.
    fx::write_hex_dump(d.file("feat1.hex"),
                       kernels::pack(std::vector<std::int64_t>(features.begin(), features.begin() + n * dch), dch, feat));
    r = run_cli("stage grouper-fps --params " + d.file("grp.json") + " --in " + d.file("pts.hex") + " --in2 " +
                d.file("feat1.hex") + " --out " + d.file("np2.hex") + " --out2 " + d.file("xyz2.hex"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("feat1.hex: 1 frames of features"));
    CHECK_FALSE(std::filesystem::exists(d.file("np2.hex")));

    write_json(d.file("bad.json"), {{"WL", wl}, {"IWL", iwl}, {"N", n}, {"NPOINT", npoint}, {"K", k}, {"init_farthest", 0}});
    r = run_cli("stage urs-knn-selection --params " + d.file("bad.json") + " --in " + d.file("pts.hex") + " --out " +
                d.file("x.hex"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("unknown key(s) 'init_farthest'"));
}

TEST_CASE("stage CLI: fps on the S1 cloud reproduces the authors' sampled indices", "[app][stage][fps][S1]") {
    if (!testsupport::shared_present("data/hls4pc-s1")) {
        WARN("skipped: ../shared/data/hls4pc-s1 is absent (set HLS4PC_SHARED_DIR)");
        return;
    }
    const std::string s1 = testsupport::shared_dir() + "/data/hls4pc-s1/";
    const auto rows = read_rows(s1 + "input_points_S1.txt");
    REQUIRE(rows.size() == 512);
    std::vector<std::int64_t> expected;
    for (const auto& r : read_rows(s1 + "sampled_points_S1.txt")) expected.push_back((std::int64_t)r[0]);
    REQUIRE(expected.size() == 256);
    Dir d("stage-fps-s1");
    const auto matches = [&](int wl, int iwl, const std::string& distance) {
        const fx::Format pt = fx::Format::make(wl, iwl, true);
        std::vector<std::int64_t> raws;
        for (const auto& r : rows)
            for (double v : r) raws.push_back(fx::from_double(v, pt));
        fx::write_hex_dump(d.file("pts.hex"), kernels::pack(raws, 3, pt));
        nlohmann::json j = {{"WL", wl}, {"IWL", iwl}, {"N", 512}, {"NPOINT", 256}, {"UF", 4}, {"init_farthest", 505}};
        if (!distance.empty()) j["DistanceFormat"] = distance;
        write_json(d.file("fps.json"), j);
        const auto r = run_cli("stage fps --params " + d.file("fps.json") + " --in " + d.file("pts.hex") + " --out " +
                               d.file("idx.hex"));
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        const auto got = read_dump(d.file("idx.hex"), 1, kIndex);
        REQUIRE(got.size() == 256);
        int same = 0;
        for (std::size_t i = 0; i < 256; ++i) same += got[i] == expected[i];
        return same;
    };
    CHECK(matches(64, 2, "double") == 256);  // the file was made in floating point
    CHECK(matches(32, 16, "") == 248);       // the library's ap_fixed<32,16> (spec section 10)
}
