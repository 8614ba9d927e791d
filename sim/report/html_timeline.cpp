#include "report/html_timeline.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "report/html_markup.hpp"
#include "report/svg_plot.hpp"

namespace hls4pc::report::html {

using nlohmann::json;

namespace {

// Ticks along a time axis of `width` pixels from x0, for cycles 0..end.
void time_axis(std::ostream& o, double x0, double width, double y_top, double y_axis, double end) {
    const double step = nice_step(end, 6);
    for (double t = 0; t <= end * 1.0001; t += step) {
        const double x = x0 + t / end * width;
        o << "<line x1=\"" << x << "\" y1=\"" << y_top << "\" x2=\"" << x << "\" y2=\"" << y_axis
          << "\" stroke=\"#e4e4e4\"/><text x=\"" << x << "\" y=\"" << y_axis + 13
          << "\" text-anchor=\"middle\" font-size=\"10\">" << tick_text(t, step) << "</text>";
    }
    o << "<text x=\"" << x0 + width / 2 << "\" y=\"" << y_axis + 28 << "\" text-anchor=\"middle\">cycles</text>\n";
}

double mean_of(const json& bins) {
    double sum = 0;
    for (const auto& b : bins) sum += b.get<double>();
    return bins.empty() ? 0 : sum / (double)bins.size();
}

}  // namespace

std::string gantt_svg(const json& report) {
    const json& stages = report.at("stages");
    struct Bar {
        std::size_t row, frame;
        std::uint64_t start, end;
    };
    std::vector<Bar> bars;
    bool spans = false;
    for (std::size_t i = 0; i < stages.size(); ++i) {
        const json& st = stages[i];
        if (st.contains("frames") && st["frames"].is_array()) {
            spans = true;
            for (std::size_t f = 0; f < st["frames"].size(); ++f)
                bars.push_back(Bar{i, f, count_or_zero(st["frames"][f], "start"), count_or_zero(st["frames"][f], "end")});
        } else if (st.contains("last_out_cycle")) {
            bars.push_back(Bar{i, 0, count_or_zero(st, "first_out_cycle"), count_or_zero(st, "last_out_cycle")});
        }
    }
    if (bars.empty()) return "";
    std::uint64_t end = 1;
    std::size_t frames = 1;
    for (const auto& b : bars) end = std::max(end, b.end), frames = std::max(frames, b.frame + 1);
    const double row = 10, label_w = 190, plot_w = 900, top = 30;
    const double H = top + row * (double)stages.size() + 40;
    std::ostringstream o;
    o << "<svg class=\"gantt\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << label_w + plot_w + 20 << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"9\">\n";
    o << "<text x=\"0\" y=\"14\" font-size=\"12\">"
      << (spans ? "each stage's frames, from its first read to its last write (" + std::to_string(frames) +
                      (frames == 1 ? " frame)" : " frames, colours in turn)")
                : std::string("each stage's output window for one frame, first to last output word (estimate)"))
      << "</text>\n";
    time_axis(o, label_w, plot_w, top, top + row * (double)stages.size(), (double)end);
    for (std::size_t i = 0; i < stages.size(); ++i)
        o << "<text x=\"" << label_w - 4 << "\" y=\"" << top + row * (double)i + 8 << "\" text-anchor=\"end\">"
          << escape(stages[i].value("name", "")) << "</text>";
    o << "\n";
    for (const auto& b : bars) {
        const double x = label_w + (double)b.start / (double)end * plot_w;
        const double w = std::max(1.0, (double)(b.end - b.start) / (double)end * plot_w);
        o << "<rect class=\"gantt-bar\" x=\"" << x << "\" y=\"" << top + row * (double)b.row + 1 << "\" width=\"" << w
          << "\" height=\"" << row - 2 << "\" fill=\"" << frame_color(b.frame) << "\"><title>"
          << escape(stages[b.row].value("name", "")) << ", frame " << b.frame << ": cycles " << grouped((double)b.start)
          << " to " << grouped((double)b.end) << "</title></rect>";
    }
    o << "\n</svg>\n";
    return o.str();
}

std::string occupancy_svg(const json& report, std::size_t count) {
    if (!report.contains("fifos")) return "";
    struct Candidate {
        const json* fifo;
        double fullness;
    };
    std::vector<Candidate> c;
    for (const auto& f : report["fifos"]) {
        if (!f.contains("occupancy") || !f["occupancy"].contains("max_words")) continue;
        const double depth = (double)count_or_zero(f, "depth"), most = (double)count_or_zero(f, "max_occupancy");
        const auto& bins = f["occupancy"]["max_words"];
        const double mean = mean_of(bins);
        // Bounded FIFOs by how full they were over the run (a FIFO full for long is where
        // back-pressure sits), then by how many words; unbounded ones after them, by words.
        c.push_back(Candidate{&f, depth > 0 ? 1 + mean / depth + most * 1e-12 : most / (most + 1)});
    }
    if (c.empty()) return "";
    std::stable_sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) { return a.fullness > b.fullness; });
    c.resize(std::min(count, c.size()));
    const double cw = 520, ch = 150, L = 50, T = 24, B = 34, gap = 20;
    const std::size_t cols = 2, rows = (c.size() + cols - 1) / cols;
    std::ostringstream o;
    o << "<svg class=\"occupancy\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << cols * (cw + gap) << "\" height=\""
      << (double)rows * (ch + gap) << "\" font-family=\"sans-serif\" font-size=\"10\">\n";
    for (std::size_t k = 0; k < c.size(); ++k) {
        const json& f = *c[k].fifo;
        const auto& bins = f["occupancy"]["max_words"];
        const double bin = (double)count_or_zero(f["occupancy"], "bin_cycles");
        const double depth = (double)count_or_zero(f, "depth");
        double ymax = std::max(depth, (double)count_or_zero(f, "max_occupancy"));
        ymax = std::max(1.0, ymax);
        const double ox = (double)(k % cols) * (cw + gap), oy = (double)(k / cols) * (ch + gap);
        const double pw = cw - L - 10, ph = ch - T - B, end = std::max(1.0, bin * (double)bins.size());
        o << "<g class=\"occupancy-chart\" data-fifo=\"" << escape(f.value("name", "")) << "\" transform=\"translate(" << ox
          << "," << oy << ")\"><text x=\"" << L << "\" y=\"14\" font-size=\"11\">" << escape(f.value("name", "")) << " ("
          << (depth > 0 ? "depth " + grouped(depth) : std::string("unbounded")) << ", most "
          << grouped((double)count_or_zero(f, "max_occupancy")) << " words, " << grouped(mean_of(bins), 1) << " on average)</text>";
        const double ystep = std::max(1.0, nice_step(ymax, 4));  // whole words
        for (double y = 0; y <= ymax * 1.0001; y += ystep) {
            const double py = T + ph - y / ymax * ph;
            o << "<line x1=\"" << L << "\" y1=\"" << py << "\" x2=\"" << L + pw << "\" y2=\"" << py
              << "\" stroke=\"#eee\"/><text x=\"" << L - 4 << "\" y=\"" << py + 3 << "\" text-anchor=\"end\">" << tick_text(y, ystep)
              << "</text>";
        }
        const double xstep = nice_step(end, 5);
        for (double t = 0; t <= end * 1.0001; t += xstep)
            o << "<text x=\"" << L + t / end * pw << "\" y=\"" << T + ph + 13 << "\" text-anchor=\"middle\">" << tick_text(t, xstep)
              << "</text>";
        o << "<text x=\"" << L + pw / 2 << "\" y=\"" << T + ph + 27 << "\" text-anchor=\"middle\">cycles (most words in each "
          << grouped(bin) << "-cycle span)</text>";
        std::ostringstream path;
        for (std::size_t i = 0; i < bins.size(); ++i) {
            const double x0 = L + (double)i / (double)bins.size() * pw, x1 = L + (double)(i + 1) / (double)bins.size() * pw;
            const double y = T + ph - bins[i].get<double>() / ymax * ph;
            path << (i ? " L" : "M") << x0 << "," << y << " L" << x1 << "," << y;
        }
        o << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"#3b75af\" stroke-width=\"1.5\"/>";
        if (depth > 0)
            o << "<line x1=\"" << L << "\" y1=\"" << T + ph - depth / ymax * ph << "\" x2=\"" << L + pw << "\" y2=\""
              << T + ph - depth / ymax * ph << "\" stroke=\"" << kStallOutColor
              << "\" stroke-dasharray=\"4 3\"><title>depth</title></line>";
        o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << pw << "\" height=\"" << ph
          << "\" fill=\"none\" stroke=\"#999\"/></g>\n";
    }
    o << "</svg>\n";
    return o.str();
}

}  // namespace hls4pc::report::html
