// The grouper (grouper-urs / grouper-fps) and the sampling + kNN composite kinds against
// the golden models: sampling (golden URS / FPS), kNN (golden selection / insertion) and the
// concatenation, on random clouds, point formats, feature formats and distance formats.
#include <catch2/catch.hpp>

#include <random>

#include "golden/sampling_reference.hpp"
#include "kernels/grouper.hpp"
#include "kernels/sampling_test_util.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using namespace sampling_test;

namespace {

std::vector<std::int64_t> golden_sample(bool urs, const LfsrConfig& lfsr, const DistanceConfig& d, int wl, int iwl,
                                        const std::vector<std::int64_t>& pts, int n, int g, int init,
                                        golden::Counts& c) {
    if (urs) {
        golden::LfsrBits bits(lfsr.SEED_WIDTH, lfsr.taps, lfsr.seed);
        return golden::urs(n, g, 16, n - 1, bits, &c.index);
    }
    golden::DistSpec s = spec_of(d);
    s.centroid_point = false;
    return golden::fps(s, wl, iwl, pts, n, g, init, c);
}

}  // namespace

TEST_CASE("grouper: random configurations match the golden model", "[grouper]") {
    std::mt19937_64 rng(0x9a0u);
    for (int t = 0; t < 120; ++t) {
        GrouperConfig c;
        c.sampling = t % 2 ? Sampling::FPS : Sampling::URS;
        c.sort = t % 5 == 4 ? KnnSort::Insertion : KnnSort::Selection;
        c.WL = uniform(rng, 3, 32);
        c.IWL = uniform(rng, -2, c.WL + 3);
        c.N = uniform(rng, 1, 48);
        c.G = uniform(rng, 0, c.N);
        c.S = uniform(rng, 1, std::min(c.N, 16));
        c.PEs = uniform(rng, 1, 4);
        c.D = uniform(rng, 1, 6);
        c.lfsr.SEED_WIDTH = uniform(rng, 6, 32);
        c.init_farthest = uniform(rng, 0, c.N - 1);
        const int fw = uniform(rng, 2, 32);
        c.feature = fx::Format::make(fw, uniform(rng, -2, fw + 2), true, fx::kAllQuant[t % 7]);
        if (t % 3 == 0) c.output_feature = fx::Format::make(uniform(rng, 2, 12), uniform(rng, 0, 6), true,
                                                            fx::Quant::RND_ZERO, fx::kAllOverflow[t % 4]);
        c.distance = random_distance(rng, c.WL - c.IWL);
        c.fps_float_swap = rng() % 2;
        const auto pts = random_points(rng, c.N, c.WL);
        std::vector<std::int64_t> feats;
        for (int i = 0; i < c.N * c.D; ++i)
            feats.push_back(c.feature.min_raw() + (std::int64_t)(rng() % (std::uint64_t)(c.feature.max_raw() -
                                                                                        c.feature.min_raw() + 1)));
        GrouperKernel k(c);
        const GrouperResult r = k.run_frame(Frame(pts.begin(), pts.end()), Frame(feats.begin(), feats.end()));

        golden::Counts gc;
        const auto sampled = golden_sample(c.sampling == Sampling::URS, c.lfsr, c.distance, c.WL, c.IWL, pts, c.N,
                                           c.G, c.init_farthest, gc);
        const auto nb = golden::knn(spec_of(c.distance), c.WL, c.IWL, pts, c.N, c.S, c.sort == KnnSort::Selection,
                                    c.sampling == Sampling::FPS && c.fps_float_swap, sampled, gc);
        const fx::Format of = c.output_format();
        golden::Target out_t(of.width, of.int_bits, true, golden::kQuantNames[(int)of.quant],
                             golden::kOverflowNames[(int)of.overflow]);
        const auto want = golden::grouper(sampled, nb, pts, feats, c.D, c.feature.frac_bits(),
                                          c.output_feature.has_value(), &out_t, gc, c.S);
        INFO("t " << t << " " << c.kind() << " N " << c.N << " G " << c.G << " S " << c.S << " D " << c.D
                  << " point ap_fixed<" << c.WL << "," << c.IWL << "> distance " << c.distance.str() << " feature "
                  << c.feature.str() << " -> " << of.str());
        REQUIRE(r.sampled == want.sampled);
        REQUIRE(r.neighbours == want.neighbours);
        REQUIRE(r.new_xyz == Frame(want.new_xyz.begin(), want.new_xyz.end()));
        REQUIRE(r.new_points == Frame(want.new_points.begin(), want.new_points.end()));
        REQUIRE(r.counters.urs.index == gc.index);
        REQUIRE(r.counters.fps.d2 + r.counters.knn.distance.d2 == gc.d2);
        REQUIRE(r.counters.fps.difference + r.counters.knn.distance.difference == gc.difference);
        REQUIRE(r.counters.fps.coordinate + r.counters.knn.distance.coordinate == gc.coordinate);
        REQUIRE(r.counters.fps.center + r.counters.knn.distance.center == gc.center);
        REQUIRE(r.counters.knn.float_swap == gc.float_swap);
        REQUIRE(r.counters.knn.inf_hazard == gc.hazard);
        REQUIRE(r.counters.feature == gc.feature);
    }
}

TEST_CASE("grouper: sampling + kNN composite kinds match the golden model", "[grouper][knn]") {
    std::mt19937_64 rng(0xc0135);
    for (int t = 0; t < 120; ++t) {
        SampleKnnConfig c;
        c.sampling = (t / 2) % 2 ? Sampling::FPS : Sampling::URS;
        c.sort = t % 2 ? KnnSort::Insertion : KnnSort::Selection;
        c.WL = uniform(rng, 3, 32);
        c.IWL = uniform(rng, -2, c.WL + 3);
        c.N = uniform(rng, 1, 48);
        c.NPOINT = uniform(rng, 0, c.N);
        c.K = uniform(rng, 1, std::min(c.N, 16));
        c.lfsr.SEED_WIDTH = uniform(rng, 6, 32);
        c.init_farthest = uniform(rng, 0, c.N - 1);
        c.distance = random_distance(rng, c.WL - c.IWL);
        const auto pts = random_points(rng, c.N, c.WL);
        SampleKnnKernel k(c);
        const SampleKnnResult r = k.run_frame(Frame(pts.begin(), pts.end()));
        golden::Counts gc;
        const auto sampled = golden_sample(c.sampling == Sampling::URS, c.lfsr, c.distance, c.WL, c.IWL, pts, c.N,
                                           c.NPOINT, c.init_farthest, gc);
        const auto nb = golden::knn(spec_of(c.distance), c.WL, c.IWL, pts, c.N, c.K, c.sort == KnnSort::Selection,
                                    false, sampled, gc);
        std::vector<std::int64_t> grouped;
        for (std::int64_t i : nb)
            for (int j = 0; j < 3; ++j) grouped.push_back(pts[(std::size_t)i * 3 + j]);
        INFO("t " << t << " " << c.kind() << " N " << c.N << " NPOINT " << c.NPOINT << " K " << c.K);
        REQUIRE(r.sampled == sampled);
        REQUIRE(r.neighbours == nb);
        REQUIRE(r.grouped == Frame(grouped.begin(), grouped.end()));
        REQUIRE(r.counters.knn.inf_hazard == gc.hazard);
        REQUIRE(r.counters.fps.d2 + r.counters.knn.distance.d2 == gc.d2);
    }
}

TEST_CASE("grouper: output order — center xyz, then [neighbour features, center features]", "[grouper]") {
    GrouperConfig c;
    c.N = 4;
    c.G = 2;
    c.S = 2;
    c.D = 2;
    c.WL = 16;
    c.IWL = 8;
    const fx::Format pt = c.point();
    auto P = [&](double x) { return fx::from_double(x, pt); };
    // points on a line at x = 0, 1, 3, 7
    const Frame points{0, 0, 0, P(1), 0, 0, P(3), 0, 0, P(7), 0, 0};
    const Frame feats{10, 11, 20, 21, 30, 31, 40, 41};
    GrouperKernel k(c);
    const GrouperResult r = k.run_frame(points, feats);
    REQUIRE(r.sampled.size() == 2);
    for (int g = 0; g < 2; ++g) {
        const std::int64_t cidx = r.sampled[(std::size_t)g];
        CHECK(r.new_xyz[(std::size_t)g * 3] == points[(std::size_t)cidx * 3]);
        CHECK(r.neighbours[(std::size_t)g * 2] == cidx);  // nearest is the center itself
        for (int s = 0; s < 2; ++s) {
            const std::int64_t nb = r.neighbours[(std::size_t)g * 2 + (std::size_t)s];
            const std::size_t base = ((std::size_t)g * 2 + (std::size_t)s) * 4;
            CHECK(r.new_points[base + 0] == feats[(std::size_t)nb * 2]);
            CHECK(r.new_points[base + 1] == feats[(std::size_t)nb * 2 + 1]);
            CHECK(r.new_points[base + 2] == feats[(std::size_t)cidx * 2]);
            CHECK(r.new_points[base + 3] == feats[(std::size_t)cidx * 2 + 1]);
        }
    }
    // A word of the new-points stream packs lanes 0..2D-1 with channel 0 lowest.
    const fx::PackedStream words = pack(r.new_points, 2 * c.D, c.output_format());
    CHECK(words.size() == 4);
    CHECK(words.lane(0, 0, true) == r.new_points[0]);
    CHECK(words.lane(0, 3, true) == r.new_points[3]);
}

TEST_CASE("grouper: validation names the field", "[grouper]") {
    GrouperConfig c;
    c.G = 513;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("G 513"));
    c = GrouperConfig{};
    c.S = 0;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("S 0"));
    c = GrouperConfig{};
    c.N = 4;
    c.G = 2;
    c.S = 2;
    c.D = 2;
    GrouperKernel k(c);
    CHECK_THROWS_WITH(k.run_frame(Frame(12, 0), Frame(7, 0)), Catch::Contains("expected N*D = 8"));
    CHECK(parse_sampling("FPS") == Sampling::FPS);
}
