// `run --write-depths` end to end: the file is a hw config the loader takes as --hw (base:
// the run's config), it holds every FIFO of the run at depths between its min depth and the
// run's (reduced together: on the default config the minima at once lose throughput), and a
// run on it uses exactly those depths, completes and keeps the cycles a frame; written again
// from that run (nothing searched) it holds the same depths. Bad uses are in
// tests/bad_inputs/command_line.json.
#include <catch2/catch.hpp>

#include <yaml-cpp/yaml.h>

#include <map>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using testsupport::run_cli;
using testsupport::ScratchDir;
using testsupport::slurp;

namespace {

// fifo.depths of a config that --write-depths wrote (read with yaml-cpp, not the loader).
std::map<std::string, long long> depths_in(const std::string& path) {
    std::map<std::string, long long> d;
    for (const auto& kv : YAML::LoadFile(path)["fifo"]["depths"]) d[kv.first.as<std::string>()] = kv.second.as<long long>();
    return d;
}

// The comment lines with their wrapping undone ("\n# " -> " ").
std::string comments_of(std::string text) {
    for (std::size_t at = text.find("\n# "); at != std::string::npos; at = text.find("\n# ", at)) text.replace(at, 3, " ");
    return text;
}

}  // namespace

TEST_CASE("run --write-depths: a hw config at the sized depths, which a re-run uses as is, same cycles a frame",
          "[app][run][fifo]") {
    ScratchDir dir("write-depths");
    const std::string sized = dir.file("depths.yaml"), first = dir.file("first.json");
    // Three frames: the min-depth search keeps the cycles a frame of three-frame runs.
    auto r = run_cli("run --synthetic --frames 3 --write-depths " + sized + " --report " + first);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("FIFO depths written to " + sized));
    const auto j1 = nlohmann::json::parse(slurp(first));
    const std::string text = slurp(sized);
    CHECK_THAT(text, StartsWith("# FIFO depths sized by `hls4pc-sim run`"));
    CHECK_THAT(text, Contains("base: \"" + std::string(HLS4PC_SOURCE_DIR) + "/hw_config/zc706_pointmlp_lite.yaml\""));
    CHECK_THAT(comments_of(text), Contains("3 frames in SystemC"));
    // Between each FIFO's own minimum and the run's depth; on the default config the minima
    // together lose throughput (docs/pipeline.md), so some FIFOs sit above theirs.
    CHECK_THAT(j1["fifo_sizing"].get<std::string>(), Contains("all FIFOs at their minima at once lose throughput"));
    CHECK_THAT(comments_of(text), Contains("Depths: jointly reduced depths: FIFO by FIFO in graph order"));
    const auto d = depths_in(sized);
    REQUIRE(d.size() == j1["fifos"].size());
    std::size_t smaller = 0, above_minimum = 0;
    for (const auto& f : j1["fifos"]) {
        const std::string name = f["name"];
        INFO(name);
        REQUIRE(d.count(name) == 1);
        CHECK(d.at(name) >= f["min_depth"].get<long long>());
        CHECK(d.at(name) <= f["depth"].get<long long>());
        smaller += d.at(name) < f["depth"].get<long long>();
        above_minimum += d.at(name) > f["min_depth"].get<long long>();
    }
    CHECK(smaller > 0);
    CHECK(above_minimum > 0);

    const std::string second = dir.file("second.json"), again = dir.file("again.yaml");
    r = run_cli("run --synthetic --frames 3 --no-fifo-search --hw " + sized + " --report " + second +
                " --write-depths " + again);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j2 = nlohmann::json::parse(slurp(second));
    REQUIRE(j2["fifos"].size() == d.size());
    for (const auto& f : j2["fifos"]) {
        INFO(f["name"].get<std::string>());
        CHECK(f["depth"].get<long long>() == d.at(f["name"]));
        CHECK(f["depth_auto"] == false);
        CHECK(f["max_occupancy"].get<long long>() <= f["depth"].get<long long>());
    }
    CHECK(j2["throughput"]["cycles_per_frame"].get<double>() == j1["throughput"]["cycles_per_frame"].get<double>());
    REQUIRE(j2["frames"].size() == 3);
    for (int f = 0; f < 3; ++f) CHECK(j2["frames"][f]["scores"] == j1["frames"][f]["scores"]);  // cycles, never bits
    CHECK(depths_in(again) == d);
    CHECK_THAT(comments_of(slurp(again)), Contains("Depths: the run's depths: all configured; min depths not searched"));
}
