// Pairwise (MaxPool1D) and windowed max-pool against the sc_fix golden; a chain of pairwise
// pools equals the windowed pool for power-of-two windows; validation and the odd pixel.
#include <catch2/catch.hpp>

#include <random>

#include "golden/elementwise_golden.hpp"
#include "kernels/arith_random.hpp"
#include "kernels/maxpool.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;

TEST_CASE("maxpool: validate and shape errors", "[kernels][maxpool]") {
    MaxPoolConfig c;
    c.channels = 64;
    c.simd = 6;
    CHECK_THROWS_WITH(c.validate("pool1"), Catch::Contains("pool1") && Catch::Contains("SIMDWidth 6 does not divide IFMChannels 64"));
    c.simd = 8;
    c.window = 0;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("window 0"));
    c.window = 16;
    CHECK_NOTHROW(c.validate());
    CHECK_THROWS_WITH(maxpool_windowed(c, Frame(64 * 24, 0)), Catch::Contains("24 pixels") && Catch::Contains("16"));
    CHECK_THROWS_AS(maxpool_pairwise(c, Frame(65, 0)), InputError);
}

TEST_CASE("maxpool: pairwise hand case, odd pixel dropped, output converted", "[kernels][maxpool]") {
    MaxPoolConfig c;
    c.channels = 2;
    c.simd = 2;
    c.input = fx::Format::make(8, 4, true);                          // 4 frac bits
    c.output = fx::Format::make(4, 2, true, fx::Quant::RND_ZERO);    // 2 frac bits
    MaxPoolCounters cnt;
    // pixels (-3, 5) (-4, 40) (7, 6): pairs -> (max(-3,-4) = -3, max(5,40) = 40); third dropped.
    // -3/16 -> -0.75 quarters -> -1; 40/16 = 2.5 -> 10 quarters, wraps to -6.
    CHECK(maxpool_pairwise(c, {-3, 5, -4, 40, 7, 6}, &cnt) == Frame{-1, -6});
    CHECK(cnt.unpaired_pixels == 1);
    CHECK(cnt.output == 1);
}

TEST_CASE("maxpool: 400 random pairwise and windowed pools against the sc_fix golden", "[kernels][maxpool][golden]") {
    std::mt19937_64 rng(0x9001);
    int bad_pair = 0, bad_win = 0;
    std::uint64_t total_ovf = 0;
    for (int k = 0; k < 400; ++k) {
        MaxPoolConfig c;
        c.simd = uniform(rng, 1, 8);
        c.channels = c.simd * uniform(rng, 1, 6);
        c.window = uniform(rng, 1, 20);
        c.input = arith_test::random_format(rng, 1, 24, 0.85);
        c.output = arith_test::format_with_frac(rng, 1, 24, c.input.frac_bits() - uniform(rng, -3, 5), 0.8);
        const golden::Fmt fi = golden::fmt_of(c.input), fo = golden::fmt_of(c.output);
        // Narrow inputs make many equal values (ties of the comparison).
        const Frame pin = arith_test::random_raws(rng, c.input, (std::size_t)uniform(rng, 1, 17) * c.channels);
        MaxPoolCounters cnt;
        const golden::Converted gp = golden::maxpool_pairwise(pin, c.channels, fi, fo);
        if ((maxpool_pairwise(c, pin, &cnt) != gp.out || cnt.output != gp.overflows) && ++bad_pair <= 3)
            UNSCOPED_INFO("pairwise " << c.input.str() << " -> " << c.output.str());
        const Frame win =
            arith_test::random_raws(rng, c.input, (std::size_t)uniform(rng, 1, 4) * c.window * c.channels);
        const golden::Converted gw = golden::maxpool_windowed(win, c.channels, c.window, fi, fo);
        if ((maxpool_windowed(c, win, &cnt) != gw.out || cnt.output != gw.overflows) && ++bad_win <= 3)
            UNSCOPED_INFO("windowed k=" << c.window << " " << c.input.str() << " -> " << c.output.str());
        total_ovf += gp.overflows + gw.overflows;
    }
    CHECK(bad_pair == 0);
    CHECK(bad_win == 0);
    CHECK(total_ovf > 0);
}

TEST_CASE("maxpool: a chain of pairwise pools equals the windowed max for k = 2^m", "[kernels][maxpool]") {
    std::mt19937_64 rng(0xc4a1);
    for (int m = 1; m <= 5; ++m) {
        const int k = 1 << m;
        for (int trial = 0; trial < 40; ++trial) {
            MaxPoolConfig last;
            last.simd = uniform(rng, 1, 4);
            last.channels = last.simd * uniform(rng, 1, 4);
            last.input = arith_test::random_format(rng, 2, 16, 0.85);
            last.output = arith_test::random_format(rng, 2, 16, 0.8);  // any conversion, even wrapping
            // Intermediate pools keep the input format (identity conversions); the last converts.
            MaxPoolConfig mid = last;
            mid.output = mid.input;
            const Frame in = arith_test::random_raws(rng, last.input, (std::size_t)uniform(rng, 1, 5) * k * last.channels);
            Frame x = in;
            for (int s = 0; s < m; ++s) x = maxpool_pairwise(s == m - 1 ? last : mid, x);
            MaxPoolConfig w = last;
            w.window = k;
            REQUIRE(x == maxpool_windowed(w, in));
        }
    }
    // A degenerate check: with a window of 4 the result is the max of 4, not of 2.
    MaxPoolConfig c;
    c.channels = 1;
    c.window = 4;
    c.input = c.output = fx::Format::make(8, 8, true);
    CHECK(maxpool_windowed(c, {1, 2, 9, 3}) == Frame{9});
    CHECK(maxpool_pairwise(c, maxpool_pairwise(c, {1, 2, 9, 3})) == Frame{9});
}
