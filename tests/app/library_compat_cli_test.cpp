// The library-compatibility summary of `estimate` and `run` (docs/library-compat.md): each
// inexpressible feature reported with its stage (exit 0; the refusals under --library-strict
// are tests/bad_inputs/config.json's), the JSON report's `library_compat`, and the default
// run's requant stages.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using Catch::Contains;
using testsupport::run_cli;

namespace {

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    REQUIRE(at != std::string::npos);
    return s.replace(at, from.size(), to);
}

const std::string kSrc = HLS4PC_SOURCE_DIR;

// The default hw config (paths made absolute) with `edits`, written into `dir`.
std::string hw_with(const testsupport::ScratchDir& dir, const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string t = testsupport::slurp(kSrc + "/hw_config/zc706_pointmlp_lite.yaml");
    t = replace_once(t, "model: ../models/", "model: " + kSrc + "/models/");
    t = replace_once(t, "latency_defaults: latency_defaults.yaml", "latency_defaults: " + kSrc + "/hw_config/latency_defaults.yaml");
    t = replace_once(t, "operator_latency: operator_latency.yaml", "operator_latency: " + kSrc + "/hw_config/operator_latency.yaml");
    for (const auto& [from, to] : edits) t = replace_once(t, from, to);
    const std::string path = dir.file("hw.yaml");
    std::ofstream(path) << t;
    return path;
}

std::string model_with(const testsupport::ScratchDir& dir, const std::string& from, const std::string& to) {
    const std::string path = dir.file("model.yaml");
    std::ofstream(path) << replace_once(testsupport::slurp(kSrc + "/models/pointmlp_lite.yaml"), from, to);
    return path;
}

// `estimate` succeeds and names `stage` as inexpressible with `why` in its entry: its line
// and the indented lines it wraps onto at 100 columns, joined by spaces.
void reported(const std::string& args, const std::string& stage, const std::string& why) {
    const auto r = run_cli("estimate " + args);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    auto at = r.out.find("\n  " + stage + " ");
    REQUIRE(at != std::string::npos);
    auto line_at = [&](std::size_t from) { return r.out.substr(from, r.out.find('\n', from) - from); };
    std::string entry = line_at(at + 1);
    for (at = r.out.find('\n', at + 1) + 1; at < r.out.size() && r.out.compare(at, 4, "    ") == 0;
         at = r.out.find('\n', at) + 1) {
        const std::string next = line_at(at);
        CHECK(next.size() <= 100);
        entry += " " + next.substr(next.find_first_not_of(' '));
    }
    CHECK(entry.rfind("  " + stage, 0) == 0);
    CHECK_THAT(entry, Contains("inexpressible") && Contains(why));
}

}  // namespace

TEST_CASE("library compatibility on the command line: each inexpressible feature is reported with its stage", "[app][compat]") {
    testsupport::ScratchDir dir("compat-cli");
    const std::string transfer = "s1.transfer:    {pe: 4, simd: 8}";
    reported("--hw " + hw_with(dir, {{"library: requant", "library: any"},
                                     {transfer, "s1.transfer:    {pe: 4, simd: 8, formats: {output: \"ap_fixed<8,3,AP_RND_CONV,AP_SAT>\"}}"}}),
             "s1.transfer", "output format ap_fixed<8,3,AP_RND_CONV,AP_SAT>: quantization AP_RND_CONV");
    reported("--hw " + hw_with(dir, {{"activation: ap_fixed<8,3,AP_RND_ZERO,AP_WRAP>", "activation: ap_fixed<8,-1,AP_RND_ZERO,AP_WRAP>"}}),
             "embed", "negative integer bits");
    reported("--hw " + hw_with(dir, {{"weight: ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>", "weight: ap_ufixed<8,1,AP_RND_ZERO,AP_WRAP>"}}),
             "embed", "unsigned");
    reported("--model " + model_with(dir, "knn_sort: selection", "knn_sort: insertion"), "s1.group", "insertion-sort kNN");
    reported("--model " +
                 model_with(dir, "{name: s1, groups: 256, neighbours: 16,", "{name: s1, groups: 256, neighbours: 12,"),
             "s1.pool", "window 12: not a power of two");
    reported("--hw " + hw_with(dir, {{"seed: 42}", "seed: 7}"}}), "s1.group", "LFSR seed 7");
}

TEST_CASE("library compatibility on the command line: the default estimate is all library or glue, and in the JSON", "[app][compat]") {
    testsupport::ScratchDir dir("compat-json");
    const auto r = run_cli("estimate --report " + dir.file("e.json"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("library compatibility (library: requant, docs/library-compat.md):") &&
                          Contains(" 0 inexpressible\n  glue: "));
    const auto j = nlohmann::json::parse(testsupport::slurp(dir.file("e.json")));
    const auto& c = j["library_compat"];
    CHECK(c["mode"] == "requant");
    CHECK(c["ap_int_max_w"] == 1024);
    CHECK(c["counts"]["inexpressible"] == 0);
    CHECK(c["stages"].size() == j["stages"].size());
    CHECK(c["stages"][0]["stage"] == "points.split");
    CHECK(c["stages"][0]["level"] == "glue");
    CHECK(c["stages"][0]["reasons"][0]["what"].get<std::string>().find("no library kernel") != std::string::npos);
}

TEST_CASE("library compatibility on the command line: `run` with the bundled weights has a requant stage after every MVAU", "[app][compat]") {
    testsupport::ScratchDir dir("compat-run");
    const auto r = run_cli("run --functional --no-float --limit 2 --report " + dir.file("r.json"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains(" 0 inexpressible\n  glue: ") && Contains("28 requant"));
    const auto j = nlohmann::json::parse(testsupport::slurp(dir.file("r.json")));
    std::size_t requant = 0;
    for (const auto& s : j["library_compat"]["stages"]) requant += s["kind"] == "requant";
    CHECK(requant == 28);
    CHECK(j["library_compat"]["counts"]["inexpressible"] == 0);
}
