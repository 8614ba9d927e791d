// CLI conventions (issue 19, item 10): near misses of options, config keys and kinds get a
// "did you mean", --help shows defaults and marks required options, and errors quote a
// number as typed.
#include <catch2/catch.hpp>

#include <fstream>

#include "support/paths.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using Catch::Contains;
using testsupport::run_cli;
using testsupport::ScratchDir;

TEST_CASE("a misspelt option is named with the nearest known one", "[cli][conventions]") {
    auto r = run_cli("run --synthetic --frame 2");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("hls4pc-sim run: unknown option '--frame'; did you mean '--frames'?"));
    r = run_cli("estimate --reprot=x.json");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("unknown option '--reprot'; did you mean '--report'?"));
    // Global options count as known after the command, too.
    r = run_cli("estimate --log-levl warn");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("did you mean '--log-level'?"));
    // Nothing close: no guess, but the option and where to look.
    r = run_cli("estimate --colourful");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("unknown option '--colourful' (see 'hls4pc-sim estimate --help')"));
    CHECK_THAT(r.err, !Contains("did you mean"));
}

TEST_CASE("a misspelt config key or stage kind is named with the nearest known one", "[cli][conventions]") {
    ScratchDir dir("cli-conv-yaml");
    std::ofstream(dir.file("hw.yaml")) << "base: " << HLS4PC_SOURCE_DIR
                                       << "/hw_config/zc706_pointmlp_lite.yaml\nknn: {pe: 4}\n";
    auto r = run_cli("estimate --hw " + dir.file("hw.yaml"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(dir.file("hw.yaml") + ": field 'knn.pe': unknown field; did you mean 'knn.pes'?"));
    std::ofstream(dir.file("hw2.yaml")) << "base: " << HLS4PC_SOURCE_DIR
                                        << "/hw_config/zc706_pointmlp_lite.yaml\nlayers:\n  fc01: {pe: 1}\n";
    r = run_cli("estimate --hw " + dir.file("hw2.yaml"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("no layer of that name") && Contains("did you mean 'layers.fc1'?"));
    r = run_cli("stage mvua");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("got 'mvua'") && Contains("did you mean 'mvau'?"));
    r = run_cli("info rleu");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("got 'rleu'") && Contains("did you mean 'relu'?"));
}

TEST_CASE("a PE that does not divide names the config file and the divisors", "[cli][conventions]") {
    ScratchDir dir("cli-conv-pe");
    std::ofstream(dir.file("hw.yaml")) << "base: " << HLS4PC_SOURCE_DIR
                                       << "/hw_config/zc706_pointmlp_lite.yaml\nlayers:\n  fc3: {pe: 3}\n";
    const auto r = run_cli("estimate --hw " + dir.file("hw.yaml"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(dir.file("hw.yaml") + ": field 'layers.fc3.pe': got '3', expected a divisor of the 40 "
                                                     "output channels of layer 'fc3': 1, 2, 4, 5, 8, 10, 20, 40"));
}

TEST_CASE("errors quote a number as typed", "[cli][conventions]") {
    auto r = run_cli("fold --target-sps 0");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--target-sps: got '0', expected a positive number"));
    CHECK_THAT(r.err, !Contains("0.000000"));
    r = run_cli("fold --target-sps 100 --max-util 1.5");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--max-util: got '1.5', expected a fraction in (0, 1]"));
    r = run_cli("sweep --set embed.pe=1 --safe-fraction 0");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--safe-fraction: got '0', expected a fraction in (0, 1]"));
}

TEST_CASE("every --help shows the defaults and marks required options", "[cli][conventions]") {
    auto r = run_cli("fold --help");
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("--max-util") && Contains("0.8") && Contains("400"));
    CHECK_THAT(r.out, Contains("--target-sps") && Contains("REQUIRED"));
    r = run_cli("make-dataset --help");
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("REQUIRED"));
    r = run_cli("sweep --help");
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("A..B:xF"));
}
