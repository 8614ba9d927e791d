// A small SVG scatter/line chart (no dependencies): labelled points on linear axes, for
// sweeps such as accuracy against model size.
#pragma once

#include <string>
#include <vector>

namespace hls4pc::report {

struct PlotPoint {
    double x = 0, y = 0;
    std::string label;    // drawn beside the point, moved off any label drawn before it
    std::string tooltip;  // the point's <title>: shown on hover in a browser
};

struct PlotSeries {
    std::string name;
    std::vector<PlotPoint> points;
    std::string color = "#1f77b4";
    bool line = true;     // join the points; false: a scatter
    double radius = 4;    // of each point's circle
    bool sort_by_x = true;  // join them by x; false: in the order given
};

// A dashed vertical line across the chart at x (a device limit), labelled at its top.
struct PlotLimit {
    double x = 0;
    std::string label;
};

std::string svg_plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                     const std::vector<PlotSeries>& series, const std::vector<PlotLimit>& limits = {});

// Charts made by svg_plot, side by side in one SVG (each keeps its own size), and `notes`
// (a legend) as lines of text below them.
std::string svg_side_by_side(const std::vector<std::string>& charts, const std::vector<std::string>& notes = {});

// The step of about `target` ticks over `span`: 1, 2 or 5 times a power of ten.
double nice_step(double span, int target);
// An axis tick as people read it: 150k, not 1.5e+05; as many decimals as the step needs.
std::string tick_text(double v, double step);

}  // namespace hls4pc::report
