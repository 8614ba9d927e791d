#include "session/schedule_calibration.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "check/rtl_crosscheck.hpp"
#include "export/hls_export.hpp"
#include "util/ascii.hpp"
#include "util/error.hpp"

namespace hls4pc::session {

namespace fs = std::filesystem;

namespace {

std::string strip_top(const std::string& s) {
    const std::string suffix = "_top";
    if (s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0)
        return s.substr(0, s.size() - suffix.size());
    return s;
}

// A few stage names, for "matches no stage" errors.
std::string some_stages(const graph::Graph& g) {
    std::string s;
    const std::size_t n = std::min<std::size_t>(g.stages.size(), 6);
    for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + g.stages[i].name;
    if (g.stages.size() > n) s += ", ... (" + std::to_string(g.stages.size()) + " stages)";
    return s;
}

std::string recorded_path(const std::string& file, const std::string& relative_to) {
    return config_path(file, relative_to);
}

std::string match(const graph::Graph& g, ModuleMaps& maps, const std::string& module, std::string* how) {
    if (std::string stage = maps.find(module); !stage.empty()) {
        if (how) *how = "--map";
        return stage;
    }
    if (how) *how = "name";
    return stage_of_module(g, module);
}

graph::ReportedSchedule schedule_of(const io::HlsModuleReport& m, const std::string& recorded,
                                    std::vector<std::string>& warnings) {
    graph::ReportedSchedule r;
    r.file = recorded;
    r.tool = m.tool;
    r.version = m.version;
    r.module = m.module;
    if (m.latency.max) r.latency = m.latency.max;
    if (m.interval.max) r.interval = m.interval.max;
    // Depth first, as the model's loops are listed.
    std::vector<const io::HlsLoopReport*> stack;
    for (auto it = m.loops.rbegin(); it != m.loops.rend(); ++it) stack.push_back(&*it);
    while (!stack.empty()) {
        const io::HlsLoopReport& l = *stack.back();
        stack.pop_back();
        for (auto it = l.loops.rbegin(); it != l.loops.rend(); ++it) stack.push_back(&*it);
        graph::ReportedLoop x;
        x.name = l.name;
        x.trip_count = l.trip_count.max.value_or(0);
        x.ii = l.pipeline_ii.value_or(0);
        const std::optional<std::uint64_t> il = l.pipelined() ? l.pipeline_depth : l.iteration_latency;
        if (!l.latency.max || !il) {
            const std::string w = m.file + ":" + std::to_string(l.line) + ": module " + m.module + ", loop '" + l.name +
                                  "': " + (!l.latency.max ? "latency" : l.pipelined() ? "pipeline depth" : "iteration latency") +
                                  " unknown (undef): left out, the model times that loop";
            spdlog::warn("{}", w);
            warnings.push_back(w);
            continue;
        }
        x.iteration_latency = *il;
        x.latency = *l.latency.max;
        r.loops.push_back(x);
    }
    return r;
}

struct Found {
    std::string stage, file, how;
    io::HlsModuleReport report;
};

}  // namespace

std::string config_path(const std::string& path, const std::string& dir) {
    std::error_code ec;
    const fs::path abs = fs::absolute(path, ec).lexically_normal();
    if (ec) return path;
    if (dir.empty()) return abs.string();
    const fs::path base = fs::absolute(dir, ec).lexically_normal();
    if (ec) return abs.string();
    // Relative only below a common top-level folder: "../../work/x" from /tmp says less than /work/x.
    auto first = [](const fs::path& p) {
        auto it = p.begin();
        if (it != p.end() && p.has_root_directory()) ++it;
        return it == p.end() ? fs::path() : *it;
    };
    if (first(abs) != first(base) || first(abs).empty()) return abs.string();
    const fs::path rel = abs.lexically_relative(base);
    return rel.empty() ? abs.string() : rel.string();
}

ModuleMaps::ModuleMaps(const graph::Graph& g, const std::vector<std::string>& maps) {
    for (const auto& s : maps) {
        const auto eq = s.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
            throw InputError("--map '" + s + "': expected MODULE=STAGE (a report's module or instance and a stage name)");
        const std::string module = s.substr(0, eq), stage = s.substr(eq + 1);
        if (g.stage_index(stage) < 0)
            throw InputError("--map '" + s + "': no stage '" + stage + "' in the graph (stages: " + some_stages(g) + ")");
        const std::string key = ascii_lower(module);
        if (stage_of_.count(key) && stage_of_[key] != stage)
            throw InputError("--map '" + s + "': module '" + module + "' is already mapped to stage '" + stage_of_[key] + "'");
        stage_of_[key] = stage;
        used_[key] = false;
    }
}

std::string ModuleMaps::find(const std::string& module) {
    const std::string key = ascii_lower(module);
    auto it = stage_of_.find(key);
    if (it == stage_of_.end()) return "";
    used_[key] = true;
    return it->second;
}

std::vector<std::string> ModuleMaps::unused() const {
    std::vector<std::string> out;
    for (const auto& [module, used] : used_)
        if (!used) out.push_back(module + "=" + stage_of_.at(module));
    return out;
}

std::string stage_of_module(const graph::Graph& g, const std::string& module) {
    const std::string m = ascii_lower(module), stripped = strip_top(m);
    for (const auto& s : g.stages) {
        const std::string id = ascii_lower(hls::c_identifier(s.name));
        if (id == m || id == stripped) return s.name;
    }
    return "";
}

namespace {
// The stages an RTL trace measures: whole frames, first input to last output (or the output
// frames' interval), with no cycle spent waiting on a neighbour — a stalled frame measures the
// testbench as much as the stage.
void add_rtl_trace(const graph::Graph& g, const ScheduleCalibrationOptions& o, std::map<std::string, StageReport>& by_stage,
                   std::vector<std::string>& warnings) {
    if (o.rtl_map.empty() || o.rtl_expected_dir.empty())
        throw InputError("--rtl-vcd " + o.rtl_vcd + ": needs --rtl-map (the trace's stream signals) and --expected-dir "
                         "(the simulator's dump directory the map names streams of)");
    const check::RtlTraceMap map = check::read_rtl_trace_map(o.rtl_map);
    const check::DumpManifest m = check::read_dump_manifest(o.rtl_expected_dir);
    if (!m.hw.empty() && m.hw != g.hw_name)
        warnings.push_back("--expected-dir " + o.rtl_expected_dir + " was dumped with hw config '" + m.hw +
                           "', the base is '" + g.hw_name + "'");
    const check::RtlTrace t = check::read_rtl_trace(o.rtl_vcd, map, m, o.rtl_clock, 1);  // timing only
    std::size_t used = 0;
    std::string left_out;  // why each stage was not taken
    const auto skip = [&](const std::string& why) {
        warnings.push_back(why);
        left_out += "; " + why;
    };
    for (const check::RtlStageTiming& st : check::rtl_stage_timing(t, m)) {
        if (g.stage_index(st.stage) < 0)
            throw InputError(o.rtl_expected_dir + "/" + check::kDumpManifest + ": stage '" + st.stage +
                             "' is not a stage of the base hw config's graph (" + some_stages(g) + ")");
        if (st.measure.empty()) {
            skip(st.stage + ": not measured by " + o.rtl_vcd + " (" + st.why_not + ")");
            continue;
        }
        if (st.input_idle > 0 || st.output_blocked > 0) {
 skip(st.stage + ": left out: it waited " + std::to_string((long long)st.input_idle) +
                               " cycles a frame on its input and " + std::to_string((long long)st.output_blocked) +
                               " on its output in " + o.rtl_vcd + " (trace it without stalls)");
            continue;
        }
        StageReport& s = by_stage[st.stage];
        if (!s.cosim_file.empty())
            throw InputError("stage '" + st.stage + "' is measured twice: by " + s.cosim_file + " and by " + o.rtl_vcd);
        if (s.stage.empty()) {
            s.stage = st.stage;
            s.how = "RTL trace, map " + o.rtl_map;
            s.schedule.file = recorded_path(o.rtl_vcd, o.relative_to);
            s.schedule.tool = "RTL trace";
            s.schedule.module = st.stage;
        }
        s.cosim_file = o.rtl_vcd;
        s.schedule.cosim_file = recorded_path(o.rtl_vcd, o.relative_to);
        s.schedule.cosim_interval = (std::uint64_t)(st.measured + 0.5);
        ++used;
    }
    if (!used)
        throw InputError("--rtl-vcd " + o.rtl_vcd + ": no stage measured (map " + o.rtl_map +
                         "): map a stage's input and output streams and trace a whole frame" + left_out);
}
}  // namespace

ScheduleCalibration calibrate_schedules(const graph::Graph& g, const ScheduleCalibrationOptions& o) {
    ScheduleCalibration out;
    ModuleMaps maps(g, o.maps);
    if (!o.csynth_dir.empty()) out.csynth_files = io::find_csynth_reports(o.csynth_dir);
    if (out.csynth_files.empty() && o.cosim.empty() && o.rtl_vcd.empty())
        throw InputError("--csynth " + o.csynth_dir + ": no csynth.xml or *_csynth.xml report under it");

    std::map<std::string, Found> tops, subs;  // by stage
    for (const auto& file : out.csynth_files) {
        const auto modules = io::read_csynth_modules(file);
        for (std::size_t k = 0; k < modules.size(); ++k) {
            const auto& m = modules[k];
            std::string how;
            const std::string stage = match(g, maps, m.module, &how);
            if (k == 0) {
                if (stage.empty())
                    throw InputError(file + ": element 'TopModelName': module '" + m.module +
                                     "' matches no stage (expected a stage name with '.' -> '_', e.g. " +
                                     hls::c_identifier(g.stages.empty() ? "s1.group" : g.stages.front().name) +
                                     "; stages: " + some_stages(g) + "); name the stage with --map " + m.module + "=STAGE");
                if (auto it = tops.find(stage); it != tops.end())
                    throw InputError("two reports for stage '" + stage + "': " + it->second.file + " (module " +
                                     it->second.report.module + ") and " + file + " (module " + m.module +
                                     "); keep one, or --map one of them to another stage");
                tops[stage] = Found{stage, file, how, m};
            } else {
                if (stage.empty()) continue;  // a Vitis HLS sub-module that is no stage
                if (auto it = subs.find(stage); it != subs.end() && it->second.file != file)
                    throw InputError("two reports for stage '" + stage + "': module " + it->second.report.module + " in " +
                                     it->second.file + " and module " + m.module + " in " + file + " (<ModuleInformation>)");
                subs[stage] = Found{stage, file, "sub-module of " + file, m};
            }
        }
    }
    for (auto& [stage, f] : subs)
        if (!tops.count(stage)) tops[stage] = f;

    std::map<std::string, StageReport> by_stage;
    for (const auto& [stage, f] : tops) {
        StageReport s;
        s.stage = stage;
        s.csynth_file = f.file;
        s.how = f.how;
        s.schedule = schedule_of(f.report, recorded_path(f.file, o.relative_to), out.warnings);
        if (!s.schedule.latency && !s.schedule.interval && s.schedule.loops.empty())
            throw InputError(f.file + ": element 'SummaryOfOverallLatency': module '" + f.report.module +
                             "' gives no latency, no interval and no loop with a known latency (all undef)");
        by_stage[stage] = s;
    }

    std::map<std::string, std::string> cosim_of;  // stage -> file
    for (const auto& file : o.cosim) {
        const io::CosimReport c = io::read_cosim(file);
        if (c.module.empty())
            throw InputError(file + ": cannot tell the module (the file name is not <top>_cosim.rpt)");
        std::string how;
        const std::string stage = match(g, maps, c.module, &how);
        if (stage.empty())
            throw InputError(file + ": module '" + c.module + "' (from the file name <top>_cosim.rpt) matches no stage (stages: " +
                             some_stages(g) + "); name the stage with --map " + c.module + "=STAGE");
        if (auto it = cosim_of.find(stage); it != cosim_of.end())
            throw InputError("two cosim reports for stage '" + stage + "': " + it->second + " and " + file);
        cosim_of[stage] = file;
        const io::CosimReport::Run* run = nullptr;
        for (const auto& r : c.runs)
            if (ascii_lower(r.language) == "verilog") run = &r;
        if (!run)
            for (const auto& r : c.runs)
                if (ascii_lower(r.status) == "pass") {
                    run = &r;
                    break;
                }
        if (!run) throw InputError(file + ": element 'Status': no Verilog run and no run with status Pass");
        if (ascii_lower(run->status) != "pass")
            throw InputError(file + ": element 'Status': the " + run->language + " run's status is " + run->status +
                             " (a failed co-simulation measures nothing)");
        const auto lat = run->latency_avg ? run->latency_avg : run->latency.max;
        const auto iv = run->interval_avg ? run->interval_avg : run->interval.max;
        if (!lat && !iv)
            throw InputError(file + ": element 'Latency'/'Interval': the " + run->language +
                             " run gives no latency and no interval (NA)");
        if (iv && *iv == 0) throw InputError(file + ": element 'Interval': the " + run->language + " run's interval is 0");
        StageReport& s = by_stage[stage];
        if (s.stage.empty()) {  // a stage with a cosim report only
            s.stage = stage;
            s.how = how;
            s.schedule.file = recorded_path(file, o.relative_to);
            s.schedule.tool = c.tool;
            s.schedule.version = c.version;
            s.schedule.module = c.module;
        }
        s.cosim_file = file;
        s.schedule.cosim_file = recorded_path(file, o.relative_to);
        s.schedule.cosim_latency = lat;
        s.schedule.cosim_interval = iv;
    }
    if (!o.rtl_vcd.empty()) add_rtl_trace(g, o, by_stage, out.warnings);
    for (const auto& m : maps.unused()) {
        const std::string w = "--map " + m + ": no report has that module";
        spdlog::warn("{}", w);
        out.warnings.push_back(w);
    }
    for (const auto& st : g.stages)
        if (auto it = by_stage.find(st.name); it != by_stage.end()) out.stages.push_back(it->second);
    return out;
}

std::optional<graph::HlsTool> reports_tool(const ScheduleCalibration& c, bool* mixed) {
    std::optional<graph::HlsTool> t;
    if (mixed) *mixed = false;
    for (const auto& s : c.stages) {
        if (s.csynth_file.empty()) continue;  // a cosim table names no loops
        std::optional<graph::HlsTool> x;
        if (s.schedule.tool == "Vitis HLS") x = graph::HlsTool::VitisHls2022_2;
        else if (s.schedule.tool == "Vivado HLS") x = graph::HlsTool::VivadoHls2019_2;
        if (!x) continue;
        if (t && *t != *x && mixed) *mixed = true;
        if (!t) t = x;
    }
    return t;
}

std::string calibrated_hw_yaml(const ScheduleCalibration& c, const std::string& base,
                               const std::vector<std::string>& header_lines, std::optional<graph::HlsTool> hls_tool) {
    auto q = [](const std::string& s) { return nlohmann::json(s).dump(); };  // a YAML double-quoted scalar
    std::ostringstream y;
    for (const auto& l : header_lines) y << "# " << l << "\n";
    y << "base: " << q(base) << "\n";
    if (hls_tool) y << "hls_tool: " << graph::tool_name(*hls_tool) << "\n";
    y << "latency:\n";
    for (const auto& s : c.stages) {
        const auto& r = s.schedule;
        y << "  " << q(s.stage) << ":\n";
        y << "    schedule: report\n";
        y << "    report:\n";
        y << "      file: " << q(r.file) << "\n";
        y << "      tool: " << q(r.tool) << "\n";
        y << "      version: " << q(r.version) << "\n";
        y << "      module: " << q(r.module) << "\n";
        if (r.latency) y << "      latency: " << *r.latency << "\n";
        if (r.interval) y << "      interval: " << *r.interval << "\n";
        if (!r.loops.empty()) {
            y << "      loops:\n";
            for (const auto& l : r.loops)
                y << "        - {name: " << q(l.name) << ", trip_count: " << l.trip_count << ", ii: " << l.ii
                  << ", iteration_latency: " << l.iteration_latency << ", latency: " << l.latency << "}\n";
        }
        if (!r.cosim_file.empty()) {
            y << "      cosim: {file: " << q(r.cosim_file);
            if (r.cosim_latency) y << ", latency: " << *r.cosim_latency;
            if (r.cosim_interval) y << ", interval: " << *r.cosim_interval;
            y << "}\n";
        }
    }
    if (c.stages.empty()) y << "  {}\n";
    return y.str();
}

}  // namespace hls4pc::session
