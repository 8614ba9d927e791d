// The MVAU engine's AVX2 int16 path (kernels/mvau_int16.hpp, vpmaddwd) against the sc_fix
// golden model (tests/golden, the spec's ordered loop): random configurations of up to
// 16-bit raws with every output mode and odd shapes (inputs padded to pairs, outputs to
// 8-lane tiles, pixel tails); the selector's bound X * sum_c |w[o][c]| < 2^31 taken one raw
// inside and refused one raw outside; and the path forced off. The int8 (VNNI) kernel is
// off throughout, so that these run the int16 kernel on CPUs with and without AVX-512.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <string>

#include "golden/mvau_golden.hpp"
#include "kernels/arith_random.hpp"
#include "kernels/mvau.hpp"
#include "kernels/mvau_engine.hpp"
#include "kernels/mvau_fixtures.hpp"
#include "kernels/mvau_int16.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;
using mvau_fixtures::engine_vs_golden;
using Path = MvauEngine::Path;

namespace {

MvauEngine::Options int16_only() {
    MvauEngine::Options o;
    o.int8_kernel = false;
    return o;
}

// The selector's bound, computed here from its definition: the largest |raw| of the input
// format times the largest row sum of |w|.
bool within_int16_bound(const fx::Format& input, const std::vector<std::int64_t>& m, int c_in, int c_out) {
    const std::int64_t x = std::max(-input.min_raw(), input.max_raw());
    std::int64_t row = 0;
    for (int o = 0; o < c_out; ++o) {
        std::int64_t s = 0;
        for (int c = 0; c < c_in; ++c) s += std::abs(m[(std::size_t)o * c_in + c]);
        row = std::max(row, s);
    }
    return (__int128)x * row < ((__int128)1 << 31);
}

}  // namespace

TEST_CASE("mvau int16: random configurations up to 16-bit raws, every output mode, against the sc_fix golden",
          "[kernels][mvau][int16]") {
    if (!detail::int16_gemm_supported()) {
        WARN("this CPU has no AVX2: the int16 kernel is never chosen here");
        return;
    }
    std::mt19937_64 rng(0x16a2);
    int bad = 0, int16 = 0, expected_int16 = 0;
    for (int k = 0; k < 300; ++k) {
        MvauConfig c;
        c.variant = rng() % 2 ? MvauVariant::Fc : MvauVariant::Conv;
        c.pe = uniform(rng, 1, 3);
        c.simd = uniform(rng, 1, 3);
        c.out_channels = c.pe * uniform(rng, 1, 13);  // 1..39: partial 8-lane tiles
        c.in_channels = c.simd * uniform(rng, 1, 25);  // 1..75: odd counts padded to pairs
        // Narrow enough that most configurations fit the bound, wide enough to reach it.
        const int in_w = uniform(rng, 2, 16), w_w = uniform(rng, 2, in_w > 12 ? 8 : 16);
        c.input = arith_test::random_format(rng, in_w, in_w, rng() % 4 ? 1.0 : 0.0);
        if (!c.input.is_signed && c.input.width > 15) c.input = fx::Format::make(15, c.input.int_bits, false,
                                                                                   c.input.quant, c.input.overflow);
        c.weight = arith_test::random_format(rng, w_w, w_w, 1.0);
        const int prod_frac = c.input.frac_bits() + c.weight.frac_bits();
        c.mul = fx::Format::make(33, 33 - prod_frac, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);
        const int acc_shift = uniform(rng, 0, 3);
        c.acc = fx::Format::make(48, 48 - (prod_frac + acc_shift), true, fx::kAllQuant[rng() % 7],
                                 rng() % 3 ? fx::Overflow::WRAP : fx::Overflow::SAT);
        c.bias = arith_test::format_with_frac(rng, 2, 12, c.acc.frac_bits() + uniform(rng, -3, 3), 0.9);
        c.output = arith_test::format_with_frac(rng, 2, 24, c.acc.frac_bits() - uniform(rng, 0, 20), 0.8);
        const auto m = arith_test::random_raws(rng, c.weight, (std::size_t)c.in_channels * c.out_channels);
        const auto b = arith_test::random_raws(rng, c.bias, (std::size_t)c.out_channels);
        const Frame in = arith_test::random_raws(rng, c.input, (std::size_t)uniform(rng, 1, 11) * c.in_channels);
        const bool expect = within_int16_bound(c.input, m, c.in_channels, c.out_channels);
        Path p = Path::Reference;
        const std::string why = engine_vs_golden(c, m, b, in, int16_only(), &p);
        int16 += p == Path::Int16Gemm;
        expected_int16 += expect;
        if ((!why.empty() || (p == Path::Int16Gemm) != expect) && ++bad <= 5)
            UNSCOPED_INFO("config " << k << ": Cin " << c.in_channels << " Cout " << c.out_channels << " in "
                                    << c.input.str() << " w " << c.weight.str() << " acc " << c.acc.str() << " out "
                                    << c.output.str() << " expected int16 " << expect << ": "
                                    << (why.empty() ? "path " + std::to_string((int)p) : why));
    }
    CHECK(bad == 0);
    CHECK(int16 == expected_int16);
    CHECK(int16 >= 200);  // most of them fit; the rest took another path, with golden bits too
}

TEST_CASE("mvau int16: the bound X * sum|w| < 2^31 taken one raw inside, refused one raw outside",
          "[kernels][mvau][int16]") {
    if (!detail::int16_gemm_supported()) {
        WARN("this CPU has no AVX2: the int16 kernel is never chosen here");
        return;
    }
    // 16-bit inputs: X = 32768. Weights -32768, 32767 and t: sum|w| = 65535 + |t|, so
    // X * sum|w| = 2^31 - 32768 for t = 0 (inside) and 2^31 for t = 1 (one raw past it).
    // Inputs -32768, 32767, 32767 make the first pair's sum 2^30 + 32767^2 = 2^31 - 65535,
    // the largest partial sum the kernel can meet there. The Acc (WRAP, 40 bits) holds every
    // partial sum, so only the kernel's bound decides; past it the double GEMM takes over.
    for (int t : {0, 1}) {
        MvauConfig c = MvauConfig::fc(3, 2, 1, 1);
        c.input = library_format(16, 1);
        c.weight = library_format(16, 1);
        c.mul = library_format(32, 2);
        c.acc = library_format(40, 10);
        c.bias = library_format(8, 1);
        c.output = fx::Format::make(24, 10, true, fx::Quant::RND_CONV, fx::Overflow::SAT);
        const std::vector<std::int64_t> m{-32768, 32767, t, 32767, -32768, -t}, b{5, -7};
        const Frame in{-32768, 32767, 32767, 32767, -32768, -32768, 0, 0, 0};
        Path p = Path::Reference;
        CHECK(engine_vs_golden(c, m, b, in, int16_only(), &p).empty());
        CHECK(p == (t == 0 ? Path::Int16Gemm : Path::DoubleGemm));
    }
}

TEST_CASE("mvau int16: forced off, the same configuration runs the float GEMM with the same bits",
          "[kernels][mvau][int16]") {
    std::mt19937_64 rng(0x16f0);
    MvauConfig c = MvauConfig::conv(37, 21, 1, 1);
    c.input = library_format(12, 3);
    c.weight = library_format(9, 1);
    c.mul = library_format(24, 6);
    c.acc = library_format(32, 12);
    c.bias = library_format(12, 4);
    c.output = fx::Format::make(10, 4, true, fx::Quant::RND_CONV, fx::Overflow::SAT_SYM);
    const auto m = arith_test::random_raws(rng, c.weight, (std::size_t)37 * 21);
    const auto b = arith_test::random_raws(rng, c.bias, 21);
    const Frame in = arith_test::random_raws(rng, c.input, (std::size_t)7 * 37);
    MvauEngine::Options off = int16_only();
    off.int16_kernel = false;
    Path p = Path::Reference;
    CHECK(engine_vs_golden(c, m, b, in, off, &p).empty());
    CHECK(p == Path::FloatGemm);
    if (detail::int16_gemm_supported()) {
        CHECK(engine_vs_golden(c, m, b, in, int16_only(), &p).empty());
        CHECK(p == Path::Int16Gemm);
    }
}
