#include "report/resources_report.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "report/text_layout.hpp"

namespace hls4pc::report {

using nlohmann::json;

long long whole(double v, bool bram) { return resources::whole_count(v, bram); }

json counts_json(const resources::Resources& r) {
    json j = json::object();
    for (std::size_t i = 0; i < resources::Resources::kCount; ++i) {
        const std::string name = resources::Resources::kNames[i];
        j[name] = whole(r[i], name == "bram18");
    }
    const long long b18 = whole(r.bram18, true);
    j["bram36"] = (b18 + 1) / 2;
    return j;
}

json fractions_json(const resources::Resources& r) {
    json j = json::object();
    for (std::size_t i = 0; i < resources::Resources::kCount; ++i) j[resources::Resources::kNames[i]] = r[i];
    j["bram36"] = r.bram18;
    return j;
}

namespace {
std::string k(double v) { return resources::count_text(v); }
}  // namespace

json resources_json(const ResourceReport& r) {
    const auto& e = r.estimate;
    json j;
    j["model_file"] = e.model_file;
    j["total"] = counts_json(e.total);
    j["band"] = {{"low", counts_json(e.total_low)}, {"high", counts_json(e.total_high)},
                 {"utilisation_low", fractions_json(e.utilisation_low)},
                 {"utilisation_high", fractions_json(e.utilisation_high)}};
    j["fits"] = e.fits;
    j["fits_safe"] = e.fits_safe;
    j["device"] = counts_json(e.device.capacity());
    j["device"]["name"] = e.device.name;
    j["device"]["part"] = e.device.part;
    j["utilisation"] = fractions_json(e.utilisation);
    j["safe_fraction"] = e.safe_fraction;
    j["over"] = e.over;
    j["over_safe"] = e.over_safe;
    j["over_resources"] = e.over_resources;
    j["over_safe_resources"] = e.over_safe_resources;
    j["stages_total"] = counts_json(e.stages_total);
    j["fifos_total"] = counts_json(e.fifos_total);
    j["shell"] = counts_json(e.shell);
    j["stages"] = json::array();
    for (const auto& s : e.stages) {
        json x = counts_json(s.res);
        x["name"] = s.name;
        x["kind"] = s.kind;
        x["notes"] = s.notes;
        j["stages"].push_back(x);
    }
    j["fifos"] = json::array();
    for (const auto& f : e.fifos) {
        json x = counts_json(f.res);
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
    if (!r.published.empty()) {
        json p = json::object();
        for (const auto& [key, v] : r.published)
            if (key == "samples_per_second" || key == "gops") p[key] = v;
            else p[key] = whole(v);
        j["published"] = p;
    }
    return j;
}

void print_resources(std::ostream& o, const ResourceReport& r, bool per_stage) {
    const auto& e = r.estimate;
    const auto cap = e.device.capacity();
    // The mark sits right of the estimate's use, before the band and the paper's column, so
    // that it reads as the estimate's.
    auto mark = [&](double f) { return f > 1 ? " OVER" : f > e.safe_fraction ? " >" + percent_text(e.safe_fraction) : ""; };
    o << wrap("model " + e.model_file + " (estimates; the band is the model's measured-vs-model spread, "
              "docs/resources.md)", "resources on " + e.device.name + " (" + e.device.part + "), ", "  ");
    o << "  " << std::left << std::setw(8) << "" << std::right << std::setw(10) << "estimate" << std::setw(19)
      << "band" << std::setw(10) << "device" << std::setw(9) << "use" << std::setw(7) << "" << std::setw(16)
      << "use (band)";
    if (!r.published.empty()) o << std::setw(10) << "paper";
    o << "\n";
    const struct {
        const char* name;
        std::size_t field;
        bool bram36;
        const char* paper;
    } rows[] = {{"LUT", 0, false, "lut"},       {"FF", 1, false, "ff"},         {"BRAM18", 2, false, "bram18"},
                {"BRAM36", 2, true, "bram36"}, {"LUTRAM", 3, false, nullptr}, {"DSP", 4, false, "dsp"}};
    for (const auto& row : rows) {
        const bool bram = row.field == 2;
        auto count = [&](double v) {
            long long n = whole(v, bram);
            if (row.bram36) n = (n + 1) / 2;
            return k((double)n);
        };
        const double f = e.utilisation[row.field];
        std::ostringstream line;  // trailing blanks (an empty paper cell) trimmed below
        line << "  " << std::left << std::setw(8) << row.name << std::right << std::setw(10) << count(e.total[row.field])
             << std::setw(19) << (count(e.total_low[row.field]) + " - " + count(e.total_high[row.field])) << std::setw(10)
             << count(cap[row.field]) << std::setw(9) << percent_text(f) << std::left << std::setw(7) << mark(f) << std::right
             << std::setw(16) << (percent_text(e.utilisation_low[row.field]) + "-" + percent_text(e.utilisation_high[row.field]));
        if (!r.published.empty()) {
            auto it = row.paper ? r.published.find(row.paper) : r.published.end();
            line << std::setw(10) << (it != r.published.end() ? k((double)whole(it->second)) : "");
        }
        std::string text = line.str();
        text.erase(text.find_last_not_of(' ') + 1);
        o << text << "\n";
    }
    o << wrap("fits the device: " + std::string(e.fits) + ", within " + percent_text(e.safe_fraction) + ": " +
                  std::string(e.fits_safe) +
                  " (band included: yes = its high end fits, no = even its low end does not, maybe = it straddles)",
              "  ", "    ");
    if (e.over) o << "  does NOT fit: over 100% of the device in " << e.over_resources.size() << " resource(s)\n";
    o << wrap("(stages " + k(e.stages_total.lut) + " LUT / " + k(e.stages_total.bram18) + " BRAM18, FIFOs " +
                  k(e.fifos_total.lut) + " LUT / " + k(e.fifos_total.bram18) + " BRAM18, shell " + k(e.shell.lut) +
                  " LUT; FF is the least certain figure, docs/resources.md)",
              "  ", "   ");
    const auto& rl = r.roofline;
    o << wrap("at most " + rate_text(rl.samples_per_second) + " samples/s on this device for this model (bound: " +
                  rl.binding + (rl.binding_resource.empty() ? "" : ", " + rl.binding_resource) +
                  "); this folding reaches " +
                  percent_text(rl.samples_per_second > 0 ? r.samples_per_second / rl.samples_per_second : 0),
              "  roofline: ", "    ");
    if (!rl.detail.empty()) o << wrap(rl.detail, "  ", "    ");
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
