#include "dse/fold_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dse/fold_text.hpp"

namespace hls4pc::dse {

std::string folded_config_yaml(const FoldProblem& p, const FoldResult& r, const std::string& base_path,
                               const std::string& model_path) {
    std::ostringstream y;
    const auto& e = r.eval;
    y << "# Folded by `hls4pc-sim fold --target-sps " << rate_text(r.target_sps) << "` for " << p.device().name
      << " at " << (int)std::lround(p.budget().max_util * 100) << "% utilisation (docs/fold.md).\n";
    y << "# " << (r.target_met ? "Target met" : "Target NOT met") << ": " << rate_text(e.samples_per_second)
      << " samples/s, " << e.cycles_per_frame << " cycles a frame (bottleneck " << e.bottleneck << ").\n";
    if (!r.target_met && !r.binding.empty()) y << "# Binding: " << r.binding << " — " << r.binding_detail << "\n";
    const auto& t = e.resources.total;
    y << "# Estimated: " << amount_text(t.lut) << " LUT, " << amount_text(t.ff) << " FF, "
      << resources::count_text(t.bram18, true) << " BRAM18, " << amount_text(t.lutram) << " LUTRAM, "
      << amount_text(t.dsp) << " DSP (resource model " << p.resource_model().name
      << ").\n";
    y << "base: \"" << base_path << "\"\n";
    if (!model_path.empty()) y << "model: \"" << model_path << "\"\n";
    y << "name: " << p.base().name << "-fold\n";
    y << "device: " << p.device().part << "\n";
    // The schedule it was folded under (a `--schedule` of the fold run included), so that
    // `estimate --hw` on this file gives the same cycles; a forced `report` stays with the base.
    if (p.base().schedule != graph::ScheduleSource::Report) y << "schedule: " << graph::schedule_name(p.base().schedule) << "\n";
    y << "hls_tool: " << graph::tool_name(p.base().hls_tool) << "\n";
    y << "knn: {pes: " << r.folding.knn_pes << "}\n";
    y << "layers:\n";
    for (const auto& l : p.layers()) {
        const LayerFold& c = r.folding.layers.at(l.name);
        std::string pad(std::max<int>(1, 16 - (int)l.name.size()), ' ');
        y << "  " << l.name << ":" << pad << "{pe: " << c.pe << ", simd: " << c.simd << ", relu_simd: " << c.relu_simd
          << ", res_type: " << c.res_type << ", ram_style: " << c.ram_style << "}";
        y << "  # " << p.mvau_cycles(l, c) << " cycles";
        if (l.relu) y << ", relu/pool " << p.relu_cycles(l, c);
        y << "\n";
    }
    return y.str();
}

}  // namespace hls4pc::dse
