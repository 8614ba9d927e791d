// OccupancyProfile against the plain definition: the level of every cycle kept, and each
// bin's maximum taken over its cycles (every value a cycle saw, passing ones included).
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "systemc/occupancy_profile.hpp"

using hls4pc::systemc::OccupancyProfile;

namespace {

struct Change {
    std::uint64_t t, words;
};

std::vector<std::uint64_t> reference_bins(const std::vector<Change>& changes, std::uint64_t end, std::uint64_t bin) {
    std::vector<std::uint64_t> seen(end, 0);  // the most words held during each cycle
    std::uint64_t level = 0, c = 0;
    for (std::uint64_t t = 0; t < end; ++t) {
        seen[t] = level;
        for (; c < changes.size() && changes[c].t == t; ++c) {
            level = changes[c].words;
            seen[t] = std::max(seen[t], level);
        }
    }
    std::vector<std::uint64_t> bins((end + bin - 1) / bin, 0);
    for (std::uint64_t t = 0; t < end; ++t) bins[t / bin] = std::max(bins[t / bin], seen[t]);
    return bins;
}

}  // namespace

TEST_CASE("occupancy profile: each bin is the most words of its cycles, whatever the run's length", "[systemc][occupancy]") {
    std::mt19937_64 rng(7);
    for (std::uint64_t end : {1ull, 5ull, 128ull, 129ull, 1000ull, 40000ull}) {
        std::vector<Change> changes;
        std::uint64_t t = 0, words = 0;
        while (true) {
            t += rng() % 3 == 0 ? 0 : rng() % (end / 50 + 2);  // several changes a cycle, too
            if (t >= end) break;
            words = rng() % 2 ? words + 1 + rng() % 4 : (words > 3 ? words - 1 - rng() % 3 : 0);
            changes.push_back({t, words});
        }
        OccupancyProfile p;
        for (const auto& c : changes) p.change(c.t, c.words);
        const auto got = p.finish(end);
        INFO("end " << end << ", " << changes.size() << " changes, bin " << got.bin_cycles);
        CHECK(got.max_words.size() <= OccupancyProfile::kBins);
        CHECK(got.bin_cycles * OccupancyProfile::kBins >= end);
        // The smallest power-of-two bin that holds the run in kBins bins.
        CHECK((got.bin_cycles == 1 || (got.bin_cycles / 2) * OccupancyProfile::kBins < end));
        CHECK(got.max_words == reference_bins(changes, end, got.bin_cycles));
    }
}

TEST_CASE("occupancy profile: a level held since long ago fills the bins after it", "[systemc][occupancy]") {
    OccupancyProfile p;
    p.change(0, 9);
    p.change(3, 2);
    p.change(900, 0);
    const auto got = p.finish(1000);
    REQUIRE(got.bin_cycles == 8);
    REQUIRE(got.max_words.size() == 125);
    CHECK(got.max_words[0] == 9);
    CHECK(got.max_words[1] == 2);
    CHECK(got.max_words[112] == 2);  // cycles 896..903: 2 until cycle 900
    CHECK(got.max_words[113] == 0);
}
