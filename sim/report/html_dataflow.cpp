#include "report/html_dataflow.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "report/html_markup.hpp"

namespace hls4pc::report::html {

using nlohmann::json;

namespace {

constexpr int kColumns = 6;  // layers a band
constexpr double kNodeW = 172, kNodeH = 46, kColW = 228, kRowH = 62, kBandGap = 40, kMargin = 20, kTop = 48;

struct Node {
    std::string name, kind;
    const json* stage = nullptr;  // nullptr: the source or the sink
    int layer = 0, slot = 0;
    double x = 0, y = 0;
};

std::string shorten(const std::string& s, std::size_t n) { return s.size() <= n ? s : s.substr(0, n - 1) + "\u2026"; }

struct Shares {
    double busy = 0, stall_in = 0, stall_out = 0, idle = 0;
    bool measured = false;  // a SystemC run's states; otherwise the estimate's load
};

Shares shares_of(const json& st, std::uint64_t bottleneck_cycles) {
    Shares s;
    const double b = (double)count_or_zero(st, "busy_cycles"), i = (double)count_or_zero(st, "stall_in_cycles"),
                 o = (double)count_or_zero(st, "stall_out_cycles"), d = (double)count_or_zero(st, "idle_cycles");
    if (st.contains("busy_cycles") && b + i + o + d > 0) {
        const double t = b + i + o + d;
        s = Shares{b / t, i / t, o / t, d / t, true};
    } else {
        const std::uint64_t c = st.contains("cycles_per_frame") ? count_or_zero(st, "cycles_per_frame")
                                                               : count_or_zero(st, "schedule_cycles_per_frame");
        s.busy = bottleneck_cycles ? std::min(1.0, (double)c / (double)bottleneck_cycles) : 0;
        s.idle = 1 - s.busy;
    }
    return s;
}

std::uint64_t stage_cycles(const json& st) {
    return st.contains("cycles_per_frame") ? count_or_zero(st, "cycles_per_frame") : count_or_zero(st, "schedule_cycles_per_frame");
}

void bar(std::ostream& o, double x, double y, double w, double h, const Shares& s) {
    const std::pair<double, const char*> parts[] = {
        {s.busy, kBusyColor}, {s.stall_in, kStallInColor}, {s.stall_out, kStallOutColor}, {s.idle, kIdleColor}};
    double at = x;
    for (const auto& [share, color] : parts) {
        if (share <= 0) continue;
        o << "<rect x=\"" << at << "\" y=\"" << y << "\" width=\"" << share * w << "\" height=\"" << h << "\" fill=\""
          << color << "\"/>";
        at += share * w;
    }
}

// Compact, to fit between two boxes: "depth/most/min"; the tooltip says it in words.
std::string fifo_label(const json& f) {
    const std::uint64_t depth = count_or_zero(f, "depth");
    const std::string d = depth ? grouped((double)depth) : "\u221e";
    if (f.contains("max_occupancy")) {
        std::string l = d + "/" + grouped((double)count_or_zero(f, "max_occupancy"));
        if (f.contains("min_depth") && f["min_depth"].is_number()) l += "/" + grouped(f["min_depth"].get<double>());
        return l;
    }
    return d + "/" + grouped((double)count_or_zero(f, "occupancy_one_frame"));
}

std::string fifo_tooltip(const json& f) {
    const std::uint64_t depth = count_or_zero(f, "depth");
    std::string t = f.value("name", "") + ": " + std::to_string(f.value("width_bits", 0)) + " bits a word, depth " +
                    (depth ? grouped((double)depth) + " words" : std::string("unbounded")) +
                    (f.value("depth_auto", false) ? " (auto: sized by the simulator)" : "");
    if (f.contains("max_occupancy")) {
        t += "; most words held " + grouped((double)count_or_zero(f, "max_occupancy"));
        if (f.contains("min_depth") && f["min_depth"].is_number())
            t += "; smallest depth of the same throughput " + grouped(f["min_depth"].get<double>());
    } else {
        t += "; words one frame leaves in it " + grouped((double)count_or_zero(f, "occupancy_one_frame")) + " (estimate)";
    }
    return t;
}

}  // namespace

std::string dataflow_svg(const json& report) {
    const json& stages = report.at("stages");
    const json empty = json::array();
    const json& fifos = report.contains("fifos") ? report["fifos"] : empty;
    const std::string bottleneck = report.contains("throughput") ? report["throughput"].value("bottleneck", "") : "";

    std::vector<Node> nodes;
    nodes.push_back(Node{"source", "input", nullptr});
    for (const auto& st : stages) nodes.push_back(Node{st.value("name", ""), st.value("kind", ""), &st});
    nodes.push_back(Node{"sink", "output", nullptr});
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < nodes.size(); ++i) index.emplace(nodes[i].name, i);
    auto node_of = [&](const json& f, const char* key, std::size_t fallback) {
        const auto it = index.find(f.value(key, ""));
        return it == index.end() ? fallback : it->second;
    };
    struct Edge {
        std::size_t from, to;
        const json* fifo;
    };
    std::vector<Edge> edges;
    for (const auto& f : fifos) edges.push_back(Edge{node_of(f, "producer", 0), node_of(f, "consumer", nodes.size() - 1), &f});

    // Stages come in topological order: a node's layer is one past its furthest producer's.
    std::vector<std::vector<std::size_t>> producers(nodes.size());
    for (const auto& e : edges) producers[e.to].push_back(e.from);
    int layers = 0;
    for (std::size_t n = 1; n < nodes.size(); ++n) {
        for (std::size_t p : producers[n])
            if (p < n) nodes[n].layer = std::max(nodes[n].layer, nodes[p].layer + 1);
        if (n == nodes.size() - 1) nodes[n].layer = std::max(nodes[n].layer, layers);
        layers = std::max(layers, nodes[n].layer + 1);
    }
    std::vector<int> width(layers, 0);
    for (auto& n : nodes) n.slot = width[n.layer]++;
    const int bands = (layers + kColumns - 1) / kColumns;
    std::vector<double> band_top(bands + 1, kTop);
    for (int b = 0; b < bands; ++b) {
        int rows = 1;
        for (int l = b * kColumns; l < std::min(layers, (b + 1) * kColumns); ++l) rows = std::max(rows, width[l]);
        band_top[b + 1] = band_top[b] + rows * kRowH + kBandGap;
    }
    for (auto& n : nodes) {
        const int b = n.layer / kColumns, p = n.layer % kColumns;
        n.x = kMargin + (b % 2 == 0 ? p : kColumns - 1 - p) * kColW;
        n.y = band_top[b] + n.slot * kRowH;
    }
    const double W = 2 * kMargin + (kColumns - 1) * kColW + kNodeW, H = band_top[bands] + kMargin;

    std::uint64_t bottleneck_cycles = 0;
    for (const auto& st : stages) bottleneck_cycles = std::max(bottleneck_cycles, stage_cycles(st));

    std::ostringstream o;
    o << "<svg class=\"dataflow\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
    o << "<defs><marker id=\"arrow\" viewBox=\"0 0 8 8\" refX=\"8\" refY=\"4\" markerWidth=\"7\" markerHeight=\"7\" "
         "orient=\"auto\"><path d=\"M0,0 L8,4 L0,8 z\" fill=\"#666\"/></marker>"
         "<marker id=\"arrow-full\" viewBox=\"0 0 8 8\" refX=\"8\" refY=\"4\" markerWidth=\"7\" markerHeight=\"7\" "
         "orient=\"auto\"><path d=\"M0,0 L8,4 L0,8 z\" fill=\""
      << kStallOutColor << "\"/></marker></defs>\n";
    // Legend.
    double lx = kMargin;
    const std::pair<const char*, const char*> legend[] = {
        {kBusyColor, "busy"}, {kStallInColor, "stalled on input"}, {kStallOutColor, "stalled on output"}, {kIdleColor, "idle"}};
    for (const auto& [color, text] : legend) {
        o << "<rect x=\"" << lx << "\" y=\"12\" width=\"12\" height=\"12\" fill=\"" << color << "\"/><text x=\"" << lx + 16
          << "\" y=\"22\">" << text << "</text>";
        lx += 30 + 7.0 * std::string(text).size();
    }
    o << "<text x=\"" << lx + 10 << "\" y=\"22\" fill=\"#444\">FIFO: "
      << (fifos.size() && fifos[0].contains("max_occupancy") ? "depth/most words held/smallest depth of the same throughput"
                                                              : "depth/words one frame leaves in it (estimate)")
      << " in words; italic: auto-sized; red: it filled</text>\n";

    for (const auto& e : edges) {
        const Node &a = nodes[e.from], &b = nodes[e.to];
        const json& f = *e.fifo;
        double x1, y1, x2, y2, c1x, c1y, c2x, c2y;
        const bool same_row_band = a.layer / kColumns == b.layer / kColumns && a.x != b.x;
        if (same_row_band) {
            const bool right = b.x > a.x;
            x1 = right ? a.x + kNodeW : a.x, y1 = a.y + kNodeH / 2;
            x2 = right ? b.x : b.x + kNodeW, y2 = b.y + kNodeH / 2;
            const double dx = (x2 - x1) / 2;
            c1x = x1 + dx, c1y = y1, c2x = x2 - dx, c2y = y2;
        } else {
            const bool down = b.y > a.y;
            x1 = a.x + kNodeW / 2, y1 = down ? a.y + kNodeH : a.y;
            x2 = b.x + kNodeW / 2, y2 = down ? b.y : b.y + kNodeH;
            const double dy = (y2 - y1) / 2;
            c1x = x1, c1y = y1 + dy, c2x = x2, c2y = y2 - dy;
        }
        const std::uint64_t depth = count_or_zero(f, "depth");
        const bool filled = f.contains("max_occupancy") && depth && count_or_zero(f, "max_occupancy") >= depth;
        const double mx = 0.125 * x1 + 0.375 * c1x + 0.375 * c2x + 0.125 * x2;
        const double my = 0.125 * y1 + 0.375 * c1y + 0.375 * c2y + 0.125 * y2;
        const std::string label = fifo_label(f);
        o << "<g class=\"fifo-edge\" data-fifo=\"" << escape(f.value("name", "")) << "\"><title>" << escape(fifo_tooltip(f))
          << "</title><path d=\"M" << x1 << ","
          << y1 << " C" << c1x << "," << c1y << " " << c2x << "," << c2y << " " << x2 << "," << y2
          << "\" fill=\"none\" stroke=\"" << (filled ? kStallOutColor : "#666") << "\" stroke-width=\"1.4\" marker-end=\"url(#"
          << (filled ? "arrow-full" : "arrow") << ")\"/><text x=\"" << mx << "\" y=\"" << my - 3
          << "\" text-anchor=\"middle\" font-size=\"9\"" << (f.value("depth_auto", false) ? " font-style=\"italic\"" : "")
          << " fill=\"" << (filled ? kStallOutColor : "#333")
          << "\" paint-order=\"stroke\" stroke=\"white\" stroke-width=\"3\">" << escape(label) << "</text></g>\n";
    }

    for (const auto& n : nodes) {
        if (!n.stage) {
            o << "<g class=\"io-node\"><rect x=\"" << n.x << "\" y=\"" << n.y << "\" width=\"" << kNodeW << "\" height=\""
              << kNodeH << "\" rx=\"20\" fill=\"#eef\" stroke=\"#88a\"/><text x=\"" << n.x + kNodeW / 2 << "\" y=\""
              << n.y + kNodeH / 2 + 4 << "\" text-anchor=\"middle\">" << n.name << "</text></g>\n";
            continue;
        }
        const json& st = *n.stage;
        const Shares s = shares_of(st, bottleneck_cycles);
        const bool is_bottleneck = n.name == bottleneck;
        std::string detail = s.measured ? "busy " + percent(s.busy, 0) + " in " + percent(s.stall_in, 0) + " out " +
                                              percent(s.stall_out, 0)
                                        : "load " + percent(s.busy, 0);
        o << "<g class=\"stage-node" << (is_bottleneck ? " bottleneck" : "") << "\" data-stage=\"" << escape(n.name)
          << "\"><title>" << escape(n.name) << " (" << escape(n.kind) << ")\n"
          << grouped((double)stage_cycles(st)) << " cycles a frame by its latency model";
        if (s.measured)
            o << "\nbusy " << grouped((double)count_or_zero(st, "busy_cycles")) << ", stalled on input "
              << grouped((double)count_or_zero(st, "stall_in_cycles")) << ", on output " << grouped((double)count_or_zero(st, "stall_out_cycles"))
              << ", idle " << grouped((double)count_or_zero(st, "idle_cycles")) << " cycles";
        if (is_bottleneck) o << "\nthe bottleneck";
        o << "</title><rect x=\"" << n.x << "\" y=\"" << n.y << "\" width=\"" << kNodeW << "\" height=\"" << kNodeH
          << "\" rx=\"4\" fill=\"white\" stroke=\"" << (is_bottleneck ? kStallOutColor : "#555") << "\" stroke-width=\""
          << (is_bottleneck ? 3 : 1) << "\"/>";
        o << "<text x=\"" << n.x + 5 << "\" y=\"" << n.y + 13 << "\" font-weight=\"bold\">" << escape(shorten(n.name, 24))
          << "</text><text x=\"" << n.x + 5 << "\" y=\"" << n.y + 25 << "\" fill=\"#555\" font-size=\"9\">"
          << escape(n.kind) << " \u00b7 " << escape(detail) << "</text>";
        bar(o, n.x + 5, n.y + 31, kNodeW - 10, 9, s);
        if (is_bottleneck)
            o << "<text x=\"" << n.x + kNodeW << "\" y=\"" << n.y - 3 << "\" text-anchor=\"end\" font-size=\"10\" fill=\""
              << kStallOutColor << "\" font-weight=\"bold\">bottleneck</text>";
        o << "</g>\n";
    }
    o << "</svg>\n";
    return o.str();
}

}  // namespace hls4pc::report::html
