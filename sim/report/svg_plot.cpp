#include "report/svg_plot.hpp"

#include "report/html_markup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace hls4pc::report {

namespace {
using html::escape;
std::string esc(const std::string& s) { return escape(s); }
std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}
// Round the range out to "nice" tick steps.
void nice_range(double& lo, double& hi, double& step) {
    if (hi <= lo) hi = lo + 1;
    step = nice_step(hi - lo, 5);
    lo = std::floor(lo / step) * step;
    hi = std::ceil(hi / step) * step;
}
}  // namespace

double nice_step(double span, int target) {
    if (!(span > 0)) return 1;
    const double raw = span / target;
    const double mag = std::pow(10, std::floor(std::log10(raw)));
    const double f = raw / mag;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}

std::string tick_text(double v, double step) {
    const char* unit = "";
    if (step >= 1e6) v /= 1e6, step /= 1e6, unit = "M";
    else if (step >= 1e3) v /= 1e3, step /= 1e3, unit = "k";
    int decimals = 0;  // the fewest that show every multiple of the step
    while (decimals < 6 && std::fabs(step * std::pow(10, decimals) - std::round(step * std::pow(10, decimals))) > 1e-6)
        ++decimals;
    if (std::fabs(v) < step * 1e-6) return "0";  // the origin plainly, and no "-0" from accumulated steps
    char b[48];
    std::snprintf(b, sizeof b, "%.*f%s", decimals, v, unit);
    return b;
}

namespace {
struct Box {
    double x0, y0, x1, y1;
    double overlap(const Box& o) const {
        const double w = std::min(x1, o.x1) - std::max(x0, o.x0), h = std::min(y1, o.y1) - std::max(y0, o.y0);
        return w > 0 && h > 0 ? w * h : 0;
    }
};
// A label's box at 12 px sans-serif (about 6.5 px a character), anchored at (x, y).
Box text_box(double x, double y, const std::string& t, bool end) {
    const double w = 6.5 * (double)t.size();
    return end ? Box{x - w, y - 11, x, y + 3} : Box{x, y - 11, x + w, y + 3};
}
}  // namespace

std::string svg_plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                     const std::vector<PlotSeries>& series, const std::vector<PlotLimit>& limits) {
    const double W = 640, H = 420, L = 70, R = 20, T = 40, B = 60;
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const auto& s : series)
        for (const auto& p : s.points) {
            xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
            ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
        }
    if (xmin > xmax) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
    for (const auto& l : limits) xmin = std::min(xmin, l.x), xmax = std::max(xmax, l.x);
    double xs, ys;
    nice_range(xmin, xmax, xs);
    nice_range(ymin, ymax, ys);
    auto X = [&](double x) { return L + (x - xmin) / (xmax - xmin) * (W - L - R); };
    auto Y = [&](double y) { return H - B - (y - ymin) / (ymax - ymin) * (H - T - B); };
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << esc(title) << "</text>\n";
    for (double x = xmin; x <= xmax + xs / 2; x += xs)
        o << "<line x1=\"" << X(x) << "\" y1=\"" << T << "\" x2=\"" << X(x) << "\" y2=\"" << H - B
          << "\" stroke=\"#ddd\"/><text x=\"" << X(x) << "\" y=\"" << H - B + 16 << "\" text-anchor=\"middle\">"
          << tick_text(x, xs) << "</text>\n";
    for (double y = ymin; y <= ymax + ys / 2; y += ys)
        o << "<line x1=\"" << L << "\" y1=\"" << Y(y) << "\" x2=\"" << W - R << "\" y2=\"" << Y(y)
          << "\" stroke=\"#ddd\"/><text x=\"" << L - 6 << "\" y=\"" << Y(y) + 4 << "\" text-anchor=\"end\">"
          << tick_text(y, ys) << "</text>\n";
    o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\"" << H - T - B
      << "\" fill=\"none\" stroke=\"black\"/>\n";
    o << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">" << esc(x_label)
      << "</text>\n<text transform=\"translate(18," << (T + H - B) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << esc(y_label) << "</text>\n";
    // Every text already drawn inside the chart; a point's label goes where it overlaps them least.
    std::vector<Box> placed;
    for (std::size_t i = 0; i < series.size(); ++i)
        placed.push_back(text_box(L + 10, T + 16 + 14 * (double)i, series[i].name, false));
    for (const auto& l : limits) {
        const bool end = X(l.x) > (L + W - R) / 2;  // the label on the side with room
        const double tx = X(l.x) + (end ? -4 : 4), ty = H - B - 8;
        o << "<line x1=\"" << X(l.x) << "\" y1=\"" << T << "\" x2=\"" << X(l.x) << "\" y2=\"" << H - B
          << "\" stroke=\"#c62828\" stroke-dasharray=\"6,4\"/><text x=\"" << tx << "\" y=\"" << ty
          << "\" fill=\"#c62828\" text-anchor=\"" << (end ? "end" : "start") << "\">" << esc(l.label) << "</text>\n";
        placed.push_back(text_box(tx, ty, l.label, end));
    }
    const Box inside{L, T, W - R, H - B};
    int row = 0;
    for (const auto& s : series) {
        std::vector<PlotPoint> pts = s.points;
        if (s.sort_by_x)
            std::stable_sort(pts.begin(), pts.end(), [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x; });
        if (s.line) {
            o << "<polyline fill=\"none\" stroke=\"" << s.color << "\" points=\"";
            for (const auto& p : pts) o << X(p.x) << "," << Y(p.y) << " ";
            o << "\"/>\n";
        }
        for (const auto& p : pts) {
            o << "<circle cx=\"" << X(p.x) << "\" cy=\"" << Y(p.y) << "\" r=\"" << s.radius << "\" fill=\""
              << s.color << "\">";
            if (!p.tooltip.empty()) o << "<title>" << esc(p.tooltip) << "</title>";
            o << "</circle>";
            if (!p.label.empty()) {
                static const struct {
                    double dx, dy;
                    bool end;
                } spots[] = {{6, -6, false},  {6, 15, false},  {-6, -6, true},  {-6, 15, true},
                             {6, -20, false}, {6, 29, false},  {-6, -20, true}, {-6, 29, true},
                             {6, -34, false}, {6, 43, false},  {-6, -34, true}, {-6, 43, true}};
                Box best{};
                double best_cost = 1e300, bx = 0, by = 0;
                bool best_end = false;
                for (const auto& sp : spots) {
                    const double tx = X(p.x) + sp.dx, ty = Y(p.y) + sp.dy;
                    const Box b = text_box(tx, ty, p.label, sp.end);
                    double cost = (b.x1 - b.x0) * (b.y1 - b.y0) - b.overlap(inside);  // outside the frame
                    for (const auto& q : placed) cost += b.overlap(q);
                    if (cost < best_cost) best_cost = cost, best = b, bx = tx, by = ty, best_end = sp.end;
                    if (cost == 0) break;
                }
                placed.push_back(best);
                o << "<text x=\"" << bx << "\" y=\"" << by << "\"" << (best_end ? " text-anchor=\"end\"" : "") << ">"
                  << esc(p.label) << "</text>";
            }
            o << "\n";
        }
        o << "<text x=\"" << L + 10 << "\" y=\"" << T + 16 + 14 * row++ << "\" fill=\"" << s.color << "\">"
          << esc(s.name) << "</text>\n";
    }
    o << "</svg>\n";
    return o.str();
}

std::string svg_side_by_side(const std::vector<std::string>& charts, const std::vector<std::string>& notes) {
    // Each chart is one <svg ... width="W" height="H" ...>; nest them at x offsets.
    auto attr = [](const std::string& svg, const std::string& name) {
        const auto at = svg.find(" " + name + "=\"");
        if (at == std::string::npos) return 0.0;
        return std::atof(svg.c_str() + at + name.size() + 3);
    };
    double width = 0, height = 0;
    std::ostringstream body;
    for (const auto& c : charts) {
        std::string inner = c;
        const auto open = inner.find("<svg ");
        if (open != std::string::npos) inner.insert(open + 5, "x=\"" + num(width) + "\" y=\"0\" ");
        body << inner;
        width += attr(c, "width");
        height = std::max(height, attr(c, "height"));
    }
    if (!notes.empty()) {
        body << "<rect x=\"0\" y=\"" << height << "\" width=\"" << width << "\" height=\"" << 14 * notes.size() + 16
             << "\" fill=\"white\"/>\n";
        for (std::size_t i = 0; i < notes.size(); ++i)
            body << "<text x=\"16\" y=\"" << height + 14 * (double)(i + 1) << "\" font-family=\"sans-serif\" "
                 << "font-size=\"12\">" << esc(notes[i]) << "</text>\n";
        height += 14 * (double)notes.size() + 16;
    }
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\">\n"
      << body.str() << "</svg>\n";
    return o.str();
}

}  // namespace hls4pc::report
