// The kNN's exact integer fast path (kernels/distance.hpp, DistanceUnit::plan_fast) on the
// edges of its two bounds — the differences inside the distance format, the sum of squares
// below max_raw * 2^F — against the golden model: taken just inside, refused one raw past,
// the same neighbours and counters on both sides (past the bound the general path wraps and
// counts).
#include <catch2/catch.hpp>

#include <random>

#include "golden/sampling_reference.hpp"
#include "kernels/knn.hpp"
#include "kernels/sampling_test_util.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;

namespace {

// Points on the x axis at x = lo, hi and random values between (y = z = 0, and a few
// duplicates for ties), in ap_fixed<wl,iwl>; every point a center once.
struct Case {
    int wl, iwl;
    fx::Format acc;
    std::int64_t lo, hi;
};

void check_case(const Case& k, bool expect_fast, KnnSort sort) {
    std::mt19937_64 rng((std::uint64_t)(k.hi - k.lo) * 31 + (int)sort);
    const int n = 24;
    std::vector<std::int64_t> pts;
    for (int i = 0; i < n; ++i) {
        std::int64_t x = i == 0 ? k.lo : i == n - 1 ? k.hi : k.lo + (std::int64_t)(rng() % (std::uint64_t)(k.hi - k.lo + 1));
        if (i % 5 == 3 && i < n - 1) x = pts[(std::size_t)(i - 1) * 3];  // a duplicate: a tie
        pts.insert(pts.end(), {x, 0, 0});
    }
    KnnConfig c;
    c.N = n;
    c.K = 7;
    c.sort = sort;
    c.distance.format = k.acc;
    c.distance.INF = k.acc.to_double(k.acc.max_raw());
    const fx::Format pt = point_format(k.wl, k.iwl);
    const Frame frame(pts.begin(), pts.end());
    KnnEngine e(c, pt, frame);
    CHECK(e.fast_path() == expect_fast);
    std::vector<std::int64_t> centers;
    for (int i = 0; i < n; ++i) centers.push_back(i);
    KnnCounters got;
    const auto nb = knn_neighbours(c, pt, frame, centers, &got);
    golden::Counts gc;
    const auto want = golden::knn(sampling_test::spec_of(c.distance), k.wl, k.iwl, pts, n, c.K,
                                  sort == KnnSort::Selection, false, centers, gc);
    CHECK(nb == want);
    CHECK(got.distance.coordinate == gc.coordinate);
    CHECK(got.distance.center == gc.center);
    CHECK(got.distance.difference == gc.difference);
    CHECK(got.distance.d2 == gc.d2);
    CHECK(got.inf_hazard == gc.hazard);
    if (!expect_fast) CHECK(gc.d2 + gc.difference > 0);  // past the bound a conversion does act
}

}  // namespace

TEST_CASE("knn fast path: the d2 bound, taken at R^2 < max_raw * 2^F and refused one raw past", "[knn][perf]") {
    // acc ap_fixed<24,14> (F = 10, max_raw 2^23 - 1), points ap_fixed<20,10> (the same F):
    // x spans R, so S = R^2, and S >> 10 <= max_raw exactly while R <= 92681.
    const fx::Format acc = fx::Format::make(24, 14, true);
    for (KnnSort sort : {KnnSort::Selection, KnnSort::Insertion}) {
        check_case({20, 10, acc, -40000, -40000 + 92681}, true, sort);
        check_case({20, 10, acc, -40000, -40000 + 92682}, false, sort);
    }
}

TEST_CASE("knn fast path: the difference bound, taken at R = max_raw and refused at max_raw + 1", "[knn][perf]") {
    // acc ap_fixed<16,-4> (F = 20, max_raw 32767): the d2 bound (R^2 < 2^35) is looser, the
    // differences decide. Points in the same format (their raws are the acc raws).
    const fx::Format acc = fx::Format::make(16, -4, true);
    for (KnnSort sort : {KnnSort::Selection, KnnSort::Insertion}) {
        check_case({16, -4, acc, 0, 32767}, true, sort);
        check_case({16, -4, acc, -1, 32767}, false, sort);
    }
}

TEST_CASE("knn fast path: the library's formats take it, a rounding distance format does not", "[knn][perf]") {
    // ap_fixed<8,2> points, ap_fixed<32,22> distances: the PointMLP-Lite pipeline.
    check_case({8, 2, fx::Format::make(32, 22, true), -128, 127}, true, KnnSort::Selection);
    // RND quantization of d2 is left to the general path (the fast one floors).
    fx::Format rnd = fx::Format::make(32, 22, true);
    rnd.quant = fx::Quant::RND;
    std::vector<std::int64_t> pts{0, 0, 0, 1, 2, 3};
    KnnConfig c;
    c.N = 2;
    c.K = 1;
    c.distance.format = rnd;
    KnnEngine e(c, point_format(8, 2), Frame(pts.begin(), pts.end()));
    CHECK_FALSE(e.fast_path());
}
