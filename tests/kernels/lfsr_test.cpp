// The LFSR of spec section 5: pinned states from seed 42 (widths 16 and 32), the reset
// policies, and random widths/taps/seeds against the golden bit-vector model.
#include <catch2/catch.hpp>

#include <random>

#include "golden/sampling_reference.hpp"
#include "kernels/lfsr.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;

// Derivation of the first steps by hand (b = s[0]^s[2]^s[3]^s[5], s = s>>1 | b<<(W-1)),
// seed 42 = 0b101010:
//   step 1: bits 0,2,3,5 of 101010 are 0,0,1,1 -> b = 0; s = 10101b = 21
//   step 2: bits of 010101 are 1,1,0,0 -> b = 0; s = 1010b = 10
//   step 3: bits of 001010 are 0,0,1,0 -> b = 1; s = 101b | 1<<(W-1)
//           = 0x8005 = 32773 (W=16), 0x80000005 = 2147483653 (W=32)
//   step 4: s = ...0101 -> bits 1,1,0,0 -> b = 0; s = 0x4002 = 16386 (W=16), 0x40000002 (W=32)
// The lists below were computed with an independent one-liner:
//   /usr/bin/python3 -c "s=42;W=16;o=[]
//   for k in range(20): b=((s>>0)^(s>>2)^(s>>3)^(s>>5))&1; s=(s>>1)|(b<<(W-1)); o.append(s)
//   print(o)"
static const std::uint64_t kStates16[20] = {21,   10,   32773, 16386, 8193,  36864, 18432, 9216,  4608,  2304,
                                            1152, 576,  288,   32912, 16456, 40996, 20498, 10249, 5124,  35330};
static const std::uint64_t kStates32[20] = {21,        10,        2147483653, 1073741826, 536870913,
                                            2415919104, 1207959552, 603979776, 301989888, 150994944,
                                            75497472,  37748736,  18874368,  9437184,    4718592,
                                            2359296,   1179648,   589824,    294912,     147456};

TEST_CASE("lfsr: first 20 states from seed 42, widths 16 and 32", "[lfsr]") {
    LfsrConfig c16;
    const auto s16 = lfsr_sequence(c16, 20);
    LfsrConfig c32;
    c32.SEED_WIDTH = 32;
    const auto s32 = lfsr_sequence(c32, 20);
    for (int k = 0; k < 20; ++k) {
        INFO("step " << k + 1);
        CHECK(s16[(std::size_t)k] == kStates16[k]);
        CHECK(s32[(std::size_t)k] == kStates32[k]);
    }
}

TEST_CASE("lfsr: per-frame reset restarts, free-running continues", "[lfsr]") {
    LfsrConfig c;
    Lfsr per(c);
    c.reset = LfsrReset::FreeRunning;
    Lfsr free_run(c);
    for (int frame = 0; frame < 3; ++frame) {
        per.start_frame();
        free_run.start_frame();
        std::uint64_t a = 0, b = 0;
        for (int k = 0; k < 5; ++k) {
            a = per.step();
            b = free_run.step();
        }
        CHECK(a == kStates16[4]);
        CHECK(b == kStates16[5 * frame + 4]);
    }
    CHECK(parse_lfsr_reset("free_running") == LfsrReset::FreeRunning);
    CHECK(parse_lfsr_reset("per-frame") == LfsrReset::PerFrame);
    CHECK_THROWS_AS(parse_lfsr_reset("sometimes"), InputError);
}

TEST_CASE("lfsr: validation names the field", "[lfsr]") {
    LfsrConfig c;
    c.SEED_WIDTH = 5;  // tap 5 is outside a 5-bit state
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("tap 5"));
    c.SEED_WIDTH = 65;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("SEED_WIDTH 65"));
    c = LfsrConfig{};
    c.SEED_WIDTH = 6;
    c.seed = 64;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("seed 64"));
}

TEST_CASE("lfsr: random widths, taps and seeds match the golden model", "[lfsr]") {
    std::mt19937_64 rng(0x1f5a);
    for (int t = 0; t < 300; ++t) {
        LfsrConfig c;
        c.SEED_WIDTH = 1 + (int)(rng() % 64);
        c.taps.clear();
        const int ntaps = 1 + (int)(rng() % 4);
        for (int k = 0; k < ntaps; ++k) c.taps.push_back((int)(rng() % (std::uint64_t)c.SEED_WIDTH));
        c.seed = c.SEED_WIDTH == 64 ? rng() : rng() % (std::uint64_t(1) << c.SEED_WIDTH);
        golden::LfsrBits g(c.SEED_WIDTH, c.taps, c.seed);
        Lfsr l(c);
        for (int k = 0; k < 200; ++k) {
            const std::uint64_t a = l.step(), b = g.step();
            if (a != b) {
                FAIL("width " << c.SEED_WIDTH << " seed " << c.seed << " step " << k << ": " << a << " != " << b);
            }
        }
    }
    SUCCEED();
}
