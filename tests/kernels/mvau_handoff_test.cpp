// MvauEngine's narrow hand-off (set_output_into / run_prepacked: a layer writes the next
// layer's packed bytes or int16s, not int64 frames) and its window maximum
// (set_output_window_max: a max-pool folded into the conversion), against the sc_fix golden
// model of the layers run one by one: random configurations on both integer paths, producer
// and consumer on either, with and without the fused ReLU, over more rows than a conversion
// chunk; the refusals where the bits could differ.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <stdexcept>

#include "kernels/arith_random.hpp"
#include "kernels/mvau_engine.hpp"
#include "kernels/mvau_fixtures.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;
using mvau_fixtures::same_counters;

namespace {

// A conv layer of c_in -> c_out with 8-bit weights, `input` and an output of at most 8 bits
// whose fractional bits lie below the accumulator's (so Q_Out rounds and saturates).
MvauConfig random_layer(std::mt19937_64& rng, int c_in, int c_out, const fx::Format& input) {
    MvauConfig c;
    c.variant = MvauVariant::Conv;
    c.pe = 1;
    c.simd = 1;
    c.in_channels = c_in;
    c.out_channels = c_out;
    c.input = input;
    c.weight = arith_test::random_format(rng, 2, 8, 1.0);
    const int prod_frac = c.input.frac_bits() + c.weight.frac_bits();
    c.mul = fx::Format::make(17, 17 - prod_frac, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);
    c.acc = fx::Format::make(32, 32 - prod_frac, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);
    c.bias = arith_test::format_with_frac(rng, 2, 12, c.acc.frac_bits(), 0.9);
    c.output = arith_test::format_with_frac(rng, 2, 8, c.acc.frac_bits() - uniform(rng, 0, 10), 0.8);
    c.output.overflow = rng() % 2 ? fx::Overflow::SAT : fx::Overflow::WRAP;
    return c;
}

struct Layer {
    MvauConfig cfg;
    std::vector<std::int64_t> m, b;
};

Layer make_layer(std::mt19937_64& rng, int c_in, int c_out, const fx::Format& input) {
    Layer l;
    l.cfg = random_layer(rng, c_in, c_out, input);
    l.m = arith_test::random_raws(rng, l.cfg.weight, (std::size_t)c_in * c_out);
    l.b = arith_test::random_raws(rng, l.cfg.bias, (std::size_t)c_out);
    return l;
}

golden::MvauResult golden_of(const Layer& l, const Frame& in) {
    return golden::mvau(mvau_fixtures::spec_of(l.cfg), l.m, l.b,
                        mvau_fixtures::replicate(in, l.cfg.in_channels, l.cfg.neuron_fold()));
}

bool supported(bool int8) { return int8 ? detail::int8_gemm_supported() : detail::int16_gemm_supported(); }

MvauEngine::Options path(bool int8) {
    MvauEngine::Options o;
    o.int8_kernel = int8;
    return o;
}

}  // namespace

TEST_CASE("mvau hand-off: a layer writing the next one's packed input gives the golden bits of both",
          "[kernels][mvau][handoff]") {
    std::mt19937_64 rng(0x4a0ff);
    int runs = 0, chunked = 0;
    for (bool int8_a : {true, false})
        for (bool int8_b : {true, false}) {
            if (!supported(int8_a) || !supported(int8_b)) {
                WARN("this CPU lacks an integer kernel: hand-offs " << int8_a << int8_b << " not run");
                continue;
            }
            for (int k = 0; k < 12; ++k) {
                const int c_in = uniform(rng, 1, 48), c_mid = uniform(rng, 1, 48), c_out = uniform(rng, 1, 40);
                const Layer a = make_layer(rng, c_in, c_mid, arith_test::random_format(rng, 2, 8, 0.8));
                const Layer b = make_layer(rng, c_mid, c_out, a.cfg.output);  // b reads a's raws
                const bool relu = rng() % 2;
                const std::size_t pixels = (std::size_t)uniform(rng, 1, 400);
                const Frame in = arith_test::random_raws(rng, a.cfg.input, pixels * (std::size_t)c_in);

                MvauEngine ea(a.cfg, mvau_pack_weights(a.cfg, a.m, a.b), path(int8_a));
                MvauEngine eb(b.cfg, mvau_pack_weights(b.cfg, b.m, b.b), path(int8_b));
                INFO("config " << k << " a: " << ea.path_reason() << "; b: " << eb.path_reason() << "; relu " << relu
                               << ", " << pixels << " pixels");
                REQUIRE(ea.set_rectify(relu));
                REQUIRE(ea.set_output_into(&eb));
                Frame untouched{7, 7}, out;
                MvauCounters ca, cb;
                ea.run(in, untouched, &ca);
                eb.run_prepacked(pixels, out, &cb);
                CHECK(untouched == Frame{7, 7});  // the int64 frame is not written

                const auto ga = golden_of(a, in);
                Frame mid = ga.out;
                if (relu)
                    for (auto& v : mid) v = v < 0 ? 0 : v;
                const auto gb = golden_of(b, mid);
                CHECK(same_counters(ca, ga));
                CHECK(out == gb.out);
                CHECK(same_counters(cb, gb));
                CHECK_THROWS_AS(eb.run_prepacked(pixels + 1, out, &cb), std::logic_error);
                ++runs;
                chunked += pixels * (std::size_t)c_mid > 4096 + (std::size_t)c_mid * 4;
            }
        }
    if (runs) CHECK(chunked > 0);  // some runs converted more than one chunk of rows
}

TEST_CASE("mvau hand-off: refused where the next layer's input check could fail or there is no packed input",
          "[kernels][mvau][handoff]") {
    std::mt19937_64 rng(0x4a100);
    Layer a = make_layer(rng, 8, 8, library_format(8, 3));
    // An 8-bit output two fractional bits below the accumulator's (a narrower one exists).
    a.cfg.output = fx::Format::make(8, 8 - (a.cfg.acc.frac_bits() - 2), true, fx::Quant::RND_CONV, fx::Overflow::SAT);
    Layer b = make_layer(rng, 8, 4, a.cfg.output);
    MvauEngine ea(a.cfg, mvau_pack_weights(a.cfg, a.m, a.b));
    if (!ea.packed_input().bytes) {
        WARN("no integer kernel on this CPU: nothing hands off");
        return;
    }
    // b's input narrower than a's output: a raw of a could be a bad raw of b.
    b.cfg.input = fx::Format::make(a.cfg.output.width - 1, a.cfg.output.int_bits - 1, a.cfg.output.is_signed);
    b = make_layer(rng, 8, 4, b.cfg.input);
    MvauEngine narrow_in(b.cfg, mvau_pack_weights(b.cfg, b.m, b.b));
    CHECK_FALSE(ea.set_output_into(&narrow_in));
    // Channels that do not match.
    const Layer wide = make_layer(rng, 9, 4, a.cfg.output);
    MvauEngine other(wide.cfg, mvau_pack_weights(wide.cfg, wide.m, wide.b));
    CHECK_FALSE(ea.set_output_into(&other));
    // A consumer on the float path has no packed input; a producer on it does not hand off.
    MvauEngine::Options floats;
    floats.int8_kernel = floats.int16_kernel = false;
    const Layer c = make_layer(rng, 8, 4, a.cfg.output);
    MvauEngine fc(c.cfg, mvau_pack_weights(c.cfg, c.m, c.b), floats);
    CHECK(fc.packed_input().bytes == 0);
    CHECK_FALSE(ea.set_output_into(&fc));
    MvauEngine fa(a.cfg, mvau_pack_weights(a.cfg, a.m, a.b), floats);
    MvauEngine eb(c.cfg, mvau_pack_weights(c.cfg, c.m, c.b));
    CHECK_FALSE(fa.set_output_into(&eb));
    // A window maximum and a hand-off exclude each other.
    REQUIRE(ea.set_output_window_max(2));
    CHECK_FALSE(ea.set_output_into(&eb));
    REQUIRE(ea.set_output_window_max(0));
    CHECK(ea.set_output_into(&eb));
    CHECK_FALSE(ea.set_output_window_max(2));
}

TEST_CASE("mvau window max: the maxima of each window of rows are the golden layer's, max-pooled",
          "[kernels][mvau][handoff]") {
    std::mt19937_64 rng(0x4a101);
    int runs = 0;
    for (bool int8 : {true, false}) {
        if (!supported(int8)) continue;
        for (int k = 0; k < 16; ++k) {
            const int c_in = uniform(rng, 1, 40), c_out = uniform(rng, 1, 64);
            const Layer a = make_layer(rng, c_in, c_out, arith_test::random_format(rng, 2, 8, 0.8));
            const std::size_t window = (std::size_t)uniform(rng, 1, 30), windows = (std::size_t)uniform(rng, 1, 20);
            const std::size_t pixels = window * windows;
            const bool relu = rng() % 2;
            const Frame in = arith_test::random_raws(rng, a.cfg.input, pixels * (std::size_t)c_in);
            MvauEngine e(a.cfg, mvau_pack_weights(a.cfg, a.m, a.b), path(int8));
            INFO("config " << k << " " << e.path_reason() << "; window " << window << " x " << windows << ", relu "
                           << relu);
            REQUIRE(e.set_rectify(relu));
            REQUIRE(e.set_output_window_max(window));
            Frame out;
            MvauCounters cnt;
            e.run(in, out, &cnt);
            const auto g = golden_of(a, in);
            Frame want((std::size_t)windows * c_out);
            for (std::size_t w = 0; w < windows; ++w)
                for (int o = 0; o < c_out; ++o) {
                    std::int64_t m = INT64_MIN;
                    for (std::size_t r = 0; r < window; ++r) {
                        std::int64_t v = g.out[(w * window + r) * (std::size_t)c_out + (std::size_t)o];
                        if (relu && v < 0) v = 0;
                        m = v > m ? v : m;
                    }
                    want[w * (std::size_t)c_out + (std::size_t)o] = m;
                }
            CHECK(out == want);
            CHECK(same_counters(cnt, g));  // Q_Out counted on every row, before the maximum
            if (window > 1) {
                const Frame ragged(in.begin(), in.end() - c_in);
                CHECK_THROWS_AS(e.run(ragged, out, &cnt), std::logic_error);
            }
            ++runs;
        }
    }
    if (!runs) WARN("this CPU has no integer kernel: window max not run");
}
