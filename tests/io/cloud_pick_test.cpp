// --pick: which clouds --limit N takes. Against hand-counted expectations on small label
// lists: the first N; N evenly spread; a seeded sample without repeats, the same for the
// same seed; N balanced over the classes (counts differ by at most one); bad values named.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "io/cloud_pick.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "util/error.hpp"

#include <nlohmann/json.hpp>

using namespace hls4pc;
using Catch::Matchers::Contains;

namespace {

// Sorted by class, as the real test files are: 5 clouds of class 0, 3 of class 1, 4 of class 2.
const std::vector<int> kLabels = {0, 0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2};

}  // namespace

TEST_CASE("cloud pick: first, stride, random, balanced", "[io][pick]") {
    using io::CloudPick;
    CHECK(io::pick_clouds(kLabels, 4, CloudPick::First, 0) == std::vector<std::size_t>{0, 1, 2, 3});
    // floor(i * 12 / 4) = 0, 3, 6, 9.
    CHECK(io::pick_clouds(kLabels, 4, CloudPick::Stride, 0) == std::vector<std::size_t>{0, 3, 6, 9});
    // floor(i * 12 / 5) = 0, 2, 4, 7, 9.
    CHECK(io::pick_clouds(kLabels, 5, CloudPick::Stride, 0) == std::vector<std::size_t>{0, 2, 4, 7, 9});
    // Balanced, 7: round 0 takes 0, 5, 8; round 1 takes 1, 6, 9; round 2 takes 2.
    CHECK(io::pick_clouds(kLabels, 7, CloudPick::Balanced, 0) == std::vector<std::size_t>{0, 1, 2, 5, 6, 8, 9});
    // Balanced past a class's end: 11 = all but class 0's last (class 1 runs out at round 3).
    CHECK(io::pick_clouds(kLabels, 11, CloudPick::Balanced, 0) ==
          std::vector<std::size_t>{0, 1, 2, 3, 5, 6, 7, 8, 9, 10, 11});
    const auto r1 = io::pick_clouds(kLabels, 6, CloudPick::Random, 42);
    CHECK(r1 == io::pick_clouds(kLabels, 6, CloudPick::Random, 42));
    CHECK(r1.size() == 6);
    CHECK(std::set<std::size_t>(r1.begin(), r1.end()).size() == 6);
    CHECK(std::is_sorted(r1.begin(), r1.end()));
    CHECK(r1.back() < kLabels.size());
    bool another = false;  // another seed, another sample (for some seed of a few)
    for (std::uint64_t s = 1; s < 6; ++s) another = another || io::pick_clouds(kLabels, 6, CloudPick::Random, s) != r1;
    CHECK(another);
    // No limit, or one at least the set's size: every cloud.
    for (auto p : {CloudPick::First, CloudPick::Stride, CloudPick::Random, CloudPick::Balanced}) {
        CHECK(io::pick_clouds(kLabels, 0, p, 1).size() == 12);
        CHECK(io::pick_clouds(kLabels, 99, p, 1).size() == 12);
    }
    CHECK(io::parse_cloud_pick("balanced") == CloudPick::Balanced);
    CHECK_THROWS_WITH(io::parse_cloud_pick("sideways"), Contains("--pick") && Contains("'sideways'") &&
                                                            Contains("first, stride, random or balanced"));
}

TEST_CASE("run --limit --pick balanced on the bundled data: one cloud of each of the first classes", "[app][pick]") {
    testsupport::ScratchDir dir("pick-cli");
    const std::string report = dir.file("r.json");
    auto r = testsupport::run_cli("run --functional --limit 8 --pick balanced --report " + report);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("--pick balanced of"));
    const auto j = nlohmann::json::parse(testsupport::slurp(report));
    std::map<int, int> per_class;
    for (const auto& f : j["frames"]) ++per_class[f["label"].get<int>()];
    CHECK(j["frames"].size() == 8);
    CHECK(per_class.size() == 8);
    r = testsupport::run_cli("run --functional --pick stride --report " + dir.file("r2.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--pick stride") && Contains("--limit"));
    CHECK_FALSE(std::filesystem::exists(dir.file("r2.json")));
}
