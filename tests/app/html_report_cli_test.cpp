// `run --html` and `estimate --html` end to end, and the JSON they are drawn from: every
// stage's frame spans and every FIFO's occupancy over time, checked against the run's own
// busy/stall accounting and maxima (independent figures of the same simulation).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "support/html_run.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using testsupport::run_cli;
using testsupport::ScratchDir;
using testsupport::slurp;
using Catch::Matchers::Contains;

namespace {

// Self-contained: nothing a browser would fetch or run.
void check_self_contained(const std::string& html) {
    CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
    CHECK(html.find("</html>") != std::string::npos);
    CHECK(testsupport::occurrences(html, "<script") == 0);
    CHECK(testsupport::occurrences(html, " src=") == 0);
    CHECK(testsupport::occurrences(html, "<link") == 0);
    CHECK(testsupport::occurrences(html, "url(http") == 0);
    // The only URL is the SVG namespace name, which nothing loads.
    CHECK(testsupport::occurrences(html, "http") == testsupport::occurrences(html, "xmlns=\"http://www.w3.org/2000/svg\""));
}

}  // namespace

TEST_CASE("run --html: one node a stage, one edge a FIFO, the bottleneck, frames over time, accuracy", "[app][html]") {
    ScratchDir dir("html-run");
    // Without the min-depth search (119 more SystemC runs, 9 of this test's 10 s; 200 s under
    // the sanitizers): the browser test draws the page of the full default run.
    const auto run = testsupport::default_run_with_html(dir, "--no-fifo-search");
    const auto& j = run.report;
    const std::string& page = run.page;
    check_self_contained(page);

    const auto& stages = j["stages"];
    const auto& fifos = j["fifos"];
    REQUIRE(stages.size() > 50);
    CHECK(testsupport::occurrences(page, "<g class=\"stage-node") == stages.size());
    CHECK(testsupport::occurrences(page, "<g class=\"fifo-edge\"") == fifos.size());
    CHECK(testsupport::occurrences(page, "<g class=\"io-node\"") == 2);
    CHECK(testsupport::occurrences(page, "class=\"stage-node bottleneck\"") == 1);
    const std::string bottleneck = j["throughput"]["bottleneck"];
    CHECK_THAT(page, Contains("class=\"stage-node bottleneck\" data-stage=\"" + bottleneck + "\""));
    for (const auto& f : fifos) {  // each by its name, '>' escaped
        std::string name = f["name"];
        for (std::size_t p; (p = name.find('>')) != std::string::npos;) name.replace(p, 1, "&gt;");
        CHECK_THAT(page, Contains("data-fifo=\"" + name + "\""));
    }
    CHECK(testsupport::occurrences(page, "class=\"gantt-bar\"") == 2 * stages.size());
    CHECK(testsupport::occurrences(page, "class=\"occupancy-chart\"") == 6);
    // A data set ran (the bundled procedural40): the classes by name and the confusion matrix.
    const auto& classes = j["accuracy"]["per_class"];
    REQUIRE(classes.size() == 40);
    CHECK_THAT(page, Contains("id=\"confusion\""));
    CHECK_THAT(page, Contains("<td>" + classes[0]["name"].get<std::string>() + "</td>"));
    CHECK(j["accuracy"]["confusion"].size() == 40);
    CHECK_THAT(page, Contains("id=\"resources\""));

    // The spans: in frame order, and busy + stalls are exactly the cycles inside them (a stage
    // waits idle only for a frame's first token, outside its span).
    std::uint64_t end = 0;
    for (const auto& s : stages) {
        INFO(s["name"]);
        REQUIRE(s["frames"].size() == 2);
        std::uint64_t inside = 0, prev_end = 0;
        for (const auto& f : s["frames"]) {
            const auto a = f["start"].get<std::uint64_t>(), b = f["end"].get<std::uint64_t>();
            CHECK(a >= prev_end);
            CHECK(b >= a);
            inside += b - a;
            prev_end = b;
        }
        end = std::max(end, prev_end);
        CHECK(inside == s["busy_cycles"].get<std::uint64_t>() + s["stall_in_cycles"].get<std::uint64_t>() +
                            s["stall_out_cycles"].get<std::uint64_t>());
    }
    CHECK(end <= j["frames"][1]["last_out_cycle"].get<std::uint64_t>());
    // The occupancy over time peaks at the FIFO's max_occupancy, and covers the run.
    for (const auto& f : fifos) {
        INFO(f["name"]);
        const auto& bins = f["occupancy"]["max_words"];
        REQUIRE(!bins.empty());
        CHECK(bins.size() <= 128);
        std::uint64_t most = 0;
        for (const auto& b : bins) most = std::max(most, b.get<std::uint64_t>());
        CHECK(most == f["max_occupancy"].get<std::uint64_t>());
        CHECK(f["occupancy"]["bin_cycles"].get<std::uint64_t>() * bins.size() >= end);
        CHECK(f.contains("producer"));
        CHECK(f.contains("consumer"));
    }
}

TEST_CASE("estimate --html: the graph from the latency models, each stage's output window", "[app][html]") {
    ScratchDir dir("html-estimate");
    const std::string report = dir.file("e.json"), html = dir.file("e.html");
    const auto r = run_cli(std::string("estimate --hw ") + HLS4PC_SOURCE_DIR + "/hw_config/paper_zc706.yaml --report " + report + " --html " + html);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(slurp(report));
    const std::string page = slurp(html);
    check_self_contained(page);
    CHECK(testsupport::occurrences(page, "<g class=\"stage-node") == j["stages"].size());
    CHECK(testsupport::occurrences(page, "<g class=\"fifo-edge\"") == j["fifos"].size());
    CHECK(j["fifos"].size() >= j["stages"].size());
    CHECK(testsupport::occurrences(page, "class=\"gantt-bar\"") == j["stages"].size());
    CHECK(testsupport::occurrences(page, "class=\"stage-node bottleneck\"") == 1);
    CHECK_THAT(page, Contains("(estimate)"));
    CHECK_THAT(page, Contains("the paper's figures"));  // the preset's published figures, beside
    CHECK_THAT(page, Contains("OVER"));                  // the paper preset does not fit the ZC706
    CHECK_THAT(page, !Contains("id=\"accuracy\""));
}

TEST_CASE("run --html: refused before the run when it cannot be written or drawn", "[app][html]") {
    ScratchDir dir("html-bad");
    auto r = run_cli("run --float --html " + dir.file("x.html"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--html") && Contains("--float"));
    r = run_cli("estimate --html " + dir.file("no/such/dir/x.html"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--html"));
    CHECK(!std::filesystem::exists(dir.file("x.html")));
}
