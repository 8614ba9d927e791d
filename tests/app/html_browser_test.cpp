// The HTML report in a real browser: Debian's chromium, headless, loads the default run's
// page, and its DOM (as the browser parsed it, not as we wrote it) has one node a stage and
// one edge a FIFO, its log no console error, and its screenshot is a full page. Skips with a
// message where chromium is not installed (.ci/install-deps.sh installs it).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "support/html_run.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using testsupport::ScratchDir;
using testsupport::shell_word;
using testsupport::slurp;

namespace {

std::string chromium() {
    for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
        if (std::filesystem::exists(p)) return p;
    return "";
}

// Headless chromium on `page` with `mode` (--dump-dom or --screenshot=F); stdout to `out`,
// its log to `log`. Returns the exit status.
int browse(const std::string& exe, const ScratchDir& dir, const std::string& mode, const std::string& page,
           const std::string& out, const std::string& log) {
    const std::string cmd = "timeout 180 " + exe +
                            " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run "
                            "--enable-logging=stderr --v=0 --window-size=1500,2400 --user-data-dir=" +
                            shell_word(dir.file("profile")) + " " + mode + " " + shell_word("file://" + page) + " >" +
                            shell_word(out) + " 2>" + shell_word(log) + " </dev/null";
    return std::system(cmd.c_str());
}

}  // namespace

TEST_CASE("the default run's HTML report in headless chromium: renders, a node a stage, an edge a FIFO, no console error",
          "[app][html][browser]") {
    const std::string exe = chromium();
    if (exe.empty()) {
        WARN("chromium is not installed: the HTML report was not checked in a browser (apt-get install chromium)");
        return;
    }
    ScratchDir dir("html-browser");
    const auto run = testsupport::default_run_with_html(dir);
    const auto& j = run.report;
    const std::string& html = run.html_path;

    const std::string dom = dir.file("dom.html"), dom_log = dir.file("dom.log");
    const int status = browse(exe, dir, "--dump-dom", html, dom, dom_log);
    const std::string parsed = slurp(dom), log = slurp(dom_log);
    INFO("chromium log:\n" << log);
    REQUIRE(status == 0);
    CHECK(testsupport::occurrences(parsed, "class=\"stage-node") == j["stages"].size());
    CHECK(testsupport::occurrences(parsed, "class=\"fifo-edge\"") == j["fifos"].size());
    CHECK(testsupport::occurrences(parsed, "class=\"stage-node bottleneck\"") == 1);
    CHECK(testsupport::occurrences(parsed, "<svg") >= 4);  // dataflow, timeline, FIFOs, confusion
    // The full default run searched each FIFO's smallest depth: every edge's tooltip gives it.
    CHECK(testsupport::occurrences(parsed, "; smallest depth of the same throughput ") == j["fifos"].size());
    // The browser's console messages are logged as CONSOLE(...) / "Uncaught ..." lines.
    CHECK(!std::regex_search(log, std::regex("CONSOLE|Uncaught|SyntaxError|ERROR:.*(html|svg)", std::regex::icase)));

    const std::string png = dir.file("shot.png"), shot_log = dir.file("shot.log");
    REQUIRE(browse(exe, dir, "--screenshot=" + shell_word(png), html, dir.file("shot.out"), shot_log) == 0);
    const std::string image = slurp(png);
    INFO("chromium log:\n" << slurp(shot_log));
    REQUIRE(image.size() > 24);
    CHECK(image.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0);
    auto be32 = [&](std::size_t at) {
        return (std::uint32_t)(unsigned char)image[at] << 24 | (std::uint32_t)(unsigned char)image[at + 1] << 16 |
               (std::uint32_t)(unsigned char)image[at + 2] << 8 | (std::uint32_t)(unsigned char)image[at + 3];
    };
    CHECK(be32(16) == 1500);  // IHDR width and height: the window
    CHECK(be32(20) == 2400);
    // A blank page of that size compresses to a few KiB; the graph, charts and text do not.
    CHECK(image.size() > 60 * 1024);
    WARN("chromium rendered " << html << ": " << image.size() << " bytes of PNG, DOM "
                              << testsupport::occurrences(parsed, "class=\"stage-node") << " stage nodes, "
                              << testsupport::occurrences(parsed, "class=\"fifo-edge\"") << " FIFO edges");
}
