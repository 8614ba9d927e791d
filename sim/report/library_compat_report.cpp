#include "report/library_compat_report.hpp"

#include <algorithm>
#include <map>
#include <vector>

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
    out << "library compatibility (library: " << graph::library_mode_name(g.library) << ", docs/library-compat.md): "
        << r.count(check::Compat::Library) << " library, " << r.count(check::Compat::Glue) << " glue, " << bad
        << " inexpressible\n";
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
        out << "  " << s.stage << std::string(name_width - s.stage.size() + 2, ' ') << "inexpressible  " << text << "\n";
    }
    // Glue is the expected case (the simulator's own kinds, chains, widened weights): counted by
    // kind in one line, in the order the graph first has them.
    std::vector<std::string> order;
    std::map<std::string, int> glue;
    for (const auto& s : r.stages)
        if (s.level == check::Compat::Glue && glue[s.kind]++ == 0) order.push_back(s.kind);
    if (!order.empty()) {
        out << "  glue:";
        for (std::size_t i = 0; i < order.size(); ++i) out << (i ? ", " : " ") << glue[order[i]] << " " << order[i];
        out << " (each stage's reasons: --report)\n";
    }
    if (bad && g.library == graph::LibraryMode::Any)
        out << "  (library: any simulates these formats as given; library: requant inserts requant stages for the MVAU "
               "output modes, --library-strict refuses)\n";
}

}  // namespace hls4pc::report
