// The SVG charts: axis ticks as people read them; the Pareto plot's front over the configs
// that fit, its device limits and legend; the precision sweep's W/A order, clouds in the
// title and labels kept apart.
#include <catch2/catch.hpp>

#include <regex>

#include "report/accuracy_report.hpp"
#include "report/svg_plot.hpp"
#include "report/sweep_report.hpp"

using namespace hls4pc::report;
using Catch::Matchers::Contains;

namespace {
struct Text {
    double x, y;
    std::string s;
};
// Every <text x= y=>...</text> of an SVG.
std::vector<Text> texts(const std::string& svg) {
    std::vector<Text> v;
    const std::regex re("<text x=\"([-0-9.e]+)\" y=\"([-0-9.e]+)\"[^>]*>([^<]*)</text>");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
        v.push_back({std::stod((*it)[1]), std::stod((*it)[2]), (*it)[3]});
    return v;
}
const Text* find_text(const std::vector<Text>& v, const std::string& s) {
    for (const auto& t : v)
        if (t.s == s) return &t;
    return nullptr;
}
}  // namespace

TEST_CASE("pareto_svg: the front over the configs that fit, the device limit, a legend", "[report][svg]") {
    // Config 2 beats everything but is over the device (LUT 300k of 200k): it is drawn red
    // and apart, and the front is #0 and #1.
    std::vector<ParetoPoint> pts = {
        {0, 100, 50000, 200, 0.25, 0.2, true, "knn.pes=1"},
        {1, 180, 120000, 300, 0.6, 0.3, true, "knn.pes=4"},
        {2, 400, 300000, 400, 1.5, 0.4, false, "knn.pes=16"},
        {3, 90, 130000, 350, 0.65, 0.35, true, "knn.pes=2"},
    };
    const std::string svg = pareto_svg(pts, "t");
    CHECK_THAT(svg, Contains("Pareto front of those that fit (2)") && Contains("over the device (1)") &&
                        Contains("configs that fit (3)"));
    const auto t = texts(svg);
    CHECK(find_text(t, "#0"));
    CHECK(find_text(t, "#1"));
    CHECK_FALSE(find_text(t, "#2"));
    CHECK_FALSE(find_text(t, "#3"));
    // The device's limits, from lut / lut_util and bram18 / bram18_util.
    CHECK(find_text(t, "device: 200,000 LUT"));
    CHECK(find_text(t, "device: 1,000 BRAM18"));
    CHECK_THAT(svg, Contains("stroke-dasharray"));
    // The legend under the panels maps each labelled config to its parameters; every point
    // has a tooltip.
    CHECK(find_text(t, "#0: knn.pes=1 (100.0 samples/s, 50,000 LUT, 200 BRAM18)"));
    CHECK(find_text(t, "#1: knn.pes=4 (180.0 samples/s, 120,000 LUT, 300 BRAM18)"));
    CHECK_THAT(svg, Contains("<title>#2: knn.pes=16 (400.0 samples/s, 300,000 LUT, 400 BRAM18, over the device)</title>"));
    // No tick in exponent form.
    for (const auto& x : t) CHECK_THAT(x.s, !Contains("e+"));
    CHECK(find_text(t, "300k"));
}

TEST_CASE("pareto_points_from_csv: the parameter columns and the utilisation", "[report][svg]") {
    const std::string csv =
        "config,configs,knn.pes,layers.s1.pe,cycles_per_frame,samples_per_second,latency_cycles,bottleneck,lut,ff,"
        "bram18,lutram,dsp,lut_util,ff_util,bram18_util,lutram_util,dsp_util,fits,fits_safe,status,reason\n"
        "0,2,4,,1000,100000,2000,s1.group,5000,100,10,0,0,0.5,0.1,0.25,0,0,yes,yes,ok,\n"
        "1,2,8,2,500,200000,1000,s1.group,20000,100,10,0,0,2,0.1,0.25,0,0,no,no,ok,\n";
    const auto p = pareto_points_from_csv(csv, "s.csv");
    REQUIRE(p.size() == 2);
    CHECK(p[0].parameters == "knn.pes=4");
    CHECK(p[1].parameters == "knn.pes=8 layers.s1.pe=2");
    CHECK(p[0].lut_util == 0.5);
    CHECK(p[1].bram18_util == 0.25);
    CHECK_FALSE(p[1].fits);
}

TEST_CASE("sweep_svg: joined in W/A order, the clouds in the title, labels apart", "[report][svg]") {
    // 8/4 and 8/8 have the same model size; given out of order.
    std::vector<SweepRow> rows = {{"8/8", 8, 8, 100, 0.80, 0.7, {}},
                                  {"4/4", 4, 4, 50, 0.30, 0.2, {}},
                                  {"8/4", 8, 4, 100, 0.79, 0.7, {}},
                                  {"16/16", 16, 16, 200, 0.81, 0.7, {}}};
    const std::string svg = sweep_svg(rows, 0.82, "m: accuracy against model size", 197);
    CHECK_THAT(svg, Contains("m: accuracy against model size (197 clouds)"));
    const auto t = texts(svg);
    const Text *a = find_text(t, "8/4"), *b = find_text(t, "8/8");
    REQUIRE(a);
    REQUIRE(b);
    // 0.79 and 0.80 are a pixel apart: the labels must not overlap (12 px high, ~20 wide).
    CHECK((std::abs(a->y - b->y) >= 12 || std::abs(a->x - b->x) >= 20));
    // The line: 4/4, 8/4, 8/8, 16/16 — x 50, 100, 100, 200 and y rising then rising.
    std::smatch m;
    REQUIRE(std::regex_search(svg, m, std::regex("<polyline fill=\"none\" stroke=\"#1f77b4\" points=\"([^\"]*)\"")));
    std::vector<double> ys;
    std::istringstream in(m[1].str());
    for (std::string pt; in >> pt;) ys.push_back(std::stod(pt.substr(pt.find(',') + 1)));
    REQUIRE(ys.size() == 4);
    CHECK(ys[0] > ys[1]);  // SVG y grows downwards: 30% below 79%
    CHECK(ys[1] > ys[2]);  // 79% (8/4) before 80% (8/8)
    CHECK(ys[2] > ys[3]);
}

TEST_CASE("tick_text: thousands as k and millions as M, decimals as the step needs", "[report][svg]") {
    CHECK(tick_text(150000, 50000) == "150k");
    CHECK(tick_text(2500, 500) == "2500");  // below a 1,000 step, plain
    CHECK(tick_text(12500, 2500) == "12.5k");
    CHECK(tick_text(0.25, 0.05) == "0.25");
    CHECK(tick_text(1.2e6, 2e5) == "1200k");
    CHECK(tick_text(3e6, 1e6) == "3M");
    CHECK(tick_text(2.5e6, 5e6 / 10) == "2500k");
    CHECK(tick_text(0, 2e5) == "0");
    CHECK(tick_text(85.5, 0.5) == "85.5");
    CHECK(tick_text(40, 10) == "40");
    CHECK(tick_text(-1e-17, 0.2) == "0");
}
