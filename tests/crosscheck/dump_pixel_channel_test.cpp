// crosscheck names the pixel and channel of a mismatching lane from the manifest's
// `channels` (word w, lane l of a pixel-major stream: pixel w / (channels/lanes), channel
// (w % (channels/lanes))*lanes + l), says "layout unknown" for a manifest without them (one
// written before the field), and refuses channels that are not whole words and pixels.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/dump_edit.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using Catch::Matchers::Contains;
using testsupport::run_cli;
using testsupport::ScratchDir;
using testsupport::slurp;
namespace fs = std::filesystem;
using testsupport::flip_bit;

TEST_CASE("crosscheck: a flipped lane is named by pixel and channel, old manifests say layout unknown",
          "[crosscheck][app]") {
    ScratchDir dir("dump-pixel-channel");
    const std::string expected = dir.file("sim"), actual = dir.file("hw");
    auto r = run_cli("run --synthetic --frames 1 --functional --dump-dir " + expected);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    fs::copy(expected, actual, fs::copy_options::recursive);
    const auto manifest = nlohmann::json::parse(slurp(expected + "/manifest.json"));
    const auto& streams = manifest["streams"];

    // Every stream the run writes is pixel-major: whole words a pixel, whole pixels a frame.
    for (const auto& s : streams) {
        INFO(s["file"].get<std::string>());
        REQUIRE(s.contains("channels"));
        const int channels = s["channels"], lanes = s["lanes"];
        CHECK(channels % lanes == 0);
        CHECK(s["words"].get<long long>() % (channels / lanes) == 0);
    }
    CHECK(streams[0]["channels"] == 3);               // the points: x, y, z
    CHECK(streams[streams.size() - 1]["channels"] == 1);  // the label

    // An MVAU output of several words a pixel (PE lanes, NF words): channel nf*PE + lane.
    std::size_t pick = 0;
    for (; pick < streams.size(); ++pick) {
        const auto& s = streams[pick];
        if (s["kind"] == "mvau" && s["lanes"].get<int>() >= 2 && s["channels"].get<int>() / s["lanes"].get<int>() >= 2 &&
            s["words"].get<long long>() > 6 * (s["channels"].get<long long>() / s["lanes"].get<long long>()))
            break;
    }
    REQUIRE(pick < streams.size());
    const auto& s = streams[pick];
    const int lanes = s["lanes"], bits = s["lane_bits"], words_per_pixel = s["channels"].get<int>() / lanes;
    const std::size_t word = (std::size_t)(5 * words_per_pixel + 1);  // pixel 5, its second word
    const int lane = 1, channel = 1 * lanes + lane;
    flip_bit(actual + "/0/" + s["file"].get<std::string>(), word, lane * bits);
    const std::string where = "word " + std::to_string(word) + " lane " + std::to_string(lane) + " (pixel 5, channel " +
                              std::to_string(channel) + ")";

    r = run_cli("crosscheck --expected-dir " + expected + " --actual-dir " + actual);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.out, Contains("stream " + s["file"].get<std::string>()) && Contains(where + ": expected"));
    r = run_cli("crosscheck --json --expected-dir " + expected + " --actual-dir " + actual);
    REQUIRE(r.exit_code == 1);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["schema"] == "hls4pc-sim/crosscheck/1");
    const auto& m = j["first_difference"]["mismatch"];
    CHECK(m["word"] == word);
    CHECK(m["line"] == word + 1);
    CHECK(m["lane"] == lane);
    CHECK(m["pixel"] == 5);
    CHECK(m["channel"] == channel);
    for (const auto& e : j["streams"])
        if (e["status"] == "different") CHECK(e["first_mismatches"][0]["channel"] == channel);

    // A manifest without channels (written before the field) still reads; the place is unknown.
    const std::string old = dir.file("old");
    fs::copy(expected, old, fs::copy_options::recursive);
    auto stripped = manifest;
    for (auto& e : stripped["streams"]) e.erase("channels");
    testsupport::write_json(old + "/manifest.json", stripped);
    r = run_cli("crosscheck --expected-dir " + old + " --actual-dir " + actual);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.out, Contains("word " + std::to_string(word) + " lane " + std::to_string(lane) + " (layout unknown)"));
    r = run_cli("crosscheck --json --expected-dir " + old + " --actual-dir " + actual);
    REQUIRE(r.exit_code == 1);
    CHECK(nlohmann::json::parse(r.out)["first_difference"]["mismatch"]["pixel"].is_null());

    // Channels that are not whole words, or words that are not whole pixels: refused.
    auto bad = manifest;
    bad["streams"][pick]["channels"] = s["channels"].get<int>() + 1;
    testsupport::write_json(old + "/manifest.json", bad);
    r = run_cli("crosscheck --expected-dir " + old + " --actual-dir " + actual);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("streams[" + std::to_string(pick) + "].channels") &&
                          Contains("expected a multiple of lanes (" + std::to_string(lanes) + ")"));
    const long long pixels = s["words"].get<long long>() / words_per_pixel;
    REQUIRE(pixels % 3 != 0);
    bad["streams"][pick]["channels"] = 3 * s["channels"].get<int>();  // pixels of 3x the words: not whole
    testsupport::write_json(old + "/manifest.json", bad);
    r = run_cli("crosscheck --expected-dir " + old + " --actual-dir " + actual);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("streams[" + std::to_string(pick) + "].channels") && Contains("not whole pixels"));
}
