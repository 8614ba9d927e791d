// Uniform random sampling (spec section 5) against the golden model, plus the properties
// the library relies on (a permutation prefix without repeats).
#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "golden/sampling_reference.hpp"
#include "kernels/urs.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;

TEST_CASE("urs: N=512, NPOINT=256 gives a permutation prefix without repeats", "[urs]") {
    for (int width : {16, 32}) {
        for (UrsSteps steps : {UrsSteps::Full, UrsSteps::AllButLast}) {
            UrsConfig c;
            c.lfsr.SEED_WIDTH = width;
            c.steps = steps;
            UrsKernel k(c);
            UrsCounters counters;
            const Frame idx = k.run_frame(&counters);
            REQUIRE(idx.size() == 256);
            std::set<std::int64_t> seen(idx.begin(), idx.end());
            CHECK(seen.size() == 256);
            CHECK(*seen.begin() >= 0);
            CHECK(*seen.rbegin() < 512);
            CHECK(counters.index == 0);
        }
    }
    // The whole shuffle (NPOINT = N) is a permutation of 0..N-1.
    UrsConfig c;
    c.MAX_NPOINT = 512;
    const Frame all = UrsKernel(c).run_frame();
    std::set<std::int64_t> seen(all.begin(), all.end());
    CHECK(seen.size() == 512);
}

TEST_CASE("urs: random configurations match the golden model", "[urs]") {
    std::mt19937_64 rng(0x5eed);
    for (int t = 0; t < 400; ++t) {
        UrsConfig c;
        c.MAX_N = 1 + (int)(rng() % 700);
        c.MAX_NPOINT = (int)(rng() % (std::uint64_t)(c.MAX_N + 1));
        c.INDEX_WIDTH = t % 5 == 0 ? 1 + (int)(rng() % 10) : 16;  // narrow: indices wrap
        c.lfsr.SEED_WIDTH = 6 + (int)(rng() % 59);
        c.lfsr.seed = rng() % 1000;
        c.steps = rng() & 1 ? UrsSteps::Full : UrsSteps::AllButLast;
        if (c.lfsr.SEED_WIDTH < 64) c.lfsr.seed &= (std::uint64_t(1) << c.lfsr.SEED_WIDTH) - 1;
        UrsCounters counters;
        UrsKernel k(c);
        const Frame got = k.run_frame(&counters);
        golden::LfsrBits g(c.lfsr.SEED_WIDTH, c.lfsr.taps, c.lfsr.seed);
        std::uint64_t wraps = 0;
        const auto want = golden::urs(c.MAX_N, c.MAX_NPOINT, c.INDEX_WIDTH, c.step_count(), g, &wraps);
        INFO("N " << c.MAX_N << " NPOINT " << c.MAX_NPOINT << " INDEX_WIDTH " << c.INDEX_WIDTH << " SEED_WIDTH "
                  << c.lfsr.SEED_WIDTH);
        REQUIRE(got == Frame(want.begin(), want.end()));
        REQUIRE(counters.index == wraps);
    }
}

TEST_CASE("urs: per-frame reset repeats frames, free-running continues the LFSR", "[urs]") {
    UrsConfig c;
    c.MAX_N = 100;
    c.MAX_NPOINT = 20;
    UrsKernel per(c);
    const Frame a = per.run_frame(), b = per.run_frame();
    CHECK(a == b);

    c.lfsr.reset = LfsrReset::FreeRunning;
    UrsKernel free_run(c);
    const Frame f1 = free_run.run_frame(), f2 = free_run.run_frame();
    CHECK(f1 == a);
    // Frame 2 of the free-running LFSR starts from the state after 100 steps.
    golden::LfsrBits g(16, {0, 2, 3, 5}, 42);
    for (int k = 0; k < 100; ++k) g.step();
    const auto want = golden::urs(100, 20, 16, 100, g);
    CHECK(f2 == Frame(want.begin(), want.end()));
    CHECK(f2 != f1);
}

TEST_CASE("urs: N-1-step and N-step variants differ only by the last self-swap", "[urs]") {
    UrsConfig c;
    c.MAX_NPOINT = c.MAX_N;
    const Frame full = UrsKernel(c).run_frame();
    c.steps = UrsSteps::AllButLast;
    const Frame short_ = UrsKernel(c).run_frame();
    CHECK(full == short_);  // the last step always swaps idx[N-1] with itself
}

TEST_CASE("urs: validation names the field", "[urs]") {
    UrsConfig c;
    c.MAX_NPOINT = 600;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("MAX_NPOINT 600"));
    c = UrsConfig{};
    c.INDEX_WIDTH = 0;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("INDEX_WIDTH 0"));
    c = UrsConfig{};
    c.MAX_N = 0;
    CHECK_THROWS_AS(UrsKernel(c), InputError);
}
