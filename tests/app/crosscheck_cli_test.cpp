// `hls4pc-sim crosscheck` end to end, on small dumps made here.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/paths.hpp"
#include "support/run_cli.hpp"

using testsupport::run_cli;

namespace {
std::string write(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
    const auto p = dir / name;
    std::ofstream(p) << text;
    return p.string();
}
}  // namespace

TEST_CASE("crosscheck CLI: identical, different, different lengths, bad input", "[app][crosscheck]") {
    const auto dir = testsupport::scratch_dir("crosscheck");
    // 4 lanes of ap_fixed<8,1>: lane 0 in the low byte.
    const std::string e = write(dir, "e.hex", "00010203\n7f80ff01\n10203040\n");
    const std::string same = write(dir, "same.hex", "0x00010203\n7F80FF01\n10203040\n");
    const std::string diff = write(dir, "diff.hex", "00010203\n7f80fe01\n10203041\n");
    const std::string shorter = write(dir, "short.hex", "00010203\n7f80ff01\n");
    const std::string garbage = write(dir, "garbage.hex", "00010203\nzz\n");
    const std::string fmt = "--lanes 4 --format 'ap_fixed<8,1>'";

    auto r = run_cli("crosscheck --expected " + e + " --actual " + same + " " + fmt);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("words compared: 3") && Catch::Contains("lanes compared: 12") &&
                          Catch::Contains("mismatching lanes: 0") && Catch::Contains("IDENTICAL"));

    r = run_cli("crosscheck --expected " + e + " --actual " + diff + " " + fmt);
    CHECK(r.exit_code == 1);
    // word 1 lane 1: expected 0xff (-0.0078125) actual 0xfe (-0.015625); word 2 lane 0: 0x40 vs 0x41.
    CHECK_THAT(r.out, Catch::Contains("mismatching lanes: 2") &&
                          Catch::Contains("1, 1, 0xff (-0.0078125), 0xfe (-0.015625)") &&
                          Catch::Contains("2, 0, 0x40 (0.5), 0x41 (0.5078125)") &&
                          Catch::Contains("word and lane from 0, word w is line w + 1"));

    r = run_cli("crosscheck --json --expected " + e + " --actual " + diff + " " + fmt);
    CHECK(r.exit_code == 1);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["mismatching_lanes"] == 2);
    CHECK(j["lanes_compared"] == 12);
    CHECK(j["schema"] == "hls4pc-sim/crosscheck/1");
    CHECK(j["first_mismatches"][0]["word"] == 1);
    CHECK(j["first_mismatches"][0]["line"] == 2);  // the file's second line
    CHECK(j["first_mismatches"][0]["lane"] == 1);
    CHECK(j["first_mismatches"][0]["expected_value"] == -0.0078125);
    CHECK(j["identical"] == false);

    r = run_cli("crosscheck --expected " + e + " --actual " + shorter + " " + fmt);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.out, Catch::Contains("LENGTH MISMATCH: expected 3 words, actual 2 words"));

    r = run_cli("crosscheck --expected " + e + " --actual " + garbage + " " + fmt);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("garbage.hex:2"));

    r = run_cli("crosscheck --expected " + e + " --actual " + same + " --lanes 4 --format 'ap_fixed<8>'");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("'ap_fixed<8>'"));

    r = run_cli("crosscheck --expected " + e + " --actual " + same + " --lanes 2 --format 'ap_fixed<8,1>'");
    CHECK(r.exit_code == 2);  // 32-bit words do not fit 2 lanes of 8 bits
    CHECK_THAT(r.err, Catch::Contains("e.hex:1") && Catch::Contains("expected at most 16 bits"));

    r = run_cli("crosscheck --expected " + (dir / "nope.hex").string() + " --actual " + same + " " + fmt);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("nope.hex"));

    r = run_cli("crosscheck --expected " + e + " --lanes 0 --format 'ap_fixed<8,1>'");
    CHECK(r.exit_code == 2);

    r = run_cli("no-such-command");
    CHECK(r.exit_code == 2);
    std::filesystem::remove_all(dir);
}
