// Residual add against the sc_fix golden on random formats, plus validation.
#include <catch2/catch.hpp>

#include <random>

#include "golden/elementwise_golden.hpp"
#include "kernels/add.hpp"
#include "kernels/arith_random.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;

TEST_CASE("add: validate and shape errors", "[kernels][add]") {
    AddConfig c;
    c.channels = 10;
    c.simd = 4;
    CHECK_THROWS_WITH(c.validate("res1"), Catch::Contains("res1") && Catch::Contains("SIMDWidth 4 does not divide NumChannels 10"));
    c.simd = 5;
    CHECK_NOTHROW(c.validate());
    CHECK_THROWS_WITH(residual_add(c, Frame(10, 0), Frame(20, 0)), Catch::Contains("pixels"));
    CHECK_THROWS_WITH(residual_add(c, Frame(10, 0), Frame(10, 500)), Catch::Contains("add input b[0]"));
    c.input_b = fx::Format::make(64, -40, true);
    CHECK_THROWS_AS(c.validate(), InputError);
}

TEST_CASE("add: hand case with rounding and wrap", "[kernels][add]") {
    AddConfig c;
    c.channels = 3;
    c.input_a = fx::Format::make(8, 4, true);                         // 4 frac bits
    c.input_b = fx::Format::make(8, 2, true);                         // 6 frac bits
    c.output = fx::Format::make(6, 4, true, fx::Quant::RND_CONV);     // 2 frac bits, [-8, 7.75]
    AddCounters cnt;
    // 1.0 + 0.125 = 1.125 -> tie, to even: 1.0 (raw 4); 7.5 + 0.5 = 8 -> wraps to -8 (raw -32);
    // -0.5 + (-0.375) = -0.875 -> tie, to even: -1.0 (raw -4)
    CHECK(residual_add(c, {16, 120, -8}, {8, 32, -24}, &cnt) == Frame{4, -32, -4});
    CHECK(cnt.output == 1);
}

TEST_CASE("add: 500 random format triples against the sc_fix golden", "[kernels][add][golden]") {
    std::mt19937_64 rng(0xadd);
    int bad = 0;
    std::uint64_t total_ovf = 0;
    for (int k = 0; k < 500; ++k) {
        AddConfig c;
        c.simd = uniform(rng, 1, 8);
        c.channels = c.simd * uniform(rng, 1, 8);
        c.input_a = arith_test::random_format(rng, 1, 32, 0.85);
        c.input_b = arith_test::format_with_frac(rng, 1, 32, c.input_a.frac_bits() + uniform(rng, -6, 6), 0.85);
        const int fine = std::max(c.input_a.frac_bits(), c.input_b.frac_bits());
        c.output = arith_test::format_with_frac(rng, 1, 32, fine - uniform(rng, -2, 6), 0.8);
        const std::size_t n = (std::size_t)uniform(rng, 1, 16) * c.channels;
        const Frame a = arith_test::random_raws(rng, c.input_a, n), b = arith_test::random_raws(rng, c.input_b, n);
        AddCounters cnt;
        const Frame got = residual_add(c, a, b, &cnt);
        const golden::Converted g = golden::add(a, golden::fmt_of(c.input_a), b, golden::fmt_of(c.input_b),
                                                golden::fmt_of(c.output));
        if ((got != g.out || cnt.output != g.overflows) && ++bad <= 3)
            UNSCOPED_INFO("add " << c.input_a.str() << " + " << c.input_b.str() << " -> " << c.output.str());
        total_ovf += g.overflows;
    }
    CHECK(bad == 0);
    CHECK(total_ovf > 0);
}
