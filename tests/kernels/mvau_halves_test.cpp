// MvauEngine::run_shared_halves (rows [left half | right half] that share halves, as a
// grouper's [neighbour | center] rows do) against the sc_fix golden model on the full rows:
// random configurations on the integer paths, with the sharing checked to have happened;
// keys that lie (a row whose half differs from its key's first row) fall back to the plain
// run with the same bits; a bad raw is refused with run()'s error.
#include <catch2/catch.hpp>

#include <random>

#include "kernels/arith_random.hpp"
#include "kernels/mvau_engine.hpp"
#include "kernels/mvau_fixtures.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;

namespace {

struct Grouped {
    Frame rows;
    std::vector<std::uint32_t> left_key, right_key;
};

// G groups of S rows: row (g, k) = [left pool[nb] | right pool[g]], nb random in [0, P).
Grouped grouped_rows(std::mt19937_64& rng, const fx::Format& f, int half, int P, int G, int S) {
    const auto left = arith_test::random_raws(rng, f, (std::size_t)P * half);
    const auto right = arith_test::random_raws(rng, f, (std::size_t)G * half);
    Grouped r;
    for (int g = 0; g < G; ++g)
        for (int k = 0; k < S; ++k) {
            const int nb = uniform(rng, 0, P - 1);
            r.rows.insert(r.rows.end(), left.begin() + (std::ptrdiff_t)nb * half,
                          left.begin() + (std::ptrdiff_t)(nb + 1) * half);
            r.rows.insert(r.rows.end(), right.begin() + (std::ptrdiff_t)g * half,
                          right.begin() + (std::ptrdiff_t)(g + 1) * half);
            r.left_key.push_back((std::uint32_t)nb);
            r.right_key.push_back((std::uint32_t)g);
        }
    return r;
}

std::string golden_diff(const MvauConfig& c, const std::vector<std::int64_t>& m, const std::vector<std::int64_t>& b,
                        const Frame& in, const Frame& got, const MvauCounters& cnt) {
    const auto g = golden::mvau(mvau_fixtures::spec_of(c), m, b,
                                mvau_fixtures::replicate(in, c.in_channels, c.neuron_fold()));
    if (got != g.out) return "bits differ";
    if (cnt.mul != g.mul || cnt.acc != g.acc || cnt.bias != g.bias || cnt.output != g.output) return "counters differ";
    return "";
}

}  // namespace

TEST_CASE("mvau halves: shared halves give the golden bits of the full rows, on both integer paths",
          "[kernels][mvau][halves]") {
    std::mt19937_64 rng(0x4a1f);
    for (bool int8 : {true, false}) {
        MvauEngine::Options opt;
        opt.int8_kernel = int8;
        if (int8 ? !detail::int8_gemm_supported() : !detail::int16_gemm_supported()) {
            WARN("this CPU lacks the " << (int8 ? "int8 (AVX-512 VNNI)" : "int16 (AVX2)") << " kernel");
            continue;
        }
        int shared = 0;
        for (int k = 0; k < 40; ++k) {
            MvauConfig c;
            c.variant = rng() % 2 ? MvauVariant::Fc : MvauVariant::Conv;
            const int half = uniform(rng, 1, 40);
            c.pe = uniform(rng, 1, 2);
            c.simd = 2;
            c.in_channels = 2 * half;
            c.out_channels = c.pe * uniform(rng, 1, 20);
            c.input = arith_test::random_format(rng, 2, 8, 0.8);
            c.weight = arith_test::random_format(rng, 2, 8, 1.0);
            const int prod_frac = c.input.frac_bits() + c.weight.frac_bits();
            c.mul = fx::Format::make(17, 17 - prod_frac, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);
            c.acc = fx::Format::make(32, 32 - prod_frac, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);
            c.bias = arith_test::format_with_frac(rng, 2, 12, c.acc.frac_bits(), 0.9);
            c.output = arith_test::format_with_frac(rng, 2, 16, c.acc.frac_bits() - uniform(rng, 0, 10), 0.8);
            const auto m = arith_test::random_raws(rng, c.weight, (std::size_t)c.in_channels * c.out_channels);
            const auto b = arith_test::random_raws(rng, c.bias, (std::size_t)c.out_channels);
            const int P = uniform(rng, 1, 30), G = uniform(rng, 1, 9), S = uniform(rng, 1, 6);
            const Grouped in = grouped_rows(rng, c.input, half, P, G, S);
            MvauEngine e(c, mvau_pack_weights(c, m, b), opt);
            REQUIRE(e.has_halves());
            Frame got;
            MvauCounters cnt;
            e.run_shared_halves(in.rows, in.left_key, (std::size_t)P, in.right_key, (std::size_t)G, got, &cnt);
            INFO("config " << k << " " << e.path_reason());
            CHECK(golden_diff(c, m, b, in.rows, got, cnt).empty());
            CHECK(e.last_shared_halves() > 0);
            shared += e.last_shared_halves() > 0;
        }
        CHECK(shared == 40);
    }
}

TEST_CASE("mvau halves: keys that lie fall back to the plain run; a bad raw is run()'s error",
          "[kernels][mvau][halves]") {
    std::mt19937_64 rng(0x4a20);
    MvauConfig c = MvauConfig::conv(16, 8, 2, 2);
    c.input = library_format(8, 3);
    c.weight = library_format(8, 1);
    c.mul = library_format(16, 4);
    c.acc = library_format(32, 20);
    c.bias = library_format(8, 3);
    c.output = fx::Format::make(8, 3, true, fx::Quant::RND_CONV, fx::Overflow::SAT);
    const auto m = arith_test::random_raws(rng, c.weight, 16 * 8);
    const auto b = arith_test::random_raws(rng, c.bias, 8);
    Grouped in = grouped_rows(rng, c.input, 8, 5, 3, 4);
    MvauEngine e(c, mvau_pack_weights(c, m, b));
    if (!e.has_halves()) {
        WARN("no integer kernel on this CPU: nothing is shared");
        return;
    }
    // Row 5's left half changed: its key no longer names its half.
    in.rows[5 * 16 + 2] = in.rows[5 * 16 + 2] == 7 ? 6 : 7;
    Frame got;
    MvauCounters cnt;
    e.run_shared_halves(in.rows, in.left_key, 5, in.right_key, 3, got, &cnt);
    CHECK(golden_diff(c, m, b, in.rows, got, cnt).empty());
    CHECK(e.last_shared_halves() == 0);
    // A key out of range (on rows that do share): plain, same bits.
    in = grouped_rows(rng, c.input, 8, 5, 3, 4);
    auto keys = in.left_key;
    keys[3] = 99;
    MvauCounters cnt2;
    e.run_shared_halves(in.rows, keys, 5, in.right_key, 3, got, &cnt2);
    CHECK(golden_diff(c, m, b, in.rows, got, cnt2).empty());
    CHECK(e.last_shared_halves() == 0);
    // A raw outside Input in a representative row: the error run() gives.
    Frame bad = in.rows;
    bad[1] = 1000;
    CHECK_THROWS_AS(e.run_shared_halves(bad, in.left_key, 5, in.right_key, 3, got, nullptr), InputError);
}
