// Farthest point sampling (spec section 6) against the golden model on random clouds and
// distance formats (narrow ones wrap), fixed and double precision.
#include <catch2/catch.hpp>

#include <random>

#include "golden/sampling_reference.hpp"
#include "kernels/fps.hpp"
#include "kernels/sampling_test_util.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using namespace sampling_test;

TEST_CASE("fps: random configurations match the golden model", "[fps]") {
    std::mt19937_64 rng(0xf95);
    int wrapped = 0;
    for (int t = 0; t < 250; ++t) {
        FpsConfig c;
        c.WL = uniform(rng, 3, 32);
        c.IWL = uniform(rng, -2, c.WL + 3);
        c.N = uniform(rng, 1, 48);
        c.NPOINT = uniform(rng, 0, c.N + 4);  // FPS may emit more samples than points
        c.UF = uniform(rng, 1, 8);
        c.init_farthest = uniform(rng, 0, c.N - 1);
        c.distance = t % 3 == 0 ? DistanceConfig::fps_default() : random_distance(rng, c.WL - c.IWL);
        if (t % 2) c.distance.centroid_in_point_format = !c.distance.centroid_in_point_format;
        const auto pts = random_points(rng, c.N, c.WL);
        FpsCounters counts;
        const auto got = fps_sample(c, Frame(pts.begin(), pts.end()), &counts);
        golden::Counts gc;
        const auto want = golden::fps(spec_of(c.distance), c.WL, c.IWL, pts, c.N, c.NPOINT, c.init_farthest, gc);
        INFO("t " << t << " point ap_fixed<" << c.WL << "," << c.IWL << "> N " << c.N << " distance "
                  << c.distance.str() << " centroid_in_point_format " << c.distance.centroid_in_point_format);
        REQUIRE(got == want);
        REQUIRE(counts.coordinate == gc.coordinate);
        REQUIRE(counts.center == gc.center);
        REQUIRE(counts.difference == gc.difference);
        REQUIRE(counts.d2 == gc.d2);
        if (counts.d2 + counts.difference + counts.coordinate) ++wrapped;
    }
    INFO("configurations with overflows: " << wrapped);
    CHECK(wrapped > 20);  // the narrow formats really did wrap
}

TEST_CASE("fps: library defaults and validation", "[fps]") {
    FpsConfig c;
    CHECK(c.distance.format.str() == "ap_fixed<32,16>");
    CHECK(c.distance.inf_raw() == 0x7fffffff);
    CHECK(c.distance.centroid_in_point_format);
    CHECK(DistanceConfig::knn_default().inf_raw() == 10000 << 10);
    c.init_farthest = 512;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("init_farthest 512"));
    c = FpsConfig{};
    c.N = 4;
    c.init_farthest = 0;
    CHECK_THROWS_WITH(fps_sample(c, Frame(11, 0)), Catch::Contains("11 coordinate raws"));
}

TEST_CASE("fps: equal points and all-zero distances pick index 0 after the start", "[fps]") {
    FpsConfig c;
    c.N = 6;
    c.NPOINT = 4;
    c.init_farthest = 3;
    const Frame same(18, 1234);  // six identical points: every distance is 0 after step 1
    const auto got = fps_sample(c, same);
    CHECK(got == std::vector<std::int64_t>{3, 0, 0, 0});
}
