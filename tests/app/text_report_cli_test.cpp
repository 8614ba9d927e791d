// The text reports as a user sees them on a 100-column terminal (issue 19): `run` on the
// bundled defaults and `estimate` on the paper preset — every line fits, the frames table
// names classes and lists misclassified frames first, counts are whole numbers in text and
// JSON, and `estimate` sets the paper's published figures beside its own.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using testsupport::run_cli;
using testsupport::ScratchDir;
using Catch::Matchers::Contains;

namespace {
std::vector<std::string> text_lines(const std::string& s) {
    std::vector<std::string> v;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
}
// The line holding `what` (the first), "" when none does.
std::string line_with(const std::string& text, const std::string& what) {
    for (const auto& l : text_lines(text))
        if (l.find(what) != std::string::npos) return l;
    return "";
}
void check_width(const std::string& out) {
    for (const auto& l : text_lines(out)) {
        INFO(l);
        CHECK(l.size() <= 100);
    }
}
}  // namespace

TEST_CASE("run text report: 100 columns, class names, misclassified first, per class", "[app][run][text]") {
    ScratchDir dir("text-run");
    const std::string report = dir.file("r.json"), timed = dir.file("t.json");
    // --functional: the frames table is every cloud's (a SystemC run's is its simulated frames').
    auto r = run_cli("run --limit 40 --pick stride --functional --report " + report);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    check_width(r.out);
    const auto j = nlohmann::json::parse(testsupport::slurp(report));
    REQUIRE(j["frames"].size() == 40);
    // The frames table: each row "index predicted label [x]" with class names; the
    // misclassified ones (marked x) before any correct one.
    const auto ls = text_lines(r.out);
    std::size_t at = 0;
    while (at < ls.size() && ls[at].rfind("frames (", 0) != 0) ++at;
    REQUIRE(at < ls.size());
    std::size_t wrong = 0, seen = 0;
    bool correct_seen = false;
    for (std::size_t i = at + 2; i < ls.size() && ls[i].rfind("  ", 0) == 0 && ls[i].find("accuracy") == std::string::npos &&
                                 ls[i].find("...") == std::string::npos;
         ++i, ++seen) {
        std::istringstream row(ls[i]);
        std::size_t f;
        row >> f;
        REQUIRE(f < j["frames"].size());
        const auto& fr = j["frames"][f];
        const bool miss = fr["predicted"] != fr["label"];
        std::string word, mark;  // the row's last word: "x" when misclassified
        for (std::istringstream rest(ls[i]); rest >> word;) mark = word;
        CHECK(miss == (mark == "x"));
        if (miss) {
            CHECK_FALSE(correct_seen);
            ++wrong;
        } else {
            correct_seen = true;
        }
        // The label's class name, as the accuracy block names it.
        const std::string name = j["accuracy"]["per_class"][fr["label"].get<std::size_t>()]["name"];
        CHECK_THAT(ls[i], Contains(" " + name.substr(0, 10)));
    }
    CHECK(seen == 20);
    const std::size_t total_wrong = 40 - j["accuracy"]["correct"].get<std::size_t>();
    CHECK(wrong == std::min<std::size_t>(total_wrong, 20));
    CHECK_THAT(ls[at], Contains(std::to_string(total_wrong) + " misclassified"));
    CHECK_THAT(r.out, Contains("per class (fixed point, correct/total;"));
    // The SystemC run: its stage and FIFO tables fit too. Whole counts are JSON integers;
    // cycles/frame over 2 frames is one interval, whole too.
    r = run_cli("run --limit 4 --frames 2 --no-fifo-search --report " + timed);
    REQUIRE(r.exit_code == 0);
    check_width(r.out);
    CHECK_THAT(r.out, Contains("stall out") && Contains("min depth"));
    // The float reference ran beside it: the layer errors say how many first frames they cover
    // (--compare-frames 4 of the 4 clouds).
    CHECK_THAT(r.out, Contains("(fixed - float, the first 4 frames)"));
    const auto k = nlohmann::json::parse(testsupport::slurp(timed));
    CHECK(k["throughput"]["cycles_per_frame"].is_number_integer());
    CHECK(j["throughput"]["cycles_per_frame"].is_number_integer());
    CHECK(j["throughput"]["latency_cycles"].is_number_integer());
    CHECK(j["throughput"]["macs_per_frame"].is_number_integer());
    for (const auto& st : j["stages"])
        if (st.contains("macs_per_frame")) CHECK(st["macs_per_frame"].is_number_integer());
    CHECK_THAT(line_with(r.out, "cycles/frame"), !Contains(".0 ") && !Contains("e+"));
}

TEST_CASE("estimate on the paper preset: the paper's figures beside ours, OVER as ours", "[app][estimate][text]") {
    ScratchDir dir("text-estimate");
    auto r = run_cli(std::string("estimate --hw ") + HLS4PC_SOURCE_DIR + "/hw_config/paper_zc706.yaml --report " +
                     dir.file("e.json"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    check_width(r.out);
    // Published in hw_config/paper_zc706.yaml; printed beside the simulator's, never instead.
    const std::string sps = line_with(r.out, "samples/s"), gops = line_with(r.out, "GOPS");
    CHECK_THAT(sps, Contains("paper: 990"));
    CHECK_THAT(gops, Contains("paper: 648"));
    CHECK(sps.find("paper: 990") > sps.find("ideal"));
    // The LUT row: the estimate is over the device, the paper's 92,000 is not; the mark sits
    // by the estimate's use, left of the paper's column.
    const std::string lut = line_with(r.out, "  LUT ");
    REQUIRE_THAT(lut, Contains("OVER") && Contains("92,000"));
    CHECK(lut.find("OVER") < lut.find("92,000"));
    CHECK(lut.find("OVER") < lut.find("%-"));  // and before the band's use range
    const auto j = nlohmann::json::parse(testsupport::slurp(dir.file("e.json")));
    CHECK(j["resources"]["published"]["samples_per_second"] == 990);
    CHECK(j["throughput"]["macs_per_frame"].is_number_integer());
    // Without published figures, no paper column.
    r = run_cli("estimate");
    REQUIRE(r.exit_code == 0);
    check_width(r.out);
    CHECK_THAT(r.out, !Contains("paper:"));
}
