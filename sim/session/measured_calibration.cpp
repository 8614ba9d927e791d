#include "session/measured_calibration.hpp"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <regex>

#include "export/hls_export.hpp"
#include "io/utilization_report.hpp"
#include "io/yaml_config.hpp"
#include "session/schedule_calibration.hpp"
#include "util/ascii.hpp"
#include "util/error.hpp"

namespace hls4pc::session {

namespace fs = std::filesystem;
using resources::Resources;

namespace {

std::string some_stage_idents(const graph::Graph& g) {
    std::string s;
    const std::size_t n = std::min<std::size_t>(g.stages.size(), 4);
    for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + ("stage_" + hls::c_identifier(g.stages[i].name) + "_U0");
    return s;
}

// A Module cell "..._stage_<ident>" (Vitis HLS prefixes the top's name, a block design its own).
std::string stage_of_module_cell(const graph::Graph& g, const std::string& module) {
    const std::string m = ascii_lower(module);
    for (std::size_t p = m.find("stage_"); p != std::string::npos; p = m.find("stage_", p + 1)) {
        if (p > 0 && m[p - 1] != '_') continue;
        if (std::string s = stage_of_module(g, m.substr(p + 6)); !s.empty()) return s;
    }
    return "";
}

// A dataflow channel's FIFO: Vivado HLS `fifo_w32_d2_A`, Vitis HLS `hls4pc_top_fifo_w32_d2_S`,
// the start-propagation FIFOs `start_for_<process>`, FINN's StreamingFIFO.
bool is_fifo(const std::string& instance, const std::string& module, std::optional<std::uint64_t>* w,
             std::optional<std::uint64_t>* d) {
    static const std::regex shape("fifo_w([0-9]{1,6})_d([0-9]{1,9})(_|$)", std::regex::icase);
    std::smatch m;
    if (std::regex_search(module, m, shape)) {
        *w = std::stoull(m[1]);
        *d = std::stoull(m[2]);
        return true;
    }
    const std::string a = ascii_lower(instance), b = ascii_lower(module);
    for (const std::string& s : {a, b})
        if (s.find("streamingfifo") != std::string::npos || s.rfind("start_for_", 0) == 0 ||
            s.find("_start_for_") != std::string::npos)
            return true;
    return false;
}

resources::CalibrationModule stage_module(const graph::Graph& g, const std::string& stage, const std::string& hw) {
    resources::CalibrationModule mod;
    const int i = g.stage_index(stage);
    mod.node = g.stages.at((std::size_t)i);
    mod.stage = stage;
    mod.kind = mod.node.kind();
    mod.params = "stage " + stage + " of " + (hw.empty() ? std::string("the default hw config") : hw);
    return mod;
}

// A matched stage's measurement, recorded: where it came from and what was measured; URAM,
// which no model has, a warning.
void record_module(MeasuredReports& out, resources::CalibrationModule mod, const std::string& file, int line,
                   const std::string& name, const std::string& how, const std::string& here,
                   const std::optional<double>& uram) {
    mod.file = file;
    mod.line = line;
    mod.name = name;
    mod.source = how;
    if (uram && *uram > 0)
        out.warnings.push_back(here + ": " + std::to_string((long long)*uram) +
                               " URAM, which the resource model does not have (not compared)");
    out.modules.push_back(std::move(mod));
}

void add_utilization(const graph::Graph& g, const resources::ResourceModel& model, ModuleMaps& maps,
                     const MeasuredReportOptions& o, const std::string& file, MeasuredReports& out,
                     std::map<std::string, std::string>& seen) {
    const io::UtilizationReport rep = io::read_utilization_report(file);
    const bool has_lutram = rep.rows.front().lutrams && rep.rows.front().srls;
    auto measured_of = [&](const io::UtilizationRow& r, std::array<bool, Resources::kCount>& known) {
        Resources x;
        x.lut = r.total_luts;
        x.ff = r.ffs;
        x.bram18 = r.ramb18 + 2 * r.ramb36;  // a RAMB36 is two RAMB18 sites
        x.lutram = has_lutram ? *r.lutrams + *r.srls : 0;
        x.dsp = r.dsp.value_or(0);
        known = {true, true, true, has_lutram, r.dsp.has_value()};
        return x;
    };
    {
        MeasuredTotal t;
        t.file = file;
        t.name = rep.rows.front().instance;
        t.measured = measured_of(rep.rows.front(), t.known);
        out.totals.push_back(t);
    }
    std::vector<bool> taken(rep.rows.size(), false);  // inside a matched stage or FIFO
    std::size_t matched = 0;
    for (std::size_t i = 0; i < rep.rows.size(); ++i) {
        const auto& r = rep.rows[i];
        if (r.parent >= 0 && taken[(std::size_t)r.parent]) {
            taken[i] = true;
            continue;
        }
        if (r.instance.front() == '(') continue;  // a level's own primitives
        std::string how = "--map";
        std::string stage = maps.find(r.path);
        if (stage.empty()) stage = maps.find(r.instance);
        if (stage.empty() && !r.module.empty() && r.module != "(top)") stage = maps.find(r.module);
        if (stage.empty()) {
            how = "instance name";
            const std::string ident = stage_ident_of_instance(r.instance);
            if (!ident.empty()) stage = stage_of_module(g, ident);
        }
        std::optional<std::uint64_t> w, d;
        if (stage.empty() && is_fifo(r.instance, r.module, &w, &d)) {
            MeasuredFifo f;
            f.file = file;
            f.line = r.line;
            f.name = r.path;
            f.module = r.module;
            f.width_bits = w;
            f.depth = d;
            f.measured = measured_of(r, f.known);
            if (w && d) f.model = resources::fifo_resources(model, *w, *d);
            out.fifos.push_back(f);
            taken[i] = true;
            continue;
        }
        if (stage.empty() && !r.module.empty()) {
            how = "module name";
            stage = stage_of_module_cell(g, r.module);
        }
        if (stage.empty()) continue;
        const std::string here = file + ":" + std::to_string(r.line) + " (instance " + r.path + ")";
        if (auto it = seen.find(stage); it != seen.end())
            throw InputError("two measurements of stage '" + stage + "': " + it->second + " and " + here +
                             "; keep one report of the design, or --map one of them to another stage");
        seen[stage] = here;
        resources::CalibrationModule mod = stage_module(g, stage, o.hw);
        mod.measured = measured_of(r, mod.known);
        record_module(out, std::move(mod), file, r.line, r.path, how, here, r.uram);
        taken[i] = true;
        ++matched;
    }
    if (matched == 0) {
        std::string seen_rows;
        int shown = 0;
        for (const auto& r : rep.rows)
            if (r.depth <= 3 && r.instance.front() != '(' && shown < 8) {
                seen_rows += std::string(shown++ ? ", " : "") + r.path;
            }
        throw InputError(file + ":" + std::to_string(rep.rows.front().line) +
                         ": no instance of the hierarchical table matches a stage of the graph (expected instances "
                         "named as export-hls --project's stage functions, e.g. " + some_stage_idents(g) +
                         "; instances: " + seen_rows + "); name them with --map INSTANCE=STAGE");
    }
}

void add_finn(const graph::Graph& g, ModuleMaps& maps, const MeasuredReportOptions& o, const std::string& file,
              MeasuredReports& out, std::map<std::string, std::string>& seen) {
    const io::FinnResourceReport rep = io::read_finn_post_synth(file);
    auto measured_of = [](const io::FinnNodeResources& n, std::array<bool, Resources::kCount>& known) {
        Resources x;
        x.lut = n.lut;
        x.ff = n.ff;
        x.bram18 = n.bram18 + 2 * n.bram36;
        x.dsp = n.dsp.value_or(0);
        known = {true, true, true, false, n.dsp.has_value()};  // SRLs only: no LUTRAM figure
        return x;
    };
    if (rep.top) {
        MeasuredTotal t;
        t.file = file;
        t.name = "(top)";
        t.measured = measured_of(*rep.top, t.known);
        out.totals.push_back(t);
    }
    const std::string side = finn_sidecar_of(file);
    YAML::Node entries;
    std::optional<io::ConfigNode> side_node;
    if (fs::exists(side)) {
        side_node = io::ConfigNode::load(side);  // size, syntax, duplicate keys
        entries = YAML::LoadFile(side);
        if (!entries.IsMap())
            throw InputError(side + ": expected a map of FINN node names to a stage name or {kind: ..., parameters}");
    }
    std::map<std::string, bool> used;
    for (const auto& n : rep.nodes) {
        const std::string here = file + ":" + std::to_string(n.line) + " (node " + n.name + ")";
        resources::CalibrationModule mod;
        std::string stage = maps.find(n.name), how = "--map";
        if (stage.empty() && entries.IsMap() && entries[n.name]) {
            used[n.name] = true;
            const YAML::Node e = entries[n.name];
            how = side;
            if (e.IsScalar()) {
                stage = e.as<std::string>();
                if (g.stage_index(stage) < 0)
                    throw InputError(side + ": field '" + n.name + "': no stage '" + stage +
                                     "' in the graph (expected a stage name of the --hw config, or {kind: ..., "
                                     "parameters})");
            } else if (e.IsMap()) {
                io::ConfigNode p(e, side, n.name);
                mod.kind = p.choice("kind", "", resources::stage_kinds());
                if (mod.kind.empty()) p.fail("kind", "", "a stage kind (the node's kind and parameters)");
                mod.node = resources::calibration_stage(mod.kind, p, &mod.params);
                mod.node.name = n.name;
            } else {
                throw InputError(side + ": field '" + n.name + "': expected a stage name or {kind: ..., parameters}");
            }
        }
        if (stage.empty() && mod.kind.empty()) {
            how = "node name";
            stage = stage_of_module(g, n.name);
        }
        if (stage.empty() && mod.kind.empty()) {
            std::optional<std::uint64_t> w, d;
            if (is_fifo(n.name, "", &w, &d)) {
                MeasuredFifo f;
                f.file = file;
                f.line = n.line;
                f.name = n.name;
                f.measured = measured_of(n, f.known);
                out.fifos.push_back(f);
            } else {
                out.skipped.push_back(here + ": no --map " + n.name + "=STAGE, no entry in " + side +
                                      " and no stage named like it");
            }
            continue;
        }
        if (!stage.empty()) {
            if (auto it = seen.find(stage); it != seen.end())
                throw InputError("two measurements of stage '" + stage + "': " + it->second + " and " + here);
            seen[stage] = here;
            mod = stage_module(g, stage, o.hw);
        }
        mod.measured = measured_of(n, mod.known);
        record_module(out, std::move(mod), file, n.line, n.name, how, here, n.uram);
    }
    if (entries.IsMap())
        for (const auto& kv : entries) {
            const std::string k = kv.first.as<std::string>();
            if (!used.count(k) && k != "(top)")
                out.warnings.push_back(side + ": entry '" + k + "' names no node of " + file);
        }
}

}  // namespace

std::string stage_ident_of_instance(const std::string& instance) {
    static const std::regex re("^(?:grp_)?stage_(.+?)(?:_U0|_fu_[0-9]+)?$", std::regex::icase);
    std::smatch m;
    return std::regex_match(instance, m, re) ? std::string(m[1]) : std::string();
}

std::string finn_sidecar_of(const std::string& json) {
    const fs::path p(json);
    std::string n = p.filename().string();
    if (n.size() > 5 && ascii_lower(n.substr(n.size() - 5)) == ".json") n = n.substr(0, n.size() - 5);
    return (p.parent_path() / (n + "_params.yaml")).string();
}

MeasuredReports read_measured_reports(const graph::Graph& g, const resources::ResourceModel& m,
                                      const MeasuredReportOptions& o) {
    MeasuredReports out;
    ModuleMaps maps(g, o.maps);
    std::map<std::string, std::string> seen;  // stage -> where it was measured
    for (const auto& f : o.utilization) add_utilization(g, m, maps, o, f, out, seen);
    for (const auto& f : o.finn_json) add_finn(g, maps, o, f, out, seen);
    for (const auto& u : maps.unused()) out.warnings.push_back("--map " + u + ": no instance or node has that name");
    for (const auto& w : out.warnings) spdlog::warn("{}", w);
    return out;
}

}  // namespace hls4pc::session
