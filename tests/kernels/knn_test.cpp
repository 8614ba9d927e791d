// k nearest neighbours (spec section 7), both sort variants, against the golden model on
// random clouds with ties and wrapping formats; the INF hazard.
#include <catch2/catch.hpp>

#include <random>

#include "golden/sampling_reference.hpp"
#include "kernels/knn.hpp"
#include "kernels/sampling_test_util.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using namespace sampling_test;

TEST_CASE("knn: random configurations match the golden model (selection and insertion)", "[knn]") {
    std::mt19937_64 rng(0x4b4e4e);
    int hazards = 0, wrapped = 0, float_changed = 0;
    for (int t = 0; t < 300; ++t) {
        KnnConfig c;
        const int wl = uniform(rng, 3, 32), iwl = uniform(rng, -2, wl + 3);
        c.N = uniform(rng, 1, 64);
        c.K = uniform(rng, 1, std::min(c.N, 20));
        c.PEs = uniform(rng, 1, 8);
        c.sort = t % 2 ? KnnSort::Insertion : KnnSort::Selection;
        c.distance = random_distance(rng, wl - iwl);
        c.distance.centroid_in_point_format = false;
        c.float_swap = c.sort == KnnSort::Selection && rng() % 2;
        const fx::Format pt = point_format(wl, iwl);
        const auto pts = random_points(rng, c.N, wl);
        std::vector<std::int64_t> centers;
        const int g = uniform(rng, 1, 12);
        for (int k = 0; k < g; ++k) centers.push_back(uniform(rng, 0, c.N - 1));
        KnnCounters counts;
        const auto got = knn_neighbours(c, pt, Frame(pts.begin(), pts.end()), centers, &counts);
        golden::Counts gc;
        const auto want = golden::knn(spec_of(c.distance), wl, iwl, pts, c.N, c.K, c.sort == KnnSort::Selection,
                                      c.float_swap, centers, gc);
        INFO("t " << t << " " << to_string(c.sort) << " point ap_fixed<" << wl << "," << iwl << "> N " << c.N
                  << " K " << c.K << " distance " << c.distance.str() << " INF " << c.distance.INF
                  << (c.distance.INF_max_raw ? " (max raw)" : "") << " float_swap " << c.float_swap);
        REQUIRE(got == want);
        REQUIRE(counts.distance.coordinate == gc.coordinate);
        REQUIRE(counts.distance.center == gc.center);
        REQUIRE(counts.distance.difference == gc.difference);
        REQUIRE(counts.distance.d2 == gc.d2);
        REQUIRE(counts.float_swap == gc.float_swap);
        REQUIRE(counts.inf_hazard == gc.hazard);
        hazards += counts.inf_hazard > 0;
        wrapped += counts.distance.d2 + counts.distance.difference > 0;
        float_changed += counts.float_swap > 0;
    }
    INFO("hazard configs " << hazards << ", wrapping configs " << wrapped);
    CHECK(hazards > 10);
    CHECK(wrapped > 20);
}

TEST_CASE("knn: clouds of hundreds of points match the golden model (the fast selection's blocks)", "[knn]") {
    // The fast selection keeps the minima of blocks of 16 positions: clouds over many blocks,
    // with duplicate points (ties inside and across blocks), K reaching past block ends,
    // the float swap on and off, and INF cutting some selections short.
    std::mt19937_64 rng(0x6b6e6e32);
    int fast = 0, hazards = 0;
    for (int t = 0; t < 80; ++t) {
        KnnConfig c;
        const int wl = uniform(rng, 4, 16), iwl = uniform(rng, 1, wl);
        c.N = uniform(rng, 17, 700);
        c.K = uniform(rng, 1, std::min(c.N, 48));
        c.sort = t % 4 == 3 ? KnnSort::Insertion : KnnSort::Selection;
        c.distance = random_distance(rng, wl - iwl);
        c.distance.centroid_in_point_format = false;
        c.float_swap = c.sort == KnnSort::Selection && rng() % 2;
        const fx::Format pt = point_format(wl, iwl);
        const auto pts = random_points(rng, c.N, wl);
        const Frame frame(pts.begin(), pts.end());
        std::vector<std::int64_t> centers;
        for (int k = uniform(rng, 1, 6); k > 0; --k) centers.push_back(uniform(rng, 0, c.N - 1));
        KnnCounters counts;
        const auto got = knn_neighbours(c, pt, frame, centers, &counts);
        golden::Counts gc;
        const auto want = golden::knn(spec_of(c.distance), wl, iwl, pts, c.N, c.K, c.sort == KnnSort::Selection,
                                      c.float_swap, centers, gc);
        INFO("t " << t << " " << to_string(c.sort) << " point ap_fixed<" << wl << "," << iwl << "> N " << c.N
                  << " K " << c.K << " distance " << c.distance.str() << " float_swap " << c.float_swap);
        REQUIRE(got == want);
        REQUIRE(counts.float_swap == gc.float_swap);
        REQUIRE(counts.inf_hazard == gc.hazard);
        fast += KnnEngine(c, pt, frame).fast_path();
        hazards += counts.inf_hazard > 0;
    }
    INFO("fast-path configs " << fast << ", hazard configs " << hazards);
    CHECK(fast > 20);
}

TEST_CASE("knn: the float swap of grouper_fps rounds a large distance and reorders a tie", "[knn]") {
    // acc = ap_fixed<32,22> (10 fractional bits). Points 0 and 1 at d2 = 2^14 + 5*2^-10 from
    // the center (point 2, the origin): 128^2 + (64*2^-10)^2 + (32*2^-10)^2. A float has
    // 24 significant bits, so near 2^14 its step is 2^-9 and 2^14 + 5*2^-10 (2.5 steps)
    // rounds to even: 2^14 + 4*2^-10.
    // k=0 picks the center (position 2) and swaps it with position 0, writing point 0's
    // distance to position 2 — through the float when float_swap is on. k=1 then scans
    // positions 1 (point 1, +5) and 2 (point 0, +5 or +4): a tie keeps point 1; the rounded
    // value makes point 0 nearer.
    const fx::Format pt = fx::Format::make(32, 16, true);
    auto P = [&](double x) { return fx::from_double(x, pt); };
    const Frame points{P(128), P(0.0625), P(0.03125), P(128), P(0.03125), P(0.0625), 0, 0, 0};
    KnnConfig c;
    c.N = 3;
    c.K = 3;
    c.distance.INF_max_raw = true;  // INF 1e4 would hide both points (2^14 > 1e4)
    std::vector<std::int64_t> p(points.begin(), points.end());
    for (bool fs : {false, true}) {
        c.float_swap = fs;
        KnnCounters counts;
        const auto got = knn_neighbours(c, pt, points, {2}, &counts);
        CHECK(got == (fs ? std::vector<std::int64_t>{2, 0, 1} : std::vector<std::int64_t>{2, 1, 0}));
        golden::Counts gc;
        CHECK(golden::knn(spec_of(c.distance), 32, 16, p, 3, 3, true, fs, {2}, gc) == got);
        CHECK(counts.float_swap == 0);
    }
}

TEST_CASE("knn: INF hazard — fewer than K points nearer than INF", "[knn]") {
    // Center at the origin, two points near it, three points at distance^2 >= INF = 1e4
    // (x = 100 -> d2 = 1e4 exactly, x = 120, 200). K = 4: two slots cannot be filled.
    const fx::Format pt = fx::Format::make(32, 16, true);
    auto P = [&](double x) { return fx::from_double(x, pt); };
    const Frame points{P(120), 0, 0,  P(0.5), 0, 0,  P(100), 0, 0,  0, 0, 0,  P(200), 0, 0,  P(1), 0, 0};
    // distances: 14400, 0.25, 10000, 0, 40000, 1
    KnnConfig c;
    c.N = 6;
    c.K = 5;
    SECTION("selection sort: the slot keeps the index sitting at position k") {
        KnnCounters counts;
        const auto got = knn_neighbours(c, pt, points, {3}, &counts);
        // k=0 picks 3 (swap 0<->3: idx 3,1,2,0,4,5), k=1 picks 1, k=2 picks 5 (swap 2<->5:
        // idx 3,1,5,0,4,2); k=3 and k=4 find nothing below INF: they keep idx[3] = 0 and
        // idx[4] = 4.
        CHECK(got == std::vector<std::int64_t>{3, 1, 5, 0, 4});
        CHECK(counts.inf_hazard == 2);
        CHECK(counts.hazards().at(0).count == 2);
        golden::Counts gc;
        std::vector<std::int64_t> p(points.begin(), points.end());
        CHECK(golden::knn(spec_of(c.distance), 32, 16, p, 6, 5, true, false, {3}, gc) == got);
        CHECK(gc.hazard == 2);
    }
    SECTION("insertion sort: unfilled slots keep (INF, index 0)") {
        c.sort = KnnSort::Insertion;
        KnnCounters counts;
        const auto got = knn_neighbours(c, pt, points, {3, 3}, &counts);
        CHECK(got == std::vector<std::int64_t>{3, 1, 5, 0, 0, 3, 1, 5, 0, 0});
        CHECK(counts.inf_hazard == 4);  // two slots in each of the two groups
    }
}

TEST_CASE("knn: ties keep the earlier position", "[knn]") {
    const fx::Format pt = fx::Format::make(16, 8, true);
    // Points 0..5 all at distance 1 from the center (point 6). Selection: k=0 swaps the
    // center (position 6) with position 0, so point 0 now sits at position 6 and the ties
    // resolve by position: 1, 2, 3. Insertion: equal distances never displace an entry, so
    // 0, 1, 2 stay and the center goes first.
    auto P = [&](double x) { return fx::from_double(x, pt); };
    const Frame points{P(1), 0, 0, P(-1), 0, 0, 0, P(1), 0, 0, P(-1), 0, 0, 0, P(1), 0, 0, P(-1), 0, 0, 0};
    KnnConfig c;
    c.N = 7;
    c.K = 4;
    CHECK(knn_neighbours(c, pt, points, {6}) == std::vector<std::int64_t>{6, 1, 2, 3});
    c.sort = KnnSort::Insertion;
    CHECK(knn_neighbours(c, pt, points, {6}) == std::vector<std::int64_t>{6, 0, 1, 2});
}

TEST_CASE("knn: validation and timing model", "[knn]") {
    KnnConfig c;
    c.K = 600;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("K 600"));
    c = KnnConfig{};
    c.PEs = 0;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("PEs 0"));
    c = KnnConfig{};
    c.N = 8;
    c.K = 2;
    c.PEs = 4;
    CHECK(parse_knn_sort("insertion_sort") == KnnSort::Insertion);
}
