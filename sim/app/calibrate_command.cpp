// `hls4pc-sim calibrate --csynth DIR | --utilization FILE.rpt | --finn-json FILE.json`: fits the
// resource model's coefficients to Vivado HLS csynth.xml reports of single modules and/or to
// post-synthesis measurements of a whole design's stages (Vivado's hierarchical utilisation
// report, FINN's post_synth_resources.json, matched to the --hw graph's stages), and prints,
// per module and per kind, the model's relative error before and after
// (sim/resources/calibrate.hpp, sim/session/measured_calibration.hpp, docs/calibrate.md).
// With --out, writes the model file with only the fitted values changed.
// With --write-hw OUT.yaml instead: matches each report's top module to a stage of the graph
// of --hw and writes a hw config (base: --hw) whose matched stages take `schedule: report`
// with the reports' (and --cosim reports') numbers (session/schedule_calibration.hpp,
// docs/calibrate.md "Schedules from synthesis reports").
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "app/command.hpp"
#include "graph/hw_spec.hpp"
#include "report/text_layout.hpp"
#include "resources/calibrate.hpp"
#include "resources/resources.hpp"
#include "session/pipeline_setup.hpp"
#include "session/measured_calibration.hpp"
#include "session/schedule_calibration.hpp"
#include "timing/estimate.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/interrupt_cleanup.hpp"

namespace hls4pc::app {

namespace {

struct CalibrateOptions {
    std::string csynth;
    std::vector<std::string> utilization, finn_json;
    std::string model_file;
    std::string out;
    // Schedules (--write-hw)
    std::string write_hw, hw;
    std::vector<std::string> cosim, maps;
    std::string rtl_vcd, rtl_map, expected_dir, clock;  // --write-hw from an RTL trace
};

namespace fs = std::filesystem;

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return b;
}

std::string path_from(const std::string& path, const fs::path& dir) { return session::config_path(path, dir.string()); }

// Removes the file unless released (the check copy of OUT when anything fails).
struct RemoveUnlessReleased {
    std::string path;
    ~RemoveUnlessReleased() {
        if (!path.empty()) std::remove(path.c_str());
    }
};

// What the schedules were read from, as the header and the summary say it.
std::string sources_text(const CalibrateOptions& o, const session::ScheduleCalibration& c) {
    std::vector<std::string> parts;
    if (!o.csynth.empty()) parts.push_back(std::to_string(c.csynth_files.size()) + " csynth report(s) under " + o.csynth);
    if (!o.cosim.empty()) parts.push_back(std::to_string(o.cosim.size()) + " cosim report(s)");
    if (!o.rtl_vcd.empty()) parts.push_back("the RTL trace " + o.rtl_vcd + " (map " + o.rtl_map + ")");
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? " and " : "") + parts[i];
    return s;
}

std::string command_inputs(const CalibrateOptions& o) {
    std::string s;
    if (!o.csynth.empty()) s += "--csynth " + o.csynth;
    for (const auto& c : o.cosim) s += " --cosim " + c;
    if (!o.rtl_vcd.empty())
        s += (s.empty() ? "" : " ") + std::string("--rtl-vcd ") + o.rtl_vcd + " --rtl-map " + o.rtl_map +
             " --expected-dir " + o.expected_dir + (o.clock.empty() ? "" : " --clock " + o.clock);
    return s;
}

int run_calibrate_schedules(const CalibrateOptions& o) {
    if (!o.out.empty() || !o.model_file.empty())
        throw InputError("--write-hw: writes schedules only; fit the resource model (--out, --resource-model) in a "
                         "separate `calibrate --csynth DIR` run");
    const std::string in = o.hw.empty() ? graph::default_hw_path() : o.hw;
    session::PipelineOptions before_opts;
    before_opts.hw = in;
    const graph::Graph g = session::build_pipeline(before_opts);
    const timing::Estimate before = timing::estimate(g);

    const fs::path out_abs = fs::absolute(o.write_hw).lexically_normal();
    const fs::path out_dir = out_abs.parent_path();
    session::ScheduleCalibrationOptions so;
    so.csynth_dir = o.csynth;
    so.cosim = o.cosim;
    so.maps = o.maps;
    so.rtl_vcd = o.rtl_vcd;
    so.rtl_map = o.rtl_map;
    so.rtl_expected_dir = o.expected_dir;
    so.rtl_clock = o.clock;
    so.relative_to = out_dir.string();
    const session::ScheduleCalibration c = session::calibrate_schedules(g, so);

    std::set<std::string> tools;
    for (const auto& s : c.stages)
        tools.insert((s.schedule.tool.empty() ? std::string("tool not stated") : s.schedule.tool) +
                     (s.schedule.version.empty() ? std::string() : " " + s.schedule.version));
    std::string tool_list;
    for (const auto& t : tools) tool_list += (tool_list.empty() ? "" : ", ") + t;
    const std::string sources = sources_text(o, c);
    std::vector<std::string> header = {
        "Stage schedules from " + std::string(o.csynth.empty() ? "an RTL trace" : "HLS synthesis reports") +
            ": `hls4pc-sim calibrate " + command_inputs(o) + " --write-hw " + o.write_hw +
            "` (docs/calibrate.md, \"Schedules from synthesis reports\").",
        "Written " + utc_now() + " from " + sources + "; " + std::to_string(c.stages.size()) + " of " +
            std::to_string(g.stages.size()) + " stages matched.",
        "Tools: " + (tool_list.empty() ? std::string("none") : tool_list) + ".",
    };
    for (const auto& s : c.stages)
        header.push_back("  " + s.stage + " <- " + s.schedule.module + " (" + (s.csynth_file.empty() ? "" : s.csynth_file) +
                         (s.cosim_file.empty() ? "" : (s.csynth_file.empty() ? "" : ", ") + s.cosim_file) + ")");
    // The model must name its loops as the reports do: their tool, when it is not the base's.
    bool mixed = false;
    const auto rtool = session::reports_tool(c, &mixed);
    const graph::HlsTool in_tool = g.stages.empty() ? graph::HlsTool::VivadoHls2019_2 : g.stages.front().latency.tool;
    std::optional<graph::HlsTool> set_tool;
    if (mixed)
        spdlog::warn("the reports come from both Vivado HLS and Vitis HLS; loops are named as {} (the base config's "
                     "hls_tool): a report's loops named the other way are timed by the model",
                     graph::tool_title(in_tool));
    else if (rtool && *rtool != in_tool) {
        set_tool = rtool;
        header.push_back(std::string("hls_tool: ") + graph::tool_name(*rtool) + ", the reports' tool (the base's is " +
                         graph::tool_name(in_tool) + "), so the model's loops carry the reports' loop names.");
    }
    header.push_back("Stages not listed under latency: keep the base config's schedule. Play: hls4pc-sim estimate --hw " +
                     o.write_hw);
    const std::string text = session::calibrated_hw_yaml(c, path_from(in, out_dir), header, set_tool);

    // Written beside OUT, read back and built before it takes OUT's name.
    const std::string check = out_abs.string() + ".check." + std::to_string(::getpid());
    InterruptCleanup check_cleanup(check);
    RemoveUnlessReleased guard{check};
    {
        std::ofstream f(check, std::ios::binary | std::ios::trunc);
        if (!f)
            throw InputError("--write-hw " + o.write_hw + ": cannot create the file in " + out_dir.string() + ": " +
                             std::strerror(errno));
        f << text;
        if (f) f.close();
        if (f.fail()) throw InputError("--write-hw " + o.write_hw + ": write failed: " + std::strerror(errno));
    }
    timing::Estimate after;
    try {
        session::PipelineOptions after_opts;
        after_opts.hw = check;
        const graph::Graph g2 = session::build_pipeline(after_opts);
        after = timing::estimate(g2);
    } catch (const InputError& e) {
        throw InputError("--write-hw " + o.write_hw + ": the config as written does not load (" + e.what() + ")");
    }
    if (std::rename(check.c_str(), out_abs.c_str()) != 0)
        throw InputError("--write-hw " + o.write_hw + ": cannot move the finished file into place");
    guard.path.clear();
    check_cleanup.release();

    auto& out = std::cout;
    out << "calibrate: " << c.stages.size() << " of " << g.stages.size() << " stages matched from " << sources
        << "; base " << in << "\n\n";
    out << "stage                module                   report                                   tool               "
           "as-written    report\n";
    for (const auto& s : c.stages) {
        const int i = g.stage_index(s.stage);
        const std::string file = s.csynth_file.empty() ? s.cosim_file : s.csynth_file;
        const std::string tool = s.schedule.tool + (s.schedule.version.empty() ? "" : " " + s.schedule.version);
        char line[512];
        std::snprintf(line, sizeof line, "%-20s %-24s %-40s %-18s %10llu %10llu%s\n", s.stage.c_str(),
                      s.schedule.module.substr(0, 24).c_str(), fs::path(file).filename().string().substr(0, 40).c_str(),
                      tool.c_str(), (unsigned long long)before.stages[(std::size_t)i].cycles_per_frame,
                      (unsigned long long)after.stages[(std::size_t)i].cycles_per_frame,
                      s.cosim_file.empty() ? "" : s.schedule.tool == "RTL trace" ? "  (RTL trace)" : "  (cosim)");
        out << line;
    }
    char line[256];
    std::snprintf(line, sizeof line,
                  "\nsamples/s %.1f -> %.1f (cycles a frame %llu -> %llu, bottleneck %s -> %s)\n",
                  before.samples_per_second(), after.samples_per_second(), (unsigned long long)before.cycles_per_frame,
                  (unsigned long long)after.cycles_per_frame, before.bottleneck.c_str(), after.bottleneck.c_str());
    out << line;
    if (set_tool)
        out << "\nhls_tool: " << graph::tool_name(*set_tool) << " (the reports' tool; the base config's is "
            << graph::tool_name(in_tool) << ")\n";
    for (const auto& w : c.warnings) out << "warning: " << w << "\n";
    out << "\nwrote " << o.write_hw << " (base " << path_from(in, out_dir) << "); hls4pc-sim estimate --hw " << o.write_hw
        << " plays it\n";
    return 0;
}

std::string rel(double est, double meas) {
    char b[32];
    if (meas == 0) {
        std::snprintf(b, sizeof b, est == 0 ? "0%%" : "+%.0f abs", est);
        return b;
    }
    std::snprintf(b, sizeof b, "%+.1f%%", 100.0 * (est - meas) / meas);
    return b;
}

double rms(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return v.empty() ? 0 : std::sqrt(s / (double)v.size());
}

// A measured figure, "-" where the report does not state it.
std::string figure(const resources::Resources& r, const std::array<bool, resources::Resources::kCount>& known,
                   std::size_t q) {
    if (!known[q]) return "-";
    char b[32];
    std::snprintf(b, sizeof b, "%.0f", r[q]);
    return b;
}

std::string source_list(const CalibrateOptions& o) {
    std::string s;
    auto add = [&](const std::string& x) { s += (s.empty() ? "" : ", ") + x; };
    if (!o.csynth.empty()) add(o.csynth);
    for (const auto& f : o.utilization) add(f);
    for (const auto& f : o.finn_json) add(f);
    return s;
}

int run_calibrate(const CalibrateOptions& o) {
    const std::string model_path = o.model_file.empty() ? resources::default_resource_model_path() : o.model_file;
    const resources::ResourceModel model = resources::load_resource_model(model_path);
    std::vector<resources::CalibrationModule> modules;
    std::vector<std::string> skipped;
    if (!o.csynth.empty()) modules = resources::csynth_modules(o.csynth, skipped);
    session::MeasuredReports measured;
    const bool has_measured = !o.utilization.empty() || !o.finn_json.empty();
    if (has_measured) {
        session::PipelineOptions po;
        po.hw = o.hw;
        const graph::Graph g = session::build_pipeline(po);
        session::MeasuredReportOptions mo;
        mo.utilization = o.utilization;
        mo.finn_json = o.finn_json;
        mo.maps = o.maps;
        mo.hw = o.hw.empty() ? graph::default_hw_path() : o.hw;
        measured = session::read_measured_reports(g, model, mo);
        for (auto& m : measured.modules) modules.push_back(std::move(m));
        skipped.insert(skipped.end(), measured.skipped.begin(), measured.skipped.end());
    }
    if (modules.empty()) {
        std::string why;
        for (const auto& s : skipped) why += "\n  " + s;
        throw InputError((o.csynth.empty() ? std::string() : "--csynth " + o.csynth + ": ") +
                         "no report could be mapped to a stage kind (" + source_list(o) + "):" + why);
    }
    const resources::CalibrationResult r = resources::fit_modules(std::move(modules), skipped, model);
    for (const auto& s : r.skipped) spdlog::warn("skipped {}", s);

    using resources::Resources;
    auto& out = std::cout;
    out << "calibrate: " << r.modules.size() << " report(s) used, " << r.skipped.size() << " skipped, from "
        << source_list(o) << "; model " << model_path << " (" << model.name << ")\n\n";
    out << "module                       kind           LUT  before     err   after     err        FF  before     "
           "err   after     err  BRAM18 model  DSP model  LUTRAM model\n";
    std::vector<double> lb, la, fb, fa;
    for (const auto& m : r.modules) {
        char line[480];
        auto e = [](double est, double meas) { return rel(est, meas); };
        const std::string name = m.stage.empty() ? m.name : m.stage;
        std::snprintf(line, sizeof line,
                      "%-28s %-12s %7.0f %7.0f %7s %7.0f %7s   %7.0f %7.0f %7s %7.0f %7s  %6s %5.0f %4s %5.0f %7s %5.0f\n",
                      name.substr(0, 28).c_str(), m.kind.c_str(), m.measured.lut, m.before.lut,
                      e(m.before.lut, m.measured.lut).c_str(), m.after.lut, e(m.after.lut, m.measured.lut).c_str(),
                      m.measured.ff, m.before.ff, e(m.before.ff, m.measured.ff).c_str(), m.after.ff,
                      e(m.after.ff, m.measured.ff).c_str(), figure(m.measured, m.known, 2).c_str(), m.after.bram18,
                      figure(m.measured, m.known, 4).c_str(), m.after.dsp, figure(m.measured, m.known, 3).c_str(),
                      m.after.lutram);
        out << line;
        if (m.measured.lut > 0) {
            lb.push_back((m.before.lut - m.measured.lut) / m.measured.lut);
            la.push_back((m.after.lut - m.measured.lut) / m.measured.lut);
        }
        if (m.measured.ff > 0) {
            fb.push_back((m.before.ff - m.measured.ff) / m.measured.ff);
            fa.push_back((m.after.ff - m.measured.ff) / m.measured.ff);
        }
    }
    char line[400];
    std::snprintf(line, sizeof line, "rms relative error: LUT %.1f%% -> %.1f%%, FF %.1f%% -> %.1f%%\n", 100 * rms(lb),
                  100 * rms(la), 100 * rms(fb), 100 * rms(fa));
    out << line;
    out << "(BRAM18, DSP and LUTRAM are structural — memory tiling, DSP tiles — and compared, not fitted; "
           "'-': the report does not state it)\n";

    // Per kind, one column a resource: "before -> after" over the modules whose report states
    // it as non-zero ([k]: only k of the kind's modules do); "-" none does.
    out << "\nper kind: rms relative error before -> after (LUT and FF fitted; LUTRAM, BRAM18 and DSP compared)\n";
    std::snprintf(line, sizeof line, "  %-12s %3s  %-22s %-22s %-22s %-22s %-22s\n", "kind", "n", "LUT", "FF", "LUTRAM",
                  "BRAM18", "DSP");
    out << line;
    const auto errors = resources::per_kind_errors(r);
    std::vector<std::string> misses;
    for (const auto& kind : resources::stage_kinds()) {
        std::size_t count = 0;
        for (const auto& m : r.modules) count += m.kind == kind;
        if (!count) continue;
        std::string cells[Resources::kCount];
        for (std::size_t q = 0; q < Resources::kCount; ++q) cells[q] = "-";
        for (const auto& k : errors) {
            if (k.kind != kind) continue;
            std::size_t q = 0;
            while (q < Resources::kCount && Resources::kNames[q] != k.resource) ++q;
            if (k.n) cells[q] = report::percent_text(k.before) + " -> " + report::percent_text(k.after) + (k.n < count ? " [" + std::to_string(k.n) + "]" : "");
            if (k.zero_but_modelled)
                misses.push_back(kind + " " + k.resource + ": " + std::to_string(k.zero_but_modelled) + " of " +
                                 std::to_string(k.zero) + " module(s) measured 0, modelled > 0");
        }
        // Printed in the header's order: LUT, FF, LUTRAM, BRAM18, DSP.
        std::snprintf(line, sizeof line, "  %-12s %3zu  %-22s %-22s %-22s %-22s %-22s\n", kind.c_str(), count,
                      cells[0].c_str(), cells[1].c_str(), cells[3].c_str(), cells[2].c_str(), cells[4].c_str());
        out << line;
    }
    for (const auto& m : misses) out << "  (" << m << ")\n";

    bool any_measured = false;
    for (const auto& m : r.modules) any_measured = any_measured || m.line > 0;
    if (any_measured) {
        out << "\nmatched (stage <- instance or node, where, how)\n";
        for (const auto& m : r.modules)
            if (m.line > 0)
                out << "  " << (m.stage.empty() ? m.name + " (" + m.params + ")" : m.stage) << " <- " << m.name << "  ("
                    << m.file << ":" << m.line << ", " << m.source << ")\n";
    }
    if (!measured.fifos.empty()) {
        out << "\nFIFOs (measured; the FIFO model's figures for the shape its module names; not fitted)\n";
        for (const auto& f : measured.fifos) {
            std::string shape = f.width_bits && f.depth ? std::to_string(*f.width_bits) + " x " + std::to_string(*f.depth)
                                                        : std::string("shape not named");
            const std::string leaf = f.name.substr(f.name.find_last_of('/') + 1);
            const std::string where = fs::path(f.file).filename().string() + ":" + std::to_string(f.line);
            std::snprintf(line, sizeof line, "  %-36s %-28s %-16s LUT %6s FF %6s BRAM18 %4s LUTRAM %6s",
                          leaf.substr(0, 36).c_str(), where.c_str(), shape.c_str(), figure(f.measured, f.known, 0).c_str(), figure(f.measured, f.known, 1).c_str(),
                          figure(f.measured, f.known, 2).c_str(), figure(f.measured, f.known, 3).c_str());
            out << line;
            if (f.model) {
                std::snprintf(line, sizeof line, "  model %s: LUT %.0f FF %.0f BRAM18 %.0f LUTRAM %.0f",
                              f.model->implementation.c_str(), f.model->res.lut, f.model->res.ff, f.model->res.bram18,
                              f.model->res.lutram);
                out << line;
            }
            out << "\n";
        }
    }
    for (const auto& t : measured.totals) {
        Resources attributed;
        for (const auto& m : r.modules)
            if (m.file == t.file) attributed += m.measured;
        for (const auto& f : measured.fifos)
            if (f.file == t.file) attributed += f.measured;
        std::snprintf(line, sizeof line,
                      "\n%s: design total (%s) LUT %s FF %s BRAM18 %s DSP %s; matched stages and FIFOs: LUT %.0f (%s), "
                      "FF %.0f (%s)\n",
                      t.file.c_str(), t.name.c_str(), figure(t.measured, t.known, 0).c_str(),
                      figure(t.measured, t.known, 1).c_str(), figure(t.measured, t.known, 2).c_str(),
                      figure(t.measured, t.known, 4).c_str(), attributed.lut,
                      t.measured.lut > 0 ? report::percent_text(attributed.lut / t.measured.lut).c_str() : "-", attributed.ff,
                      t.measured.ff > 0 ? report::percent_text(attributed.ff / t.measured.ff).c_str() : "-");
        out << line;
    }

    out << "\ncoefficients\n";
    for (const auto& f : r.fits) {
        out << "  " << f.kind << " " << f.resource << ": " << f.note << "\n";
        for (const auto& c : f.coefficients) {
            std::snprintf(line, sizeof line, "    %-34s %12s -> %-12s%s\n", c.path.c_str(),
                          resources::coefficient_text(c.before).c_str(), resources::coefficient_text(c.after).c_str(),
                          c.fitted ? "" : " (kept)");
            out << line;
        }
    }
    for (const auto& s : r.skipped) out << "skipped: " << s << "\n";
    for (const auto& w : measured.warnings) out << "warning: " << w << "\n";
    if (!o.out.empty()) {
        std::ifstream in(model_path, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        const std::string text = resources::update_model_text(ss.str(), model_path, r);
        write_file_atomically(o.out, [&](std::ostream& f) { f << text; });
        // What was written must read back as the fitted model.
        const auto back = resources::load_resource_model(o.out);
        (void)back;
        out << "\nwrote " << o.out << " (only the fitted coefficients changed)\n";
    } else {
        out << "\n(--out FILE writes the updated model)\n";
    }
    return 0;
}

}  // namespace

void add_calibrate_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<CalibrateOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "calibrate", "fit resource-model coefficients to Vivado HLS csynth.xml reports (one module each) or to measured "
        "post-synthesis utilisation (Vivado report_utilization -hierarchical, FINN post_synth_resources.json)");
    cmd->add_option("--csynth", o->csynth,
                    "directory searched recursively for csynth.xml / *_csynth.xml (this, --utilization or "
                    "--finn-json is required)");
    cmd->add_option("--utilization", o->utilization,
                    "a Vivado `report_utilization -hierarchical` text report (.rpt) of an exported design; its "
                    "stage_<ident>_U0 instances are the --hw graph's stages (repeatable)");
    cmd->add_option("--finn-json", o->finn_json,
                    "a FINN post_synth_resources.json; nodes map to stages by --map or the sidecar "
                    "<name>_params.yaml (repeatable)");
    cmd->add_option("--resource-model", o->model_file,
                    "resource model to start from (default hw_config/resource_model.yaml)");
    // The option's old name, kept so scripts keep working; hidden from --help (group "").
    CLI::Option* old_model = cmd->add_option("--model-file", o->model_file, "deprecated: --resource-model")->group("");
    cmd->add_option("--out", o->out, "write the updated resource model here");
    cmd->add_option("--write-hw", o->write_hw,
                    "instead of fitting resources: write a hw config (base: --hw) whose stages take their schedule "
                    "from the csynth reports (schedule: report); estimate --hw OUT plays it");
    cmd->add_option("--hw", o->hw, "with --write-hw, --utilization or --finn-json: the hw config whose stages the "
                                   "reports are matched to (default hw_config/zc706_pointmlp_lite.yaml)");
    cmd->add_option("--cosim", o->cosim, "with --write-hw: a <top>_cosim.rpt whose measured latency/interval the "
                                         "stage takes (repeatable)");
    cmd->add_option("--rtl-vcd", o->rtl_vcd,
                    "with --write-hw: a VCD of an RTL run whose measured cycles a frame the stages it traces take "
                    "(needs --rtl-map and --expected-dir; docs/crosscheck.md)");
    cmd->add_option("--rtl-map", o->rtl_map, "with --rtl-vcd: the YAML map of the trace's streams (crosscheck --map)");
    cmd->add_option("--expected-dir", o->expected_dir,
                    "with --rtl-vcd: the simulator's dump directory whose streams the map names");
    cmd->add_option("--clock", o->clock, "with --rtl-vcd: the clock's full name, instead of the map's");
    cmd->add_option("--map", o->maps, "MODULE=STAGE: the stage a report's module, instance (name or path) or FINN "
                                      "node is (repeatable; with --write-hw, --utilization or --finn-json)");
    cmd->callback([o, &run, old_model] {
        if (old_model->count() > 0) spdlog::warn("calibrate: --model-file is deprecated, use --resource-model");
        run = [o] {
            const bool measured = !o->utilization.empty() || !o->finn_json.empty();
            if (o->csynth.empty() && !measured && o->rtl_vcd.empty())
                throw InputError("calibrate: no reports: give --csynth DIR (HLS csynth.xml reports), --utilization "
                                 "FILE.rpt (Vivado report_utilization -hierarchical), --finn-json FILE.json (FINN "
                                 "post_synth_resources.json) or --rtl-vcd TRACE.vcd with --write-hw, or several");
            if (o->rtl_vcd.empty() && (!o->rtl_map.empty() || !o->expected_dir.empty() || !o->clock.empty()))
                throw InputError("--rtl-map, --expected-dir and --clock belong to --rtl-vcd");
            if (!o->rtl_vcd.empty() && o->write_hw.empty())
                throw InputError("--rtl-vcd: only with --write-hw OUT.yaml (measured cycles become the stages' "
                                 "schedules)");
            if (!o->write_hw.empty()) {
                if (measured)
                    throw InputError(std::string(!o->utilization.empty() ? "--utilization" : "--finn-json") +
                                     ": not with --write-hw (schedules come from csynth.xml and cosim reports; "
                                     "post-synthesis utilisation has no cycles)");
                if (o->csynth.empty() && o->rtl_vcd.empty())
                    throw InputError("--write-hw: needs --csynth DIR or --rtl-vcd TRACE.vcd (what its schedules come from)");
                return run_calibrate_schedules(*o);
            }
            if (!o->cosim.empty()) throw InputError("--cosim: only with --write-hw (matching reports to stages for schedules)");
            if (!measured && (!o->hw.empty() || !o->maps.empty()))
                throw InputError(std::string(!o->hw.empty() ? "--hw" : "--map") +
                                 ": only with --write-hw, --utilization or --finn-json (matching reports to the "
                                 "graph's stages)");
            return run_calibrate(*o);
        };
    });
}

}  // namespace hls4pc::app
