// Requant against the sc_fix golden on random format pairs (every quantization and overflow
// mode), plus validation, a hand case and the in-place form.
#include <catch2/catch.hpp>

#include <random>

#include "golden/elementwise_golden.hpp"
#include "kernels/arith_random.hpp"
#include "kernels/requant.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;

TEST_CASE("requant: validate names SIMDWidth and IFMChannels", "[kernels][requant]") {
    RequantConfig c;
    c.channels = 64;
    c.simd = 3;
    CHECK_THROWS_WITH(c.validate("fc3.requant"),
                      Catch::Contains("fc3.requant") && Catch::Contains("SIMDWidth 3 does not divide IFMChannels 64"));
    c.simd = 0;
    CHECK_THROWS_AS(c.validate(), InputError);
    c.simd = 8;
    CHECK_NOTHROW(c.validate());
    CHECK(c.fold() == 8);
    c.input = fx::Format::make(8, 3, true);
    CHECK_THROWS_AS(requant(c, Frame(63, 0)), InputError);                     // not whole pixels
    CHECK_THROWS_WITH(requant(c, Frame(64, 300)), Catch::Contains("raw 300"));  // not a raw of Input
}

TEST_CASE("requant: hand case, round half to even and saturate", "[kernels][requant]") {
    RequantConfig c;
    c.channels = 4;
    c.simd = 2;
    c.input = fx::Format::make(16, 8, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);  // 8 frac bits
    c.output = fx::Format::make(6, 4, true, fx::Quant::RND_CONV, fx::Overflow::SAT);   // 2 frac bits, [-8, 7.75]
    // 1.125 (tie 1.0/1.25 -> even 1.0), 1.375 (tie -> even 1.5), -2.625 (tie -> even -2.5),
    // 100.0 (saturates to 7.75), -100.0 (to -8.0), 0.0.
    RequantCounters cnt;
    CHECK(requant(c, {288, 352, -672, 25600, -25600, 0, 64, -64}, &cnt) == Frame{4, 6, -10, 31, -32, 0, 1, -1});
    CHECK(cnt.output == 2);
    CHECK(cnt.overflows()[0].conversion == "output");
    // In place: each value read before it is written.
    Frame v{288, 352, -672, 25600};
    requant(c, v, v);
    CHECK(v == Frame{4, 6, -10, 31});
}

TEST_CASE("requant: 500 random format pairs against the sc_fix golden", "[kernels][requant][golden]") {
    std::mt19937_64 rng(0x5e9u);
    int bad = 0;
    std::uint64_t total_ovf = 0;
    for (int k = 0; k < 500; ++k) {
        RequantConfig c;
        c.simd = uniform(rng, 1, 8);
        c.channels = c.simd * uniform(rng, 1, 8);
        // An accumulator-like input (wide, the library's modes) into a narrower output of any modes.
        c.input = arith_test::format_with_frac(rng, 8, 40, uniform(rng, 0, 16), 0.9);
        c.output = arith_test::format_with_frac(rng, 2, 20, c.input.frac_bits() - uniform(rng, -2, 12), 0.85);
        const Frame in = arith_test::random_raws(rng, c.input, (std::size_t)uniform(rng, 1, 16) * c.channels);
        RequantCounters cnt;
        const Frame got = requant(c, in, &cnt);
        const golden::Converted g = golden::requant(in, golden::fmt_of(c.input), golden::fmt_of(c.output));
        if ((got != g.out || cnt.output != g.overflows) && ++bad <= 3)
            UNSCOPED_INFO("requant " << c.input.str() << " -> " << c.output.str());
        total_ovf += g.overflows;
    }
    CHECK(bad == 0);
    CHECK(total_ovf > 0);
}
