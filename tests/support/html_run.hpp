// The default run with its JSON and HTML reports, for the HTML report's tests.
#pragma once

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <string>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"

namespace testsupport {

struct HtmlRun {
    nlohmann::json report;
    std::string html_path, page;
};

// `run --frames 2 <extra>` on the bundled defaults, both reports written into `dir`.
inline HtmlRun default_run_with_html(const ScratchDir& dir, const std::string& extra = "") {
    HtmlRun h;
    const std::string report = dir.file("run.json");
    h.html_path = dir.file("run.html");
    const auto r = run_cli("run --frames 2 " + extra + " --report " + report + " --html " + h.html_path);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    h.report = nlohmann::json::parse(slurp(report));
    h.page = slurp(h.html_path);
    return h;
}

// Occurrences of `what` in `text` (not overlapping).
inline std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
    return n;
}

}  // namespace testsupport
