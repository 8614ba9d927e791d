#include "report/resources_report.hpp"

#include <cstdio>
#include <iomanip>

namespace hls4pc::report {

using nlohmann::json;

json quantities_json(const resources::Resources& r) {
    json j = json::object();
    for (std::size_t i = 0; i < resources::Resources::kCount; ++i) j[resources::Resources::kNames[i]] = r[i];
    return j;
}

namespace {
std::string k(double v) {
    char b[32];
    if (v >= 10000) std::snprintf(b, sizeof b, "%.1fk", v / 1000);
    else std::snprintf(b, sizeof b, "%.0f", v);
    return b;
}
std::string pct(double f) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f%%", 100 * f);
    return b;
}
}  // namespace

json resources_json(const ResourceReport& r) {
    const auto& e = r.estimate;
    json j;
    j["model_file"] = e.model_file;
    j["total"] = quantities_json(e.total);
    j["device"] = quantities_json(e.device.capacity());
    j["device"]["name"] = e.device.name;
    j["device"]["part"] = e.device.part;
    j["utilisation"] = quantities_json(e.utilisation);
    j["safe_fraction"] = e.safe_fraction;
    j["over"] = e.over;
    j["over_safe"] = e.over_safe;
    j["over_resources"] = e.over_resources;
    j["over_safe_resources"] = e.over_safe_resources;
    j["stages_total"] = quantities_json(e.stages_total);
    j["fifos_total"] = quantities_json(e.fifos_total);
    j["shell"] = quantities_json(e.shell);
    j["stages"] = json::array();
    for (const auto& s : e.stages) {
        json x = quantities_json(s.res);
        x["name"] = s.name;
        x["kind"] = s.kind;
        x["notes"] = s.notes;
        j["stages"].push_back(x);
    }
    j["fifos"] = json::array();
    for (const auto& f : e.fifos) {
        json x = quantities_json(f.res);
        x["name"] = f.name;
        x["width_bits"] = f.width_bits;
        x["depth"] = f.depth_words;
        x["implementation"] = f.implementation;
        j["fifos"].push_back(x);
    }
    const auto& rl = r.roofline;
    j["roofline"] = {{"samples_per_second", rl.samples_per_second},
                     {"cycles_per_frame", rl.cycles_per_frame},
                     {"binding", rl.binding},
                     {"binding_resource", rl.binding_resource},
                     {"mac_bound_sps", rl.mac_bound_sps},
                     {"knn_bound_sps", rl.knn_bound_sps},
                     {"unfold_bound_sps", rl.unfold_bound_sps},
                     {"mac_lanes", rl.mac_lanes},
                     {"detail", rl.detail},
                     {"fraction_reached", rl.samples_per_second > 0 ? r.samples_per_second / rl.samples_per_second : 0}};
    if (!r.published.empty()) j["published"] = r.published;
    return j;
}

void print_resources(std::ostream& o, const ResourceReport& r, bool per_stage) {
    const auto& e = r.estimate;
    const auto cap = e.device.capacity();
    auto mark = [&](double f) { return f > 1 ? " OVER" : f > e.safe_fraction ? " >" + pct(e.safe_fraction) : ""; };
    o << "resources on " << e.device.name << " (" << e.device.part << "), model " << e.model_file << "\n";
    o << "  " << std::left << std::setw(8) << "" << std::right << std::setw(10) << "estimate" << std::setw(10)
      << "device" << std::setw(9) << "use";
    if (!r.published.empty()) o << std::setw(10) << "paper";
    o << "\n";
    const struct {
        const char* name;
        double v, c, f;
        const char* paper;
    } rows[] = {{"LUT", e.total.lut, cap.lut, e.utilisation.lut, "lut"},
                {"FF", e.total.ff, cap.ff, e.utilisation.ff, "ff"},
                {"BRAM18", e.total.bram18, cap.bram18, e.utilisation.bram18, nullptr},
                {"BRAM36", e.total.bram36(), cap.bram18 / 2, e.utilisation.bram18, "bram"},
                {"LUTRAM", e.total.lutram, cap.lutram, e.utilisation.lutram, nullptr},
                {"DSP", e.total.dsp, cap.dsp, e.utilisation.dsp, "dsp"}};
    for (const auto& row : rows) {
        o << "  " << std::left << std::setw(8) << row.name << std::right << std::setw(10) << k(row.v) << std::setw(10)
          << k(row.c) << std::setw(9) << pct(row.f);
        if (!r.published.empty()) {
            auto it = row.paper ? r.published.find(row.paper) : r.published.end();
            o << std::setw(10) << (it != r.published.end() ? k(it->second) : "");
        }
        o << mark(row.f) << "\n";
    }
    if (e.over) o << "  does NOT fit: over 100% of the device in " << e.over_resources.size() << " resource(s)\n";
    o << "  (stages " << k(e.stages_total.lut) << " LUT / " << k(e.stages_total.bram18) << " BRAM18, FIFOs "
      << k(e.fifos_total.lut) << " LUT / " << k(e.fifos_total.bram18) << " BRAM18, shell " << k(e.shell.lut)
      << " LUT; FF is the least certain figure, docs/resources.md)\n";
    const auto& rl = r.roofline;
    o << "  roofline: at most " << std::fixed << std::setprecision(1) << rl.samples_per_second
      << " samples/s on this device for this model (bound: " << rl.binding
      << (rl.binding_resource.empty() ? "" : ", " + rl.binding_resource) << "); this folding reaches "
      << pct(rl.samples_per_second > 0 ? r.samples_per_second / rl.samples_per_second : 0) << std::defaultfloat << "\n";
    if (!rl.detail.empty()) o << "  " << rl.detail << "\n";
    if (per_stage) {
        o << "\n  " << std::left << std::setw(24) << "stage" << std::right << std::setw(9) << "LUT" << std::setw(9)
          << "FF" << std::setw(8) << "BRAM18" << std::setw(8) << "LUTRAM" << std::setw(6) << "DSP" << "\n";
        for (const auto& s : e.stages)
            o << "  " << std::left << std::setw(24) << s.name << std::right << std::setw(9) << k(s.res.lut)
              << std::setw(9) << k(s.res.ff) << std::setw(8) << k(s.res.bram18) << std::setw(8) << k(s.res.lutram)
              << std::setw(6) << k(s.res.dsp) << "\n";
    }
    o << "\n";
}

}  // namespace hls4pc::report
