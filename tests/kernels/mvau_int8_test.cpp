// The MVAU engine's exact fast paths against the sc_fix golden model (tests/golden, the
// spec's ordered loop), on the edges of their bounds: the int8 kernel (AVX-512 VNNI, int32
// partial sums below 2^31) on random 8-bit configurations with every output mode and odd
// shapes (padding of inputs to 4 bytes, of outputs to 16 lanes, pixel tails), the selector
// refusing it one input channel past the int32 bound, and the float GEMM refused exactly
// where partial sums reach 2^24.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "golden/mvau_golden.hpp"
#include "kernels/mvau_fixtures.hpp"
#include "kernels/arith_random.hpp"
#include "kernels/mvau.hpp"
#include "kernels/mvau_engine.hpp"
#include "kernels/mvau_int8.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;
using mvau_fixtures::engine_vs_golden;
using Path = MvauEngine::Path;

TEST_CASE("mvau int8: random 8-bit configurations, every output mode, against the sc_fix golden",
          "[kernels][mvau][int8]") {
    if (!detail::int8_gemm_supported()) {
        WARN("this CPU has no AVX-512 VNNI: the int8 kernel is never chosen here");
        return;
    }
    std::mt19937_64 rng(0x1e8);
    int bad = 0, int8 = 0;
    for (int k = 0; k < 300; ++k) {
        MvauConfig c;
        c.variant = rng() % 2 ? MvauVariant::Fc : MvauVariant::Conv;
        c.pe = uniform(rng, 1, 3);
        c.simd = uniform(rng, 1, 3);
        c.out_channels = c.pe * uniform(rng, 1, 25);  // 1..75: partial 16-lane tiles
        c.in_channels = c.simd * uniform(rng, 1, 60);  // 1..180: inputs padded to 4 bytes
        const bool in_signed = rng() % 4 != 0;
        c.input = arith_test::random_format(rng, 2, 8, in_signed ? 1.0 : 0.0);
        c.weight = arith_test::random_format(rng, 2, 8, 1.0);
        const int prod_frac = c.input.frac_bits() + c.weight.frac_bits();
        c.mul = fx::Format::make(17, 17 - prod_frac, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);
        const int acc_shift = uniform(rng, 0, 3);
        c.acc = fx::Format::make(32, 32 - (prod_frac + acc_shift), true, fx::kAllQuant[rng() % 7],
                                 rng() % 3 ? fx::Overflow::WRAP : fx::Overflow::SAT);
        c.bias = arith_test::format_with_frac(rng, 2, 12, c.acc.frac_bits() + uniform(rng, -3, 3), 0.9);
        c.output = arith_test::format_with_frac(rng, 2, 16, c.acc.frac_bits() - uniform(rng, 0, 10), 0.8);
        const auto m = arith_test::random_raws(rng, c.weight, (std::size_t)c.in_channels * c.out_channels);
        const auto b = arith_test::random_raws(rng, c.bias, (std::size_t)c.out_channels);
        const Frame in = arith_test::random_raws(rng, c.input, (std::size_t)uniform(rng, 1, 11) * c.in_channels);
        Path p = Path::Reference;
        const std::string why = engine_vs_golden(c, m, b, in, MvauEngine::Options{}, &p);
        int8 += p == Path::Int8Gemm;
        if (!why.empty() && ++bad <= 5)
            UNSCOPED_INFO("config " << k << ": Cin " << c.in_channels << " Cout " << c.out_channels << " in "
                                    << c.input.str() << " w " << c.weight.str() << " acc " << c.acc.str() << " out "
                                    << c.output.str() << ": " << why);
    }
    CHECK(bad == 0);
    CHECK(int8 == 300);  // every one of these fits: 8-bit raws, |sums| far below 2^31
}

TEST_CASE("mvau int8: the selector refuses the int8 kernel one channel past the int32 bound",
          "[kernels][mvau][int8]") {
    if (!detail::int8_gemm_supported()) {
        WARN("this CPU has no AVX-512 VNNI: the int8 kernel is never chosen here");
        return;
    }
    // Inputs 127 (byte u = 255) and weights -128: every partial sum of u*w is -32640 * c, and
    // 32640 * 65793 = 2^31 - 128 while 32640 * 65794 = 2^31 + 32512. The Acc (WRAP, 40 bits)
    // holds every partial sum of raw products (-16256 * C_in), so only the kernel's own bound
    // decides; past it the int16 kernel (AVX2) or else the double GEMM takes over (the sums
    // exceed 2^24). Same bits either way.
    for (int cin : {65793, 65794}) {
        MvauConfig c = MvauConfig::fc(cin, 1, 1, 1);
        c.input = library_format(8, 1);
        c.weight = library_format(8, 1);
        c.mul = library_format(16, 2);
        c.acc = library_format(40, 26);
        c.bias = library_format(8, 1);
        c.output = fx::Format::make(16, 16, true, fx::Quant::RND_CONV, fx::Overflow::SAT);
        const std::vector<std::int64_t> m((std::size_t)cin, -128), b{5};
        Path p = Path::Reference;
        CHECK(engine_vs_golden(c, m, b, Frame((std::size_t)2 * cin, 127), MvauEngine::Options{}, &p).empty());
        const Path past = detail::int16_gemm_supported() ? Path::Int16Gemm : Path::DoubleGemm;
        CHECK(p == (cin == 65793 ? Path::Int8Gemm : past));
    }
}

TEST_CASE("mvau int8: the float GEMM stops exactly where partial sums reach 2^24, golden bits on both sides",
          "[kernels][mvau][int8]") {
    // Inputs and weights -128: products of 2^14 raw units, partial sums up to C_in * 2^14:
    // C_in 1023 stays below 2^24 (float), 1024 reaches it (double). The integer kernels are
    // off here to pin the float selector on any CPU.
    MvauEngine::Options no_int8;
    no_int8.int8_kernel = false;
    no_int8.int16_kernel = false;
    for (int cin : {1023, 1024}) {
        MvauConfig c = MvauConfig::conv(cin, 3, 1, 1);
        c.input = library_format(8, 1);
        c.weight = library_format(8, 1);
        c.mul = library_format(16, 2);
        c.acc = library_format(32, 18);
        c.bias = library_format(8, 1);
        c.output = fx::Format::make(8, 1, true, fx::Quant::RND_CONV, fx::Overflow::SAT_SYM);
        const std::vector<std::int64_t> m((std::size_t)3 * cin, -128), b{127, -128, 0};
        Path p = Path::Reference;
        CHECK(engine_vs_golden(c, m, b, Frame((std::size_t)3 * cin, -128), no_int8, &p).empty());
        CHECK(p == (cin == 1023 ? Path::FloatGemm : Path::DoubleGemm));
        if (detail::int8_gemm_supported()) {  // and the int8 kernel, on both sides: same bits
            CHECK(engine_vs_golden(c, m, b, Frame((std::size_t)3 * cin, -128), MvauEngine::Options{}, &p).empty());
            CHECK(p == Path::Int8Gemm);
        }
    }
}
