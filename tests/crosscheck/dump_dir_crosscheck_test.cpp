// `run --dump-dir` and `crosscheck --expected-dir/--actual-dir` end to end: a dump against
// itself is clean; one flipped bit in one lane of a middle stream is reported at exactly
// that stage, word and lane, and as the earliest difference in dataflow order even when a
// later stage of an earlier frame differs too; missing streams are listed, not fatal.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/dump_edit.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using testsupport::run_cli;
using testsupport::flip_bit;
using testsupport::lines_of;
using testsupport::ScratchDir;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

nlohmann::json crosscheck_json(const std::string& e, const std::string& a, int expect_exit,
                               const std::string& extra = "") {
    const auto r = run_cli("crosscheck --json --expected-dir " + e + " --actual-dir " + a + extra);
    INFO(r.err);
    REQUIRE(r.exit_code == expect_exit);
    return nlohmann::json::parse(r.out);
}

struct Dump {
    ScratchDir dir{"dump-dir"};
    std::string expected = dir.file("sim"), actual = dir.file("hw");
    nlohmann::json manifest;
    Dump() {
        const auto r = run_cli("run --synthetic --frames 2 --functional --dump-dir " + expected);
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        manifest = nlohmann::json::parse(testsupport::slurp(expected + "/manifest.json"));
        fs::copy(expected, actual, fs::copy_options::recursive);
    }
};

}  // namespace

TEST_CASE("dump directories: self clean, a flipped bit found at its stage, word and lane", "[crosscheck][app]") {
    Dump d;
    const auto& streams = d.manifest["streams"];
    REQUIRE(d.manifest["frames"] == 2);
    REQUIRE(streams.size() > 90);

    auto j = crosscheck_json(d.expected, d.actual, 0);
    CHECK(j["identical"] == true);
    CHECK(j["first_difference"].is_null());
    CHECK(j["streams_identical"] == 2 * streams.size());
    CHECK(j["streams_missing"] == 0);

    // A middle stream with several lanes; its last lane's lowest bit in the middle word of frame 1.
    std::size_t mid = streams.size() / 2;
    while (streams[mid]["lanes"].get<int>() < 2) ++mid;
    const auto& s = streams[mid];
    const int lanes = s["lanes"], bits = s["lane_bits"];
    const std::size_t word = s["words"].get<std::size_t>() / 2;
    flip_bit(d.actual + "/1/" + s["file"].get<std::string>(), word, (lanes - 1) * bits);
    // And a later stream of frame 0: an earlier frame, a later stage.
    const auto& later = streams[mid + 5];
    flip_bit(d.actual + "/0/" + later["file"].get<std::string>(), 0, 0);

    j = crosscheck_json(d.expected, d.actual, 1);
    CHECK(j["identical"] == false);
    CHECK(j["streams_different"] == 2);
    const auto& f = j["first_difference"];
    CHECK(f["stage"] == s["stage"]);
    CHECK(f["stream"] == s["file"]);
    CHECK(f["frame"] == 1);
    CHECK(f["mismatch"]["word"] == word);
    CHECK(f["mismatch"]["lane"] == lanes - 1);
    CHECK(f["inputs"] == "identical");
    std::size_t mismatching = 0;
    for (const auto& e : j["streams"]) mismatching += e["mismatching_lanes"].get<std::size_t>();
    CHECK(mismatching == 2);

    const auto r = run_cli("crosscheck --expected-dir " + d.expected + " --actual-dir " + d.actual);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.out, Contains("FIRST DIFFERENCE") && Contains("stage " + s["stage"].get<std::string>()) &&
                          Contains("word " + std::to_string(word) + " lane " + std::to_string(lanes - 1)) &&
                          Contains("look inside " + s["stage"].get<std::string>()));
    // One line a stream and frame.
    std::size_t lines = 0;
    std::istringstream in(r.out);
    for (std::string l; std::getline(in, l);) lines += l.find(".hex") != std::string::npos;
    CHECK(lines == 2 * streams.size() + 1);  // + the first-difference header line
}

TEST_CASE("dump directories: missing streams listed, bad directories and manifests refused", "[crosscheck][app]") {
    Dump d;
    const std::string gone = d.manifest["streams"][7]["file"];
    fs::remove(d.actual + "/0/" + gone);
    auto j = crosscheck_json(d.expected, d.actual, 0);
    CHECK(j["streams_missing"] == 1);
    CHECK(j["missing"][0] == "0/" + gone);
    crosscheck_json(d.expected, d.actual, 1, " --require-all");

    // An extra file on the actual side is named, and ignored.
    std::ofstream(d.actual + "/0/999_debug_out0.hex") << "00\n";
    j = crosscheck_json(d.expected, d.actual, 0);
    CHECK(j["unexpected_files"][0] == "0/999_debug_out0.hex");

    // A malformed word names the file and line.
    const std::string bad = d.actual + "/1/" + d.manifest["streams"][3]["file"].get<std::string>();
    std::ofstream(bad, std::ios::app) << "xyz\n";
    auto r = run_cli("crosscheck --expected-dir " + d.expected + " --actual-dir " + d.actual);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(d.manifest["streams"][3]["file"].get<std::string>()));

    const std::string empty = d.dir.file("empty");
    fs::create_directories(empty);
    r = run_cli("crosscheck --expected-dir " + d.expected + " --actual-dir " + empty);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("none of the") && Contains("000_input_out0.hex"));

    r = run_cli("crosscheck --expected-dir " + empty + " --actual-dir " + d.actual);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(empty + "/manifest.json"));

    auto m = d.manifest;
    m["streams"][3]["lanes"] = 0;
    testsupport::write_json(d.actual + "/manifest.json", m);
    r = run_cli("crosscheck --expected-dir " + d.actual + " --actual-dir " + d.expected);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("streams[3].lanes") && Contains("got 0"));

    r = run_cli("crosscheck --expected-dir " + d.expected);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--actual-dir"));
    r = run_cli("crosscheck --expected-dir " + d.expected + " --actual-dir " + d.actual + " --lanes 2");
    CHECK(r.exit_code == 2);
}

TEST_CASE("run --dump-dir writes whole directories only, and never over a foreign one", "[crosscheck][app]") {
    ScratchDir dir("dump-dir-out");
    const std::string foreign = dir.file("mine");
    fs::create_directories(foreign);
    std::ofstream(foreign + "/notes.txt") << "keep\n";
    auto r = run_cli("run --synthetic --frames 1 --functional --dump-dir " + foreign);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(foreign) && Contains("not empty"));
    CHECK(testsupport::slurp(foreign + "/notes.txt") == "keep\n");

    // Over an earlier dump: replaced whole (frame 1 of the earlier one is gone).
    const std::string out = dir.file("dump");
    REQUIRE(run_cli("run --synthetic --frames 2 --functional --dump-dir " + out).exit_code == 0);
    REQUIRE(fs::exists(out + "/1"));
    REQUIRE(run_cli("run --synthetic --frames 1 --functional --dump-dir " + out).exit_code == 0);
    CHECK_FALSE(fs::exists(out + "/1"));
    CHECK(nlohmann::json::parse(testsupport::slurp(out + "/manifest.json"))["frames"] == 1);

    // A run that fails after the directory was staged leaves nothing.
    const std::string failed = dir.file("failed");
    r = run_cli("run --synthetic --frames 1 --dump-dir " + failed + " --max-cycles 1000");
    CHECK(r.exit_code == 2);
    CHECK_FALSE(fs::exists(failed));
    for (const auto& e : fs::directory_iterator(dir.path))
        CHECK(e.path().filename().string().find(".partial.") == std::string::npos);
}
