// The sampling stages against the authors' S1 vectors (data/hls4pc-s1, see its README):
// FPS indices, kNN neighbour sets and the grouper's concatenation. The vectors were made in
// floating point, so the exact checks use the double-precision distance mode; the library's
// ap_fixed<32,16> FPS reproduces 248 of the 256 indices (spec section 10).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "kernels/fps.hpp"
#include "kernels/grouper.hpp"
#include "kernels/knn.hpp"
#include "support/paths.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;

namespace {

const char* kS1 = "data/hls4pc-s1";

// Non-empty lines of a file, each split into its whitespace-separated fields.
std::vector<std::vector<std::string>> read_rows(const std::string& name) {
    const std::string path = testsupport::shared_dir() + "/" + kS1 + "/" + name;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream ss(line);
        std::vector<std::string> f;
        std::string w;
        while (ss >> w) f.push_back(w);
        if (!f.empty()) rows.push_back(std::move(f));
    }
    return rows;
}

// Text values -> raws of `fmt`; via float first when `as_float` (as the library's
// testbenches read the files: `float x; fin >> x; p.x = x;`).
Frame to_raws(const std::vector<std::vector<std::string>>& rows, const fx::Format& fmt, bool as_float) {
    Frame out;
    for (const auto& r : rows)
        for (const auto& v : r) {
            const double d = std::stod(v);
            out.push_back(fx::from_double(as_float ? (double)(float)d : d, fmt));
        }
    return out;
}

std::string key_of(const std::vector<std::string>& row) { return row[0] + " " + row[1] + " " + row[2]; }

bool skip_without_s1() {
    if (testsupport::shared_present(kS1)) return false;
    WARN("shared S1 vectors not found under " << testsupport::shared_dir() << "/" << kS1
                                              << " (set HLS4PC_SHARED_DIR): test skipped");
    SUCCEED("skipped: no S1 vectors");
    return true;
}

std::vector<std::int64_t> s1_indices() {
    std::vector<std::int64_t> idx;
    for (const auto& r : read_rows("sampled_points_S1.txt")) idx.push_back(std::stoll(r.at(0)));
    return idx;
}

int count_equal(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) {
    int n = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) n += a[i] == b[i];
    return n;
}

// Points in ap_fixed<64,2> hold the file's doubles exactly (|v| >= 2^-10) or within 2^-62.
const fx::Format kExactPoints = fx::Format::make(64, 2, true);

}  // namespace

TEST_CASE("S1: fps from 505 in double precision reproduces sampled_points_S1 (256/256)", "[fps][S1]") {
    if (skip_without_s1()) return;
    const auto rows = read_rows("input_points_S1.txt");
    REQUIRE(rows.size() == 512);
    const auto want = s1_indices();
    REQUIRE(want.size() == 256);
    REQUIRE(want[0] == 505);
    FpsConfig c;
    c.WL = 64;
    c.IWL = 2;
    c.init_farthest = 505;
    c.distance = DistanceConfig::double_precision(true);
    const auto got = fps_sample(c, to_raws(rows, kExactPoints, false));
    const int match = count_equal(got, want);
    INFO("double-precision FPS matches " << match << " of 256");
    CHECK(match == 256);
}

TEST_CASE("S1: fps with the library's ap_fixed<32,16> distances matches 248 of 256", "[fps][S1]") {
    if (skip_without_s1()) return;
    const auto rows = read_rows("input_points_S1.txt");
    const auto want = s1_indices();
    FpsConfig c;  // library: points ap_fixed<32,16>, distances ap_fixed<32,16>, INF raw 0x7fffffff
    c.init_farthest = 505;
    FpsCounters counts;
    const auto got = fps_sample(c, to_raws(rows, c.point(), true), &counts);
    const int match = count_equal(got, want);
    WARN("library fixed-point FPS matches " << match << " of 256 S1 indices (spec section 10: 248)");
    CHECK(match == 248);
    CHECK(counts.d2 == 0);
    CHECK(counts.difference == 0);
}

TEST_CASE("S1: 16-neighbour sets around the S1 centers equal grouped_point_S1", "[knn][S1]") {
    if (skip_without_s1()) return;
    const auto rows = read_rows("input_points_S1.txt");
    const auto grouped = read_rows("grouped_point_S1.txt");
    REQUIRE(grouped.size() == 256 * 16);
    const auto centers = s1_indices();
    const Frame pts = to_raws(rows, kExactPoints, false);
    for (KnnSort sort : {KnnSort::Selection, KnnSort::Insertion}) {
        KnnConfig c;
        c.K = 16;
        c.sort = sort;
        c.distance = DistanceConfig::double_precision();
        KnnCounters counts;
        const auto nb = knn_neighbours(c, kExactPoints, pts, centers, &counts);
        int equal_sets = 0;
        for (int g = 0; g < 256; ++g) {
            std::vector<std::string> mine, theirs;
            for (int k = 0; k < 16; ++k) {
                mine.push_back(key_of(rows[(std::size_t)nb[(std::size_t)g * 16 + (std::size_t)k]]));
                theirs.push_back(key_of(grouped[(std::size_t)g * 16 + (std::size_t)k]));
            }
            std::sort(mine.begin(), mine.end());
            std::sort(theirs.begin(), theirs.end());
            equal_sets += mine == theirs;
        }
        INFO(to_string(sort) << ": " << equal_sets << " of 256 neighbour sets equal");
        CHECK(equal_sets == 256);
        CHECK(counts.inf_hazard == 0);
    }
}

TEST_CASE("S1: grouper-fps concatenation equals grouper_out_embedding_gt within 2^-16", "[grouper][S1]") {
    if (skip_without_s1()) return;
    // Points ap_fixed<32,16> (the library testbench's Point<32,16>), features ap_fixed<32,16>
    // (Embedding<D>), both read through float as the testbench does; distances in double
    // precision (the vectors were made in floating point).
    GrouperConfig c;
    c.sampling = Sampling::FPS;
    c.init_farthest = 505;
    c.distance = DistanceConfig::double_precision();
    const Frame pts = to_raws(read_rows("input_points_S1.txt"), c.point(), true);
    const Frame feats = to_raws(read_rows("input_embeddings_S1.txt"), c.feature, true);
    const auto gt_rows = read_rows("grouper_out_embedding_gt.txt");
    const auto gt_xyz = read_rows("grouper_out_xyz_gt.txt");
    REQUIRE(gt_rows.size() == 4096);
    REQUIRE(gt_rows[0].size() == 64);
    GrouperKernel k(c);
    const GrouperResult r = k.run_frame(pts, feats);
    const int fps_match = count_equal(r.sampled, s1_indices());
    INFO("FPS on ap_fixed<32,16> points, double distances: " << fps_match << " of 256");
    CHECK(fps_match == 256);

    const double tol = std::ldexp(1.0, -16);
    const fx::Format ff = c.feature;
    int xyz_ok = 0, groups_ok = 0;
    double worst = 0;
    for (int g = 0; g < 256; ++g) {
        bool xyz = true;
        for (int j = 0; j < 3; ++j)
            xyz = xyz && std::abs(c.point().to_double(r.new_xyz[(std::size_t)g * 3 + j]) -
                                  std::stod(gt_xyz[(std::size_t)g][(std::size_t)j])) <= tol;
        xyz_ok += xyz;
        // Rows of a group in PyTorch topk order: match each output vector to an unused gt row.
        std::vector<bool> used(16, false);
        bool all = true;
        for (int s = 0; s < 16; ++s) {
            const std::int64_t* mine = r.new_points.data() + ((std::size_t)g * 16 + (std::size_t)s) * 64;
            bool found = false;
            for (int t = 0; t < 16 && !found; ++t) {
                if (used[(std::size_t)t]) continue;
                const auto& row = gt_rows[(std::size_t)g * 16 + (std::size_t)t];
                double e = 0;
                for (int j = 0; j < 64; ++j) e = std::max(e, std::abs(ff.to_double(mine[j]) - std::stod(row[(std::size_t)j])));
                if (e <= tol) {
                    used[(std::size_t)t] = true;
                    found = true;
                    worst = std::max(worst, e);
                }
            }
            all = all && found;
        }
        groups_ok += all;
    }
    INFO("groups whose 16 vectors match within 2^-16: " << groups_ok << ", worst error " << worst);
    CHECK(xyz_ok == 256);
    CHECK(groups_ok == 256);
    CHECK(r.counters.knn.inf_hazard == 0);
}
