// MvauEngine (the bound MVAU of the pipeline) against mvau_layer, bit for bit and counter for
// counter: random configurations on both sides of every fast-path condition, the bounds
// where the path changes, the default 8-bit pipeline formats, counters that add up across
// calls, split calls, and mvau_layer's error messages.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "kernels/arith_random.hpp"
#include "kernels/mvau.hpp"
#include "kernels/mvau_engine.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;

// These tests pin the float/double GEMM selection and its bounds; the integer kernels, which
// the engine prefers where the CPU has them, have their own (tests/kernels/mvau_int8_test.cpp,
// mvau_int16_test.cpp).
static const MvauEngine::Options kFloatPaths{false, false};
using arith_test::uniform;
using Path = MvauEngine::Path;

namespace {

bool same(const MvauCounters& a, const MvauCounters& b) {
    return a.mul == b.mul && a.acc == b.acc && a.bias == b.bias && a.output == b.output;
}

std::string counters_str(const MvauCounters& c) {
    return "mul " + std::to_string(c.mul) + " acc " + std::to_string(c.acc) + " bias " + std::to_string(c.bias) +
           " output " + std::to_string(c.output);
}

std::string config_str(const MvauConfig& c) {
    return std::string(c.variant == MvauVariant::Fc ? "fc" : "conv") + " Cin " + std::to_string(c.in_channels) +
           " Cout " + std::to_string(c.out_channels) + " PE " + std::to_string(c.pe) + " SIMD " +
           std::to_string(c.simd) + " in " + c.input.str() + " w " + c.weight.str() + " bias " + c.bias.str() +
           " mul " + c.mul.str() + " acc " + c.acc.str() + " out " + c.output.str();
}

// The default 8-bit formats of the pipeline.
MvauConfig pipeline_config(int cin, int cout, int pe, int simd, MvauVariant v) {
    MvauConfig c = v == MvauVariant::Fc ? MvauConfig::fc(cin, cout, pe, simd) : MvauConfig::conv(cin, cout, pe, simd);
    c.input = library_format(8, 1);
    c.weight = library_format(8, 1);
    c.bias = library_format(8, 1);
    c.mul = library_format(16, 2);
    c.acc = library_format(32, 18);
    c.output = library_format(8, 1);
    return c;
}

// Random shapes and formats. kind 0: like mvau_test's random configs (mostly the reference
// loop); kind 1: Mul exact and Acc WRAP with a width around the partial-sum bound (either
// side of it); kind 2: like 1 with wide inputs and weights (double GEMM or beyond); kind 3:
// like 1 with unsigned inputs and weights, and Mul and Acc often unsigned.
MvauConfig random_config(std::mt19937_64& rng, int kind) {
    MvauConfig c;
    c.variant = rng() % 2 ? MvauVariant::Fc : MvauVariant::Conv;
    c.pe = uniform(rng, 1, 5);
    c.simd = uniform(rng, 1, 6);
    c.out_channels = c.pe * uniform(rng, 1, 4);
    c.in_channels = c.simd * uniform(rng, 1, 8);
    const int wmax = kind == 2 ? 24 : 12;
    const double p_signed = kind == 3 ? 0.0 : 0.85;
    c.input = arith_test::random_format(rng, kind == 2 ? 10 : 2, wmax, p_signed);
    c.weight = arith_test::random_format(rng, kind == 2 ? 10 : 2, wmax, p_signed);
    const int prod_frac = c.input.frac_bits() + c.weight.frac_bits();
    if (kind == 0) {
        c.mul = arith_test::format_with_frac(rng, 2, 24, prod_frac - uniform(rng, -1, 4), 0.9);
        c.acc = arith_test::format_with_frac(rng, 3, 32, c.mul.frac_bits() - uniform(rng, -2, 4), 0.9);
    } else {
        // Bits of the largest product magnitude, then of the largest partial sum.
        const int prod_bits = c.input.width + c.weight.width;
        int log_cin = 0;
        while ((1 << log_cin) < c.in_channels) ++log_cin;
        const int mul_shift = uniform(rng, 0, 2);
        const double p_signed_acc = kind == 3 ? 0.5 : 0.95;
        const fx::Format modes = arith_test::format_with_frac(rng, 2, 2, 0, p_signed_acc);  // signedness, modes
        const int mul_w = std::max(2, std::min(63, prod_bits + mul_shift + uniform(rng, -1, 2)));
        c.mul = fx::Format::make(mul_w, mul_w - (prod_frac + mul_shift), modes.is_signed, modes.quant, modes.overflow);
        const int acc_shift = uniform(rng, 0, 2);
        const int acc_w = std::min(63, prod_bits + mul_shift + acc_shift + uniform(rng, log_cin - 2, log_cin + 3));
        c.acc = arith_test::format_with_frac(rng, acc_w, acc_w, c.mul.frac_bits() + acc_shift, p_signed_acc);
        if (rng() % 8 != 0) c.acc.overflow = fx::Overflow::WRAP;
    }
    c.bias = arith_test::format_with_frac(rng, 2, 12, c.acc.frac_bits() + uniform(rng, -3, 3), 0.9);
    // Sometimes a bias with many more integer bits than Acc: Q_Acc(bias) overflows.
    if (rng() % 6 == 0) c.bias = fx::Format::make(c.bias.width, c.acc.int_bits + 4, c.bias.is_signed, c.bias.quant);
    const bool wide_out = rng() % 4 == 0;
    c.output = arith_test::format_with_frac(rng, wide_out ? 17 : 2, wide_out ? 40 : 16,
                                            c.acc.frac_bits() - uniform(rng, -1, 6), 0.8);
    return c;
}

// Random raws, or only the format's extremes (which reach the partial-sum bounds).
Frame random_or_extreme(std::mt19937_64& rng, const fx::Format& f, std::size_t n) {
    switch (rng() % 4) {
        case 0: return Frame(n, f.min_raw());
        case 1: {
            Frame v(n);
            for (auto& x : v) x = rng() % 2 ? f.min_raw() : f.max_raw();
            return v;
        }
        default: return arith_test::random_raws(rng, f, n);
    }
}

MvauWeights random_weights(std::mt19937_64& rng, const MvauConfig& c) {
    const auto m = random_or_extreme(rng, c.weight, (std::size_t)c.in_channels * c.out_channels);
    const auto b = arith_test::random_raws(rng, c.bias, (std::size_t)c.out_channels);
    return mvau_pack_weights(c, m, b);
}

}  // namespace

TEST_CASE("mvau engine: 800 random configurations give mvau_layer's bits and counters",
          "[kernels][mvau][engine]") {
    std::mt19937_64 rng(0xe1e1);
    int bad = 0, paths[3] = {0, 0, 0};
    MvauCounters fast_totals;
    for (int k = 0; k < 800; ++k) {
        MvauConfig c = random_config(rng, k % 4);
        const MvauWeights w = random_weights(rng, c);
        const Frame in = random_or_extreme(rng, c.input, (std::size_t)uniform(rng, 1, 5) * c.in_channels);
        for (MvauVariant v : {MvauVariant::Conv, MvauVariant::Fc}) {
            c.variant = v;
            MvauEngine e(c, w, kFloatPaths);
            MvauCounters ref_cnt, got_cnt;
            const Frame ref = mvau_layer(c, w, in, &ref_cnt);
            Frame got;
            e.run(in, got, &got_cnt);
            ++paths[(int)e.path()];
            if (e.fast_path()) {
                fast_totals.bias += got_cnt.bias;
                fast_totals.output += got_cnt.output;
            }
            if ((got != ref || !same(got_cnt, ref_cnt)) && ++bad <= 5)
                UNSCOPED_INFO("config " << k << ": " << config_str(c) << "\n  " << e.path_reason() << "\n  engine "
                                        << counters_str(got_cnt) << " | layer " << counters_str(ref_cnt)
                                        << (got != ref ? " (bits differ)" : ""));
        }
    }
    CHECK(bad == 0);
    // Every path is exercised often, and the fast path's own counters are non-trivial.
    INFO("reference " << paths[0] << ", float " << paths[1] << ", double " << paths[2]);
    CHECK(paths[(int)Path::Reference] >= 200);
    CHECK(paths[(int)Path::FloatGemm] >= 100);
    CHECK(paths[(int)Path::DoubleGemm] >= 50);
    CHECK(fast_totals.bias > 0);
    CHECK(fast_totals.output > 0);
}

TEST_CASE("mvau engine: the default 8-bit pipeline formats take the float GEMM, a rounding Mul does not",
          "[kernels][mvau][engine]") {
    std::mt19937_64 rng(256);
    for (MvauVariant v : {MvauVariant::Conv, MvauVariant::Fc}) {
        const MvauConfig c = pipeline_config(256, 256, 16, 16, v);
        // Any weights, the extremes included: the decision holds for every weight of the format.
        for (int k = 0; k < 3; ++k) {
            const auto m = k == 0 ? std::vector<std::int64_t>(256 * 256, -128)
                                  : arith_test::random_raws(rng, c.weight, 256 * 256);
            const MvauWeights w = mvau_pack_weights(c, m, arith_test::random_raws(rng, c.bias, 256));
            MvauEngine e(c, w, kFloatPaths);
            INFO(e.path_reason());
            REQUIRE(e.fast_path());
            CHECK(e.path() == Path::FloatGemm);
            CHECK_THAT(e.path_reason(), Catch::Contains("float"));
            const Frame in = k == 0 ? Frame(4 * 256, -128) : arith_test::random_raws(rng, c.input, 4 * 256);
            MvauCounters rc, gc;
            Frame got;
            e.run(in, got, &gc);
            CHECK(got == mvau_layer(c, w, in, &rc));
            CHECK(same(gc, rc));
            CHECK(gc.output > 0);  // 8-bit outputs of 256-term sums wrap
        }
        MvauConfig r = c;
        r.mul = library_format(16, 4);  // 12 fractional bits < 14 of the product: rounds
        const MvauWeights w = mvau_pack_weights(r, arith_test::random_raws(rng, r.weight, 256 * 256),
                                                arith_test::random_raws(rng, r.bias, 256));
        MvauEngine e(r, w, kFloatPaths);
        CHECK_FALSE(e.fast_path());
        CHECK(e.path() == Path::Reference);
        CHECK_THAT(e.path_reason(), Catch::Contains("Mul") && Catch::Contains("round"));
        const Frame in = arith_test::random_raws(rng, r.input, 2 * 256);
        MvauCounters rc, gc;
        Frame got;
        e.run(in, got, &gc);
        CHECK(got == mvau_layer(r, w, in, &rc));
        CHECK(same(gc, rc));
        // The library's own defaults (Mul <16,4>, Acc <32,8>) round too.
        const MvauConfig lib = MvauConfig::conv(256, 256, 16, 16);
        const MvauWeights ones =
            mvau_pack_weights(lib, std::vector<std::int64_t>(256 * 256, 1), std::vector<std::int64_t>(256));
        CHECK_FALSE(MvauEngine(lib, ones).fast_path());
    }
}

TEST_CASE("mvau engine: the path changes exactly at the float and Acc bounds, bits never do",
          "[kernels][mvau][engine]") {
    // Every input and weight -128: each product is 2^14 raw units and the partial sums reach
    // C_in * 2^14, so C_in 1023 stays below 2^24 and C_in 1024 reaches it.
    for (MvauVariant v : {MvauVariant::Conv, MvauVariant::Fc}) {
        for (int cin : {1023, 1024}) {
            const MvauConfig c = pipeline_config(cin, 2, 1, 1, v);
            const MvauWeights w =
                mvau_pack_weights(c, std::vector<std::int64_t>((std::size_t)2 * cin, -128), {127, -128});
            MvauEngine e(c, w, kFloatPaths);
            INFO(e.path_reason());
            CHECK(e.path() == (cin == 1023 ? Path::FloatGemm : Path::DoubleGemm));
            const Frame in((std::size_t)3 * cin, -128);
            MvauCounters rc, gc;
            Frame got;
            e.run(in, got, &gc);
            CHECK(got == mvau_layer(c, w, in, &rc));
            CHECK(same(gc, rc));
        }
        // Acc with 14 fractional bits: 4 products of 2^14 sum to 2^16, plus a zero bias. An
        // 18-bit Acc (max 2^17-1) holds it; a 17-bit one (max 2^16-1) does not, and there
        // the reference's acc counter is non-zero.
        for (int acc_w : {18, 17}) {
            MvauConfig c = pipeline_config(4, 2, 2, 2, v);
            c.acc = library_format(acc_w, acc_w - 14);
            const MvauWeights w = mvau_pack_weights(c, std::vector<std::int64_t>(8, -128), {0, 0});
            MvauEngine e(c, w, kFloatPaths);
            INFO(e.path_reason());
            CHECK(e.fast_path() == (acc_w == 18));
            if (acc_w == 17) CHECK_THAT(e.path_reason(), Catch::Contains("Acc"));
            const Frame in(4 * 5, -128);
            MvauCounters rc, gc;
            Frame got;
            e.run(in, got, &gc);
            CHECK(got == mvau_layer(c, w, in, &rc));
            CHECK(same(gc, rc));
            CHECK((rc.acc > 0) == (acc_w == 17));
        }
        // SAT_SYM leaves Mul's most negative raw out of range: (-128) * 1 = -128 is changed to
        // -127 (and counted) by ap_fixed<8,1,..,AP_SAT_SYM>, not by AP_SAT.
        for (fx::Overflow ov : {fx::Overflow::SAT_SYM, fx::Overflow::SAT}) {
            MvauConfig s = pipeline_config(2, 2, 1, 1, v);
            s.weight = fx::Format::make(1, 1, false);  // ap_ufixed<1,1>: raws 0 and 1
            s.mul = fx::Format::make(8, 1, true, fx::Quant::RND_ZERO, ov);
            const MvauWeights sw = mvau_pack_weights(s, {1, 1, 0, 1}, {3, -3});
            MvauEngine se(s, sw, kFloatPaths);
            INFO(se.path_reason());
            CHECK(se.fast_path() == (ov == fx::Overflow::SAT));
            const Frame in = {-128, -128, 127, -5, -128, 0};
            MvauCounters rc, gc;
            Frame got;
            se.run(in, got, &gc);
            CHECK(got == mvau_layer(s, sw, in, &rc));
            CHECK(same(gc, rc));
            CHECK((rc.mul > 0) == (ov == fx::Overflow::SAT_SYM));
        }
        // A product that needs Mul's 17th bit: (-128) * (-128) = 2^14 overflows ap_fixed<15,1>.
        MvauConfig c = pipeline_config(4, 2, 1, 1, v);
        c.mul = library_format(15, 1);
        MvauWeights w = mvau_pack_weights(c, {-128, 3, 5, 7, 1, 2, 3, 4}, {0, 0});
        CHECK_FALSE(MvauEngine(c, w).fast_path());
        // ... but with the actual weights in (-128, 128) every product fits: fast path.
        w = mvau_pack_weights(c, {-127, 3, 5, 7, 1, 2, 3, 127}, {0, 0});
        MvauEngine e(c, w, kFloatPaths);
        CHECK(e.fast_path());
        const Frame in = {-128, 127, -128, 127, -1, -128, 0, 127};
        MvauCounters rc, gc;
        Frame got;
        e.run(in, got, &gc);
        CHECK(got == mvau_layer(c, w, in, &rc));
        CHECK(same(gc, rc));
    }
}

TEST_CASE("mvau engine: every output mode and shift on the fast path, all input raws",
          "[kernels][mvau][engine]") {
    // One input channel, weights +1 and -1 (integers): the accumulators sweep every product
    // of the input format plus a bias, and Q_Out drops from -2 to 12 fractional bits in every
    // quantization and overflow mode (ties included: the low bits take every value), into
    // narrow and wide, signed and unsigned outputs.
    std::mt19937_64 rng(4242);
    Frame in(256);
    for (int r = 0; r < 256; ++r) in[(std::size_t)r] = r - 128;
    int checked = 0, bad = 0;
    for (fx::Quant q : fx::kAllQuant)
        for (fx::Overflow ov : fx::kAllOverflow)
            for (bool is_signed : {true, false})
                for (int drop = -2; drop <= 12; ++drop) {
                    if (!is_signed && ov == fx::Overflow::WRAP_SM) continue;
                    for (MvauVariant v : {MvauVariant::Conv, MvauVariant::Fc}) {
                        MvauConfig c = pipeline_config(1, 2, 1, 1, v);
                        c.weight = fx::Format::make(2, 2, true);
                        c.mul = library_format(16, 9);  // 7 fractional bits: the exact product
                        // Acc and Out of up to 32 bits take 32-bit arithmetic, wider ones 64-bit.
                        const int acc_frac = 7 + uniform(rng, 0, 3);
                        const int acc_w = rng() % 2 ? 32 : uniform(rng, 33, 64);
                        c.acc = library_format(acc_w, acc_w - acc_frac);
                        const int out_w = rng() % 4 ? uniform(rng, 3, 12) : uniform(rng, 28, is_signed ? 64 : 63);
                        c.output = fx::Format::make(out_w, out_w - (acc_frac - drop), is_signed, q, ov);
                        const MvauWeights w =
                            mvau_pack_weights(c, {1, -1}, arith_test::random_raws(rng, c.bias, 2));
                        MvauEngine e(c, w, kFloatPaths);
                        REQUIRE(e.fast_path());
                        MvauCounters rc, gc;
                        Frame got;
                        e.run(in, got, &gc);
                        const Frame want = mvau_layer(c, w, in, &rc);
                        ++checked;
                        if ((got != want || !same(gc, rc)) && ++bad <= 5)
                            UNSCOPED_INFO(config_str(c) << ": engine " << counters_str(gc) << " | layer "
                                                        << counters_str(rc));
                    }
                }
    CHECK(checked > 1500);
    CHECK(bad == 0);
}

TEST_CASE("mvau engine: unsigned formats and a full 32-bit unsigned Acc", "[kernels][mvau][engine]") {
    // Sums up to 65535 * 255 * 160 > 2^31 in ap_ufixed<32,32>: the double GEMM, and the
    // accumulators do not fit a signed 32-bit integer.
    std::mt19937_64 rng(32);
    for (MvauVariant v : {MvauVariant::Conv, MvauVariant::Fc}) {
        MvauConfig c = pipeline_config(160, 4, 2, 8, v);
        c.input = fx::Format::make(16, 16, false);
        c.weight = fx::Format::make(8, 8, false);
        c.bias = fx::Format::make(8, 8, false);
        c.mul = fx::Format::make(24, 24, false);
        c.acc = fx::Format::make(32, 32, false);
        for (fx::Quant q : fx::kAllQuant) {
            for (int out_frac : {0, -22, -24}) {
                c.output = fx::Format::make(10, 10 - out_frac, false, q, rng() % 2 ? fx::Overflow::WRAP : fx::Overflow::SAT);
                std::vector<std::int64_t> m = arith_test::random_raws(rng, c.weight, 160 * 4);
                std::fill(m.begin(), m.begin() + 160, 255);
                const MvauWeights w = mvau_pack_weights(c, m, arith_test::random_raws(rng, c.bias, 4));
                MvauEngine e(c, w, kFloatPaths);
                INFO(e.path_reason());
                REQUIRE(e.path() == Path::DoubleGemm);
                Frame in = arith_test::random_raws(rng, c.input, 3 * 160);
                std::fill(in.begin(), in.begin() + 160, 65535);
                MvauCounters rc, gc;
                Frame got;
                e.run(in, got, &gc);
                CHECK(got == mvau_layer(c, w, in, &rc));
                CHECK(same(gc, rc));
            }
        }
    }
}

TEST_CASE("mvau engine: counters add across calls, split calls give one call's bits",
          "[kernels][mvau][engine]") {
    std::mt19937_64 rng(77);
    MvauConfig fast = pipeline_config(32, 16, 4, 8, MvauVariant::Conv);
    MvauConfig slow = fast;
    slow.variant = MvauVariant::Fc;
    slow.acc = library_format(20, 8);  // fewer fractional bits than Mul: the reference loop
    // Biases in ap_fixed<8,19> overflow Acc's 18 integer bits from |raw| 64 on; raw +-64 would
    // wrap to Acc's most negative raw, which leaves no room for negative sums (no fast path).
    std::vector<std::int64_t> bias(16);
    for (auto& b : bias)
        do b = uniform(rng, -127, 127);
        while (b == 64 || b == -64);
    bias[0] = 100;
    fast.bias = slow.bias = fx::Format::make(8, 19, true, fx::Quant::RND_ZERO);
    for (int which = 0; which < 2; ++which) {
        const MvauConfig& c = which == 0 ? fast : slow;
        const auto m = arith_test::random_raws(rng, c.weight, (std::size_t)c.in_channels * c.out_channels);
        const MvauWeights w = mvau_pack_weights(c, m, bias);
        MvauEngine e(c, w, kFloatPaths);
        INFO(e.path_reason());
        CHECK(e.fast_path() == (which == 0));
        const std::size_t pixels = 23;
        const Frame in = arith_test::random_raws(rng, c.input, pixels * c.in_channels);
        MvauCounters ref;
        const Frame want = mvau_layer(c, w, in, &ref);
        REQUIRE(ref.output > 0);
        REQUIRE(ref.bias > 0);

        // (c) two calls on top of non-zero counters: everything adds.
        MvauCounters cnt{1, 2, 3, 4};
        Frame out;
        e.run(in, out, &cnt);
        CHECK(out == want);
        e.run(in, out, &cnt);
        CHECK(out == want);
        CHECK(cnt.mul == 1 + 2 * ref.mul);
        CHECK(cnt.acc == 2 + 2 * ref.acc);
        CHECK(cnt.bias == 3 + 2 * ref.bias);
        CHECK(cnt.output == 4 + 2 * ref.output);

        // (d) the pixels in random chunks (1-pixel calls included), through the pointer API
        // and a reused output frame.
        for (int trial = 0; trial < 5; ++trial) {
            MvauCounters split;
            Frame all, chunk;
            std::size_t p = 0;
            while (p < pixels) {
                const std::size_t n = std::min(pixels - p, (std::size_t)(trial == 0 ? 1 : uniform(rng, 0, 9)));
                e.run(in.data() + p * c.in_channels, n, chunk, &split);
                REQUIRE(chunk.size() == n * c.out_channels);
                all.insert(all.end(), chunk.begin(), chunk.end());
                p += n;
            }
            CHECK(all == want);
            CHECK(same(split, ref));
        }
        // No counters pointer, and in == out.
        Frame inout = in;
        e.run(inout, inout);
        CHECK(inout == want);
        // Zero pixels: nothing out, nothing counted.
        MvauCounters none;
        e.run(Frame{}, out, &none);
        CHECK(out.empty());
        CHECK(same(none, MvauCounters{}));
    }
}

TEST_CASE("mvau engine: invalid configs, weights and inputs fail as in mvau_layer", "[kernels][mvau][engine]") {
    auto message = [](auto&& f) -> std::string {
        try {
            f();
        } catch (const InputError& e) {
            return e.what();
        }
        return "(no error)";
    };
    for (MvauVariant v : {MvauVariant::Conv, MvauVariant::Fc}) {
        MvauConfig c = pipeline_config(8, 6, 2, 4, v);  // NF 3
        const MvauWeights w = mvau_pack_weights(c, std::vector<std::int64_t>(48, 1), std::vector<std::int64_t>(6, 2));
        MvauEngine e(c, w, kFloatPaths);
        Frame out;
        // Size.
        const Frame short_in(13, 0);
        CHECK(message([&] { e.run(short_in, out); }) == message([&] { mvau_layer(c, w, short_in); }));
        CHECK_THAT(message([&] { e.run(short_in, out); }), Catch::Contains("13 values"));
        // A raw outside the input format in the second pixel (conv reports its replicated index).
        Frame bad(16, 0);
        bad[11] = 300;
        MvauCounters cnt;
        CHECK(message([&] { e.run(bad, out, &cnt); }) == message([&] { mvau_layer(c, w, bad); }));
        CHECK_THAT(message([&] { e.run(bad, out, &cnt); }), Catch::Contains("300"));
        CHECK(same(cnt, MvauCounters{}));
        // Config and weights.
        MvauConfig badc = c;
        badc.pe = 4;
        CHECK(message([&] { MvauEngine x(badc, w); }) == message([&] { mvau_layer(badc, w, Frame(16, 0)); }));
        MvauWeights badw = w;
        badw.weight_mem[5] = 128;
        CHECK(message([&] { MvauEngine x(c, badw); }) == message([&] { mvau_layer(c, badw, Frame(16, 0)); }));
        badw = w;
        badw.bias_mem.pop_back();
        CHECK_THROWS_AS(MvauEngine(c, badw), InputError);
    }
}

TEST_CASE("mvau engine: a saturating Acc that provably never overflows takes the fast path, same bits",
          "[kernels][mvau][engine]") {
    // The trained models' formats: RND_CONV/SAT everywhere, Acc wide enough for any sum.
    std::mt19937_64 rng(77);
    for (fx::Overflow ov : {fx::Overflow::SAT, fx::Overflow::SAT_SYM, fx::Overflow::SAT_ZERO}) {
        for (MvauVariant v : {MvauVariant::Conv, MvauVariant::Fc}) {
            MvauConfig c = pipeline_config(64, 32, 4, 8, v);
            c.input = fx::Format::make(8, 3, true, fx::Quant::RND_CONV, fx::Overflow::SAT);
            c.weight = fx::Format::make(8, 1, true, fx::Quant::RND_CONV, fx::Overflow::SAT);
            c.bias = fx::Format::make(16, 5, true, fx::Quant::RND_CONV, fx::Overflow::SAT);
            c.mul = fx::Format::make(16, 4, true, fx::Quant::RND_CONV, fx::Overflow::SAT);
            c.acc = fx::Format::make(32, 20, true, fx::Quant::RND_CONV, ov);
            c.output = fx::Format::make(8, 4, true, fx::Quant::RND_CONV, fx::Overflow::SAT);
            const MvauWeights w = mvau_pack_weights(c, arith_test::random_raws(rng, c.weight, 64 * 32),
                                                    arith_test::random_raws(rng, c.bias, 32));
            MvauEngine e(c, w, kFloatPaths);
            INFO(e.path_reason());
            CHECK(e.fast_path());
            const Frame in = arith_test::random_raws(rng, c.input, 16 * 64);
            MvauCounters rc, gc;
            Frame got;
            e.run(in, got, &gc);
            CHECK(got == mvau_layer(c, w, in, &rc));
            CHECK(same(gc, rc));
            // A narrow saturating Acc that can overflow keeps the ordered loop.
            MvauConfig n = c;
            n.acc = fx::Format::make(16, 4, true, fx::Quant::RND_CONV, ov);
            MvauEngine ne(n, w, kFloatPaths);
            CHECK_FALSE(ne.fast_path());
            MvauCounters nrc, ngc;
            Frame ngot;
            ne.run(in, ngot, &ngc);
            CHECK(ngot == mvau_layer(n, w, in, &nrc));
            CHECK(same(ngc, nrc));
        }
    }
}
