// MVAU (conv and FC) against the sc_fix golden model, bit for bit and counter for counter, on
// random configurations; plus the memory layout, validation messages and the conv/FC
// difference where rounding happens in the adds.
#include <catch2/catch.hpp>

#include <random>

#include "golden/mvau_golden.hpp"
#include "kernels/mvau_fixtures.hpp"
#include "kernels/arith_random.hpp"
#include "kernels/mvau.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;
using mvau_fixtures::replicate;
using mvau_fixtures::spec_of;
using mvau_fixtures::same_counters;

namespace {

MvauConfig random_config(std::mt19937_64& rng) {
    MvauConfig c;
    c.pe = uniform(rng, 1, 5);
    c.simd = uniform(rng, 1, 6);
    c.out_channels = c.pe * uniform(rng, 1, 4);
    c.in_channels = c.simd * uniform(rng, 1, 6);
    c.input = arith_test::random_format(rng, 2, 12, 0.85);
    c.weight = arith_test::random_format(rng, 2, 12, 0.85);
    const int prod_frac = c.input.frac_bits() + c.weight.frac_bits();
    // Mul often keeps fewer fractional bits than the product (RND_* ties), Acc fewer than Mul
    // (rounding in the adds) and is often narrow (wrapping).
    c.mul = arith_test::format_with_frac(rng, 2, 24, prod_frac - uniform(rng, -1, 4), 0.9);
    c.acc = arith_test::format_with_frac(rng, 3, 32, c.mul.frac_bits() - uniform(rng, -2, 4), 0.9);
    c.bias = arith_test::format_with_frac(rng, 2, 12, c.acc.frac_bits() + uniform(rng, -3, 3), 0.9);
    c.output = arith_test::format_with_frac(rng, 2, 16, c.acc.frac_bits() - uniform(rng, -1, 6), 0.8);
    return c;
}

}  // namespace

TEST_CASE("mvau: validate names the library keys, values and layer", "[kernels][mvau]") {
    MvauConfig c = MvauConfig::conv(64, 64, 3, 1);
    CHECK_THROWS_WITH(c.validate("conv3"), Catch::Contains("layer 'conv3'") &&
                                               Catch::Contains("PECount 3 does not divide OFMChannels 64"));
    c = MvauConfig::conv(64, 64, 4, 5);
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("SIMDWidth 5 does not divide IFMChannels*KernelDim 64"));
    c = MvauConfig::fc(512, 40, 3, 8);
    CHECK_THROWS_WITH(c.validate("fc3"), Catch::Contains("fc3") && Catch::Contains("PECount 3 does not divide Neurons 40"));
    c = MvauConfig::fc(250, 40, 4, 8);
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("SIMDWidth 8 does not divide Inputs 250"));
    c = MvauConfig::fc(256, 40, 0, 8);
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("PECount 0"));
    CHECK_THROWS_AS(MvauConfig::conv(64, 64, 4, 0).validate(), InputError);
    CHECK_NOTHROW(MvauConfig::conv(64, 128, 4, 2).validate());
    CHECK(MvauConfig::conv(32, 64, 4, 2, 3).in_channels == 96);
}

TEST_CASE("mvau: weight memory layout, hand-computed 4x4, PE 2, SIMD 2", "[kernels][mvau]") {
    MvauConfig c = MvauConfig::conv(4, 4, 2, 2);
    c.weight = fx::Format::make(8, 8, true);  // integers: raws are the values
    c.bias = fx::Format::make(8, 8, true);
    std::vector<std::int64_t> m(16), b(4);
    for (int o = 0; o < 4; ++o) {
        for (int ci = 0; ci < 4; ++ci) m[o * 4 + ci] = 10 * o + ci;
        b[o] = 100 + o;
    }
    const MvauWeights w = mvau_pack_weights(c, m, b);
    // [pe][simd][nf*SF+sf]: o = nf*2+pe, c = sf*2+simd.
    CHECK(w.weight_mem == std::vector<std::int64_t>{0, 2, 20, 22, 1, 3, 21, 23, 10, 12, 30, 32, 11, 13, 31, 33});
    CHECK(w.bias_mem == std::vector<std::int64_t>{100, 102, 101, 103});
    CHECK(mvau_weight_index(c, 3, 2) == 11);  // o 3: nf 1, pe 1; c 2: sf 1, simd 0
    CHECK(mvau_bias_index(c, 3) == 3);       // pe 1, nf 1
    CHECK(mvau_weight_matrix(c, w) == m);
    CHECK(mvau_bias_vector(c, w) == b);
}

TEST_CASE("mvau: weight memory round trip on random shapes, bad raws rejected", "[kernels][mvau]") {
    std::mt19937_64 rng(11);
    for (int k = 0; k < 50; ++k) {
        MvauConfig c = random_config(rng);
        const auto m = arith_test::random_raws(rng, c.weight, (std::size_t)c.in_channels * c.out_channels);
        const auto b = arith_test::random_raws(rng, c.bias, (std::size_t)c.out_channels);
        const MvauWeights w = mvau_pack_weights(c, m, b);
        REQUIRE(mvau_weight_matrix(c, w) == m);
        REQUIRE(mvau_bias_vector(c, w) == b);
        for (int o = 0; o < c.out_channels; ++o)
            for (int ci = 0; ci < c.in_channels; ++ci)
                REQUIRE(w.weight_mem[mvau_weight_index(c, o, ci)] == m[(std::size_t)o * c.in_channels + ci]);
    }
    MvauConfig c = MvauConfig::conv(2, 2, 1, 1);
    CHECK_THROWS_WITH(mvau_pack_weights(c, {0, 0, 0, 300}, {0, 0}), Catch::Contains("[3]") && Catch::Contains("300"));
    CHECK_THROWS_AS(mvau_pack_weights(c, {0, 0, 0}, {0, 0}), InputError);
    const MvauWeights w = mvau_pack_weights(c, {1, 2, 3, 4}, {0, 0});
    CHECK_THROWS_WITH(mvau_conv(c, w, {0, 200}), Catch::Contains("mvau mac input[1]"));
    CHECK_THROWS_AS(mvau_conv(c, w, {0, 1, 2}), InputError);
}

TEST_CASE("mvau: weights quantized from floats match sc_fix", "[kernels][mvau]") {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> nd(0.0, 0.7);
    MvauConfig c = MvauConfig::conv(16, 8, 2, 4);
    std::vector<double> m(128), b(8);
    for (auto& x : m) x = nd(rng);
    for (auto& x : b) x = nd(rng);
    std::uint64_t wo = 0, bo = 0;
    const MvauWeights w = mvau_quantize_weights(c, m, b, &wo, &bo);
    golden::Target wt = golden::target(golden::fmt_of(c.weight)), bt = golden::target(golden::fmt_of(c.bias));
    std::uint64_t gwo = 0, gbo = 0;
    const auto mq = mvau_weight_matrix(c, w);
    for (std::size_t i = 0; i < m.size(); ++i) CHECK(mq[i] == golden::assign_counted(wt, sc_dt::sc_fxval(m[i]), gwo));
    const auto bq = mvau_bias_vector(c, w);
    for (std::size_t i = 0; i < b.size(); ++i) CHECK(bq[i] == golden::assign_counted(bt, sc_dt::sc_fxval(b[i]), gbo));
    CHECK(wo == gwo);
    CHECK(bo == gbo);
    CHECK(wo > 0);  // |x| >= 1 wraps in ap_fixed<8,1>: the counter is exercised
    m[7] = std::nan("");
    CHECK_THROWS_WITH(mvau_quantize_weights(c, m, b), Catch::Contains("non-finite"));
}

TEST_CASE("mvau: conv buffer re-emits each pixel once per neuron fold", "[kernels][mvau]") {
    MvauConfig c = MvauConfig::conv(4, 6, 2, 2);  // NF 3, SF 2
    const Frame in = {1, 2, 3, 4, 5, 6, 7, 8};     // 2 pixels
    CHECK(mvau_conv_buffer(c, in) ==
          Frame{1, 2, 3, 4, 1, 2, 3, 4, 1, 2, 3, 4, 5, 6, 7, 8, 5, 6, 7, 8, 5, 6, 7, 8});
    CHECK_THROWS_AS(mvau_conv_buffer(c, {1, 2, 3}), InputError);
}

TEST_CASE("mvau: default formats, conv and fc, against the sc_fix golden", "[kernels][mvau][golden]") {
    std::mt19937_64 rng(2024);
    for (MvauVariant v : {MvauVariant::Conv, MvauVariant::Fc}) {
        MvauConfig c = v == MvauVariant::Conv ? MvauConfig::conv(64, 64, 4, 2) : MvauConfig::fc(128, 32, 8, 8);
        REQUIRE(c.acc.quant == fx::Quant::RND_ZERO);
        REQUIRE(c.acc.overflow == fx::Overflow::WRAP);
        const auto m = arith_test::random_raws(rng, c.weight, (std::size_t)c.in_channels * c.out_channels);
        const auto b = arith_test::random_raws(rng, c.bias, (std::size_t)c.out_channels);
        const int pixels = v == MvauVariant::Conv ? 8 : 4;
        const Frame in = arith_test::random_raws(rng, c.input, (std::size_t)pixels * c.in_channels);
        const MvauWeights w = mvau_pack_weights(c, m, b);
        MvauCounters cnt;
        const Frame got = mvau_layer(c, w, in, &cnt);
        const golden::MvauResult g = golden::mvau(spec_of(c), m, b, replicate(in, c.in_channels, c.neuron_fold()));
        CHECK(got == g.out);
        CHECK(same_counters(cnt, g));
        CHECK(cnt.output > 0);  // 8-bit outputs of 64-term sums wrap
        // With the defaults every add is exact (mod 2^32), so both variants agree.
        MvauConfig other = c;
        other.variant = v == MvauVariant::Conv ? MvauVariant::Fc : MvauVariant::Conv;
        CHECK(mvau_mac(other, w, replicate(in, c.in_channels, c.neuron_fold())) == got);
    }
}

TEST_CASE("mvau: 1000 random configurations, conv and fc, against the sc_fix golden", "[kernels][mvau][golden]") {
    std::mt19937_64 rng(0x3a11);
    int bad = 0, conv_fc_differ = 0;
    std::uint64_t total_acc_ovf = 0, total_mul_ovf = 0, total_bias_ovf = 0;
    for (int k = 0; k < 1000; ++k) {
        MvauConfig c = random_config(rng);
        c.variant = MvauVariant::Conv;
        const auto m = arith_test::random_raws(rng, c.weight, (std::size_t)c.in_channels * c.out_channels);
        const auto b = arith_test::random_raws(rng, c.bias, (std::size_t)c.out_channels);
        const Frame in = arith_test::random_raws(rng, c.input, (std::size_t)uniform(rng, 1, 4) * c.in_channels);
        const MvauWeights w = mvau_pack_weights(c, m, b);
        const Frame rep = replicate(in, c.in_channels, c.neuron_fold());

        MvauCounters conv_cnt, mac_cnt, fc_cnt;
        const Frame conv = mvau_conv(c, w, in, &conv_cnt);
        const Frame mac = mvau_mac(c, w, rep, &mac_cnt);
        const golden::MvauResult gconv = golden::mvau(spec_of(c), m, b, rep);
        MvauConfig f = c;
        f.variant = MvauVariant::Fc;
        const Frame fc = mvau_fc(f, w, in, &fc_cnt);
        const golden::MvauResult gfc = golden::mvau(spec_of(f), m, b, rep);

        const bool ok = conv == gconv.out && mac == gconv.out && same_counters(conv_cnt, gconv) &&
                        same_counters(mac_cnt, gconv) && fc == gfc.out && same_counters(fc_cnt, gfc) &&
                        mvau_layer(f, w, in) == gfc.out && mvau_layer(c, w, in) == gconv.out;
        if (!ok && ++bad <= 3)
            UNSCOPED_INFO("config " << k << ": Cin " << c.in_channels << " Cout " << c.out_channels << " PE " << c.pe
                                    << " SIMD " << c.simd << " in " << c.input.str() << " w " << c.weight.str()
                                    << " mul " << c.mul.str() << " acc " << c.acc.str() << " bias " << c.bias.str()
                                    << " out " << c.output.str());
        conv_fc_differ += gconv.out != gfc.out;
        total_acc_ovf += gconv.acc;
        total_mul_ovf += gconv.mul;
        total_bias_ovf += gconv.bias;
    }
    CHECK(bad == 0);
    // The random formats must exercise what they are meant to: wrapping adds and products,
    // and configurations where the bias position changes the bits.
    CHECK(total_acc_ovf > 0);
    CHECK(total_mul_ovf > 0);
    CHECK(total_bias_ovf > 0);
    CHECK(conv_fc_differ > 0);
    WARN(conv_fc_differ << " of 1000 random configurations give different bits for conv and fc");
}

TEST_CASE("mvau: the MAC uses each fold's own replicated words", "[kernels][mvau][golden]") {
    std::mt19937_64 rng(99);
    for (int k = 0; k < 40; ++k) {
        MvauConfig c = random_config(rng);
        if (c.neuron_fold() < 2) c.out_channels = 2 * c.pe;
        const auto m = arith_test::random_raws(rng, c.weight, (std::size_t)c.in_channels * c.out_channels);
        const auto b = arith_test::random_raws(rng, c.bias, (std::size_t)c.out_channels);
        // Every fold's copy differs: a MAC that read the first copy only would disagree.
        const Frame rep = arith_test::random_raws(rng, c.input, (std::size_t)2 * c.neuron_fold() * c.in_channels);
        const MvauWeights w = mvau_pack_weights(c, m, b);
        MvauCounters cnt;
        const golden::MvauResult g = golden::mvau(spec_of(c), m, b, rep);
        REQUIRE(mvau_mac(c, w, rep, &cnt) == g.out);
        REQUIRE(same_counters(cnt, g));
    }
}

TEST_CASE("mvau: conv and fc differ where the adds round (RND_ZERO tie)", "[kernels][mvau]") {
    // Acc holds integers; one product of 0.5 and a bias of -1.
    MvauConfig c = MvauConfig::conv(1, 1, 1, 1);
    c.input = fx::Format::make(4, 1, true, fx::Quant::RND_ZERO);   // 0.5 = raw 4
    c.weight = fx::Format::make(4, 2, true, fx::Quant::RND_ZERO);  // 1.0 = raw 4
    c.mul = fx::Format::make(8, 4, true, fx::Quant::RND_ZERO);     // exact 0.5
    c.acc = fx::Format::make(8, 8, true, fx::Quant::RND_ZERO);     // integers
    c.bias = fx::Format::make(8, 8, true, fx::Quant::RND_ZERO);
    c.output = fx::Format::make(8, 8, true, fx::Quant::RND_ZERO);
    const MvauWeights w = mvau_pack_weights(c, {4}, {-1});
    // conv: acc = Q(0 + 0.5) = 0 (tie toward zero), then 0 + (-1) = -1.
    CHECK(mvau_conv(c, w, {4}) == Frame{-1});
    // fc: acc = -1, then Q(-1 + 0.5 = -0.5) = 0 (tie toward zero).
    c.variant = MvauVariant::Fc;
    CHECK(mvau_fc(c, w, {4}) == Frame{0});
    // The golden agrees with both.
    golden::MvauSpec s = spec_of(c);
    CHECK(golden::mvau(s, {4}, {-1}, {4}).out == std::vector<std::int64_t>{0});
    s.fc = false;
    CHECK(golden::mvau(s, {4}, {-1}, {4}).out == std::vector<std::int64_t>{-1});
}

TEST_CASE("mvau: counters list every conversion by name", "[kernels][mvau]") {
    MvauCounters c{1, 2, 3, 4};
    const OverflowCounts o = c.overflows();
    REQUIRE(o.size() == 4);
    CHECK((o[0].conversion == "mul" && o[0].count == 1));
    CHECK((o[1].conversion == "acc" && o[1].count == 2));
    CHECK((o[2].conversion == "bias" && o[2].count == 3));
    CHECK((o[3].conversion == "output" && o[3].count == 4));
}
