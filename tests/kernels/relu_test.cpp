// ReLU against the sc_fix golden on random formats, plus validation and a hand case.
#include <catch2/catch.hpp>

#include <random>

#include "golden/elementwise_golden.hpp"
#include "kernels/arith_random.hpp"
#include "kernels/relu.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;

TEST_CASE("relu: validate names SIMDWidth and IFMChannels", "[kernels][relu]") {
    ReluConfig c;
    c.channels = 64;
    c.simd = 3;
    CHECK_THROWS_WITH(c.validate("relu2"),
                      Catch::Contains("relu2") && Catch::Contains("SIMDWidth 3 does not divide IFMChannels 64"));
    c.simd = 0;
    CHECK_THROWS_AS(c.validate(), InputError);
    c.simd = 16;
    CHECK_NOTHROW(c.validate());
    CHECK(c.fold() == 4);
    CHECK_THROWS_AS(relu(c, Frame(63, 0)), InputError);
}

TEST_CASE("relu: hand case, negative to zero, positive converted", "[kernels][relu]") {
    ReluConfig c;
    c.channels = 4;
    c.simd = 2;
    c.input = fx::Format::make(8, 4, true, fx::Quant::RND_ZERO);   // 4 frac bits
    c.output = fx::Format::make(4, 2, true, fx::Quant::RND_ZERO);  // 2 frac bits, max 1.75
    // -1.0, 0.375 (tie 0.25/0.5 -> toward zero 0.25), 0.625 (-> 0.5), 3.0 (wraps to -1.0)
    ReluCounters cnt;
    CHECK(relu(c, {-16, 6, 10, 48}, &cnt) == Frame{0, 1, 2, -4});
    CHECK(cnt.output == 1);
    CHECK(cnt.overflows()[0].conversion == "output");
}

TEST_CASE("relu: 500 random format pairs against the sc_fix golden", "[kernels][relu][golden]") {
    std::mt19937_64 rng(0xe1u);
    int bad = 0;
    std::uint64_t total_ovf = 0;
    for (int k = 0; k < 500; ++k) {
        ReluConfig c;
        c.simd = uniform(rng, 1, 8);
        c.channels = c.simd * uniform(rng, 1, 8);
        c.input = arith_test::random_format(rng, 1, 24, 0.85);
        c.output = arith_test::format_with_frac(rng, 1, 24, c.input.frac_bits() - uniform(rng, -3, 5), 0.8);
        const Frame in = arith_test::random_raws(rng, c.input, (std::size_t)uniform(rng, 1, 16) * c.channels);
        ReluCounters cnt;
        const Frame got = relu(c, in, &cnt);
        const golden::Converted g = golden::relu(in, golden::fmt_of(c.input), golden::fmt_of(c.output));
        if ((got != g.out || cnt.output != g.overflows) && ++bad <= 3)
            UNSCOPED_INFO("relu " << c.input.str() << " -> " << c.output.str());
        total_ovf += g.overflows;
    }
    CHECK(bad == 0);
    CHECK(total_ovf > 0);
}
