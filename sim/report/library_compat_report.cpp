#include "report/library_compat_report.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include "report/text_layout.hpp"

namespace hls4pc::report {

using nlohmann::json;

json library_compat_json(const graph::Graph& g, const check::CompatReport& r, int ap_int_max_w) {
    json j = {{"mode", graph::library_mode_name(g.library)},
              {"ap_int_max_w", ap_int_max_w},
              {"counts",
               {{"library", r.count(check::Compat::Library)},
                {"glue", r.count(check::Compat::Glue)},
                {"inexpressible", r.count(check::Compat::Inexpressible)}}},
              {"stages", json::array()}};
    for (const auto& s : r.stages) {
        json reasons = json::array();
        for (const auto& reason : s.reasons)
            reasons.push_back({{"level", check::compat_name(reason.level)}, {"what", reason.what}, {"remedy", reason.remedy}});
        j["stages"].push_back({{"stage", s.stage},
                               {"kind", s.kind},
                               {"function", s.function},
                               {"level", check::compat_name(s.level)},
                               {"reasons", reasons}});
    }
    return j;
}

void print_library_compat(std::ostream& out, const graph::Graph& g, const check::CompatReport& r) {
    const std::size_t bad = r.count(check::Compat::Inexpressible);
    const std::string head = "library compatibility (library: " + std::string(graph::library_mode_name(g.library)) +
                             ", docs/library-compat.md):",
                      counts = std::to_string(r.count(check::Compat::Library)) + " library, " +
                               std::to_string(r.count(check::Compat::Glue)) + " glue, " + std::to_string(bad) +
                               " inexpressible";
    // The counts whole, on the title's line when they fit there.
    out << head << (head.size() + 1 + counts.size() <= kTextWidth ? " " : "\n  ") << counts << "\n";
    // Every inexpressible stage with its reasons: what keeps the unmodified library from it.
    std::size_t name_width = 0;
    for (const auto& s : r.stages)
        if (s.level == check::Compat::Inexpressible) name_width = std::max(name_width, s.stage.size());
    for (const auto& s : r.stages) {
        if (s.level != check::Compat::Inexpressible) continue;
        std::string text;
        for (const auto& reason : s.reasons)
            if (reason.level == check::Compat::Inexpressible)
                text += (text.empty() ? "" : "; ") + reason.what + (reason.remedy.empty() ? "" : " (remedy: " + reason.remedy + ")");
        out << wrap(text, "  " + s.stage + std::string(name_width - s.stage.size() + 2, ' ') + "inexpressible  ",
                    std::string(name_width + 19, ' '));
    }
    // Glue is the expected case (the simulator's own kinds, chains, widened weights): counted by
    // kind in one line, in the order the graph first has them.
    std::vector<std::string> order;
    std::map<std::string, int> glue;
    for (const auto& s : r.stages)
        if (s.level == check::Compat::Glue && glue[s.kind]++ == 0) order.push_back(s.kind);
    if (!order.empty()) {
        std::string line;
        for (std::size_t i = 0; i < order.size(); ++i)
            line += (i ? ", " : "") + std::to_string(glue[order[i]]) + " " + order[i];
        out << wrap(line + " (each stage's reasons: --report)", "  glue: ", "    ");
    }
    if (bad && g.library == graph::LibraryMode::Any)
        out << wrap("(library: any simulates these formats as given; library: requant inserts requant stages for the "
                    "MVAU output modes, --library-strict refuses)",
                    "  ", "   ");
}

}  // namespace hls4pc::report
