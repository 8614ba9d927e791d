// util/did_you_mean.hpp: which near misses get a suggestion, and which do not.
#include <catch2/catch.hpp>

#include "util/did_you_mean.hpp"

using hls4pc::did_you_mean;
using hls4pc::edit_distance;
using hls4pc::nearest_name;

TEST_CASE("edit distance counts an adjacent swap as one edit", "[util]") {
    CHECK(edit_distance("pes", "pes") == 0);
    CHECK(edit_distance("pe", "pes") == 1);
    CHECK(edit_distance("mvua", "mvau") == 1);
    CHECK(edit_distance("kitten", "sitting") == 3);
    CHECK(edit_distance("", "abc") == 3);
}

TEST_CASE("nearest_name suggests only close names", "[util]") {
    const std::vector<std::string> opts{"--frames", "--functional", "--float", "--report"};
    CHECK(nearest_name("--frame", opts) == "--frames");
    CHECK(nearest_name("--fames", opts) == "--frames");
    CHECK(nearest_name("--reprot", opts) == "--report");
    CHECK(nearest_name("--seed", opts).empty());
    CHECK(nearest_name("x", {"y"}).empty());  // one letter off a one-letter name: no evidence
    CHECK(did_you_mean("pe", {"pes", "distance", "inf"}, "knn.") == "; did you mean 'knn.pes'?");
    CHECK(did_you_mean("colour", {"pes", "distance"}).empty());
}
