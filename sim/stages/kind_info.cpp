#include "stages/kind_info.hpp"

#include <filesystem>
#include <sstream>

#include "graph/builder.hpp"
#include "io/weights_file.hpp"
#include "resources/resource_model_of.hpp"
#include "stages/stage_command.hpp"
#include "systemc/sim_result.hpp"
#include "timing/latency_model.hpp"

namespace hls4pc::stages {

namespace {

std::string range_text(const resources::CoefficientField& f) {
    if (!f.choices.empty()) {
        std::string s;
        for (const auto& c : f.choices) s += (s.empty() ? "" : " | ") + c;
        return s;
    }
    std::ostringstream o;
    o << "[" << f.lo << ", " << f.hi << "]";
    return o.str();
}

std::string value_text(const resources::CoefficientField& f, const resources::ResourceModel& m,
                       const resources::CoefficientSection& s) {
    auto it = m.stages.find(s.name);
    if (it == m.stages.end()) return "-";
    std::any copy = it->second;
    void* data = s.data(copy);
    if (!data) return "-";
    if (!f.choices.empty()) return f.text(data);
    std::ostringstream o;
    o << f.number(data);
    return o.str();
}

std::string schedule_text(const timing::FrameSchedule& f) {
    std::ostringstream o;
    for (const auto& ph : f.phases) {
        o << "    " << ph.repeat << " x [";
        for (std::size_t i = 0; i < ph.body.size(); ++i) {
            const auto& st = ph.body[i];
            o << (i ? "; " : "") << st.count << " step(s) of " << st.cycles << " cycle(s)";
            for (int p = 0; p < timing::kMaxPorts; ++p) {
                if (st.reads[p]) o << ", read " << st.reads[p] << " on in" << p;
                if (st.writes[p]) o << ", write " << st.writes[p] << " on out" << p;
            }
        }
        o << "]\n";
    }
    o << "    fill " << f.fill_cycles << " cycles; " << f.busy_cycles() << " cycles a frame when never stalled\n";
    return o.str();
}

// Markdown table cells must not hold a bare '|'.
std::string cell(std::string s) {
    for (std::size_t at = 0; (at = s.find('|', at)) != std::string::npos; at += 2) s.replace(at, 1, "\\|");
    return s;
}

// The kind's loops on an example stage, as each tool would schedule them, beside the ideal.
std::string loop_table_markdown(const graph::StageKindDescriptor& d, const graph::StageNode& example) {
    std::ostringstream o;
    graph::StageNode n = example;
    std::vector<timing::FrameSchedule> by_tool;
    for (auto tool : {graph::HlsTool::VivadoHls2019_2, graph::HlsTool::VitisHls2022_2}) {
        n.latency.schedule = graph::ScheduleSource::AsWritten;
        n.latency.tool = tool;
        by_tool.push_back(d.latency->schedule(n));
    }
    const auto& v = by_tool[0].loops.loops;
    const auto& w = by_tool[1].loops.loops;
    o << "\n### Loops as written (example: `" << example.name << "` of the default configuration)\n\n"
      << "Function `" << d.latency->kernel_loops(n).function << "`. Per loop: trips an entry x entries a frame; for each "
      << "tool pipelined or not, II (pipelined) or iteration cycles (not), and cycles a frame; the ideal (section 8) "
      << "cycles. `hls4pc-sim estimate --report` gives the same rows for every stage (`stages[].loops`).\n\n"
      << "| loop | HLS name | source | trips x entries | Vivado HLS 2019.2 | cycles | Vitis HLS 2022.2 | cycles | ideal |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
    auto how = [](const timing::LoopTiming& t) {
        return t.pipelined ? "II " + std::to_string(t.ii) : "not pipelined, " + std::to_string(t.iteration_latency) + "-cycle iterations";
    };
    for (std::size_t i = 0; i < v.size(); ++i) {
        const auto& t = v[i];
        o << "| " << std::string(2 * (std::size_t)t.level, '.') << "`" << t.name << "` | " << cell(t.hls_name) << " | "
          << cell(t.code) << " | " << t.trip_count << " x " << t.entries << " | " << cell(how(t)) << " | " << t.cycles
          << " | " << (i < w.size() ? cell(how(w[i])) + " | " + std::to_string(w[i].cycles) : std::string("- | -")) << " | "
          << t.cycles_ideal << " |\n";
    }
    o << "\nStage: " << by_tool[0].busy_cycles() << " cycles a frame as written for Vivado HLS 2019.2, "
      << by_tool[1].busy_cycles() << " for Vitis HLS 2022.2, " << by_tool[0].cycles_ideal << " ideal.\n\nWhy:\n\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
        o << "- `" << v[i].name << "`: Vivado HLS 2019.2: " << cell(v[i].pipelined_reason);
        if (v[i].pipelined) o << "; II " << v[i].ii << ": " << cell(v[i].ii_reason);
        else if (v[i].pipeline_ii)
            o << "; PIPELINE would reach II " << v[i].pipeline_ii << (v[i].port_bound.empty() ? "" : " (" + cell(v[i].port_bound) + ")");
        if (i < w.size()) {
            o << ". Vitis HLS 2022.2: " << cell(w[i].pipelined_reason);
            if (w[i].pipelined) o << "; II " << w[i].ii << ": " << cell(w[i].ii_reason);
        }
        o << ".\n";
    }
    for (const auto& note : by_tool[0].loops.notes) o << "- " << cell(note) << ".\n";
    return o.str();
}

}  // namespace

std::optional<graph::StageNode> example_stage(const std::string& kind) {
    const graph::HwSpec hw = graph::load_hw_spec(graph::default_hw_path());
    graph::ModelSpec spec = graph::load_model_spec(hw.model);
    graph::BuildOptions b;
    b.with_weights = false;
    // With skip connections when the plain model has none: the residual add.
    for (bool skips : {spec.skip_connections, true}) {
        spec.skip_connections = skips;
        const graph::Graph g = graph::build_graph(spec, hw, b);
        for (const auto& s : g.stages)
            if (s.kind() == kind) return s;
    }
    // With the formats of the weights `run` uses by default (RND_CONV/SAT outputs): requant.
    const std::string bundled = std::string(HLS4PC_SOURCE_DIR) + "/data/procedural40/pointmlp_lite_w8a8.h5";
    if (spec.name == "pointmlp-lite" && std::filesystem::exists(bundled)) {
        const io::WeightsFile w = io::load_weights_file(bundled);
        b.weights_file = &w;
        spec.skip_connections = false;
        const graph::Graph g = graph::build_graph(spec, hw, b);
        for (const auto& s : g.stages)
            if (s.kind() == kind) return s;
    }
    return std::nullopt;
}

std::string kinds_table() {
    std::ostringstream o;
    for (const auto* k : graph::all_stage_kinds()) o << k->name << "\t" << k->summary << "\n";
    return o.str();
}

std::string kind_info_text(const graph::StageKindDescriptor& d, const resources::ResourceModel* model,
                           const graph::StageNode* example) {
    std::ostringstream o;
    o << d.name << ": " << d.summary << "\n"
      << "  models    " << d.library << "\n"
      << "  doc       " << d.doc_page << "\n";
    if (!d.aliases.empty()) {
        o << "  aliases  ";
        for (const auto& a : d.aliases) o << " " << a;
        o << "  (calibrate: module names starting with these)\n";
    }
    o << "\nparameters (`stage " << d.name << " --params` keys: the library's template parameters)\n";
    for (const auto& p : d.params)
        o << "  " << p.name << "  " << p.type << (p.default_value.empty() ? ", required" : ", default " + p.default_value)
          << "\n      " << p.doc << "\n";
    o << "\ncalibrate parameters (a report's sidecar keys, docs/calibrate.md)\n";
    for (const auto& p : d.calibration_params)
        o << "  " << p.name << "  " << p.type << (p.default_value.empty() ? ", required" : ", default " + p.default_value)
          << "  " << p.doc << "\n";
    o << "\nports\n";
    for (const auto& p : d.inputs) o << "  " << p.name << "  " << p.doc << "\n";
    for (const auto& p : d.outputs) o << "  " << p.name << "  " << p.doc << "\n";
    o << "\nstatistics\n";
    for (const auto& s : d.statistics) o << "  " << s.name << " (" << s.unit << ")  " << s.doc << "\n";
    for (const auto& s : systemc::stage_statistics()) o << "  " << s.key << " (" << s.unit << ")  " << s.doc << "\n";
    o << "\nlatency model loops\n";
    for (const auto& l : d.latency->loops()) o << "  " << l << "\n";
    const resources::CoefficientSection section = d.resources->coefficients();
    o << "\nresource coefficients (section '" << section.name << "' of the resource model";
    if (model) o << " " << model->file;
    o << ")\n";
    for (const auto& f : section.fields) {
        o << "  " << f.key;
        if (model) o << " = " << value_text(f, *model, section);
        o << "  " << range_text(f) << ", calibrate fits it for " << resources::to_string(f.fit) << "\n      " << f.doc
          << "\n";
    }
    o << "\n`stage` variants\n";
    for (const auto& v : *d.stage_command) {
        o << "  --variant " << v.variant << (&v == &d.stage_command->front() ? " (default)" : "") << "  " << v.summary;
        for (const auto& old : v.old_names) o << "  [old name: " << old << "]";
        o << "\n";
    }
    if (example) {
        o << "\nexample: " << example->name << " of the default configuration, its latency model's schedule\n"
          << schedule_text(d.latency->schedule(*example));
    }
    return o.str();
}

std::string kind_info_markdown(const graph::StageKindDescriptor& d) {
    std::ostringstream o;
    o << kGeneratedBegin << d.name << ".cpp; do not edit by hand -->\n\n";
    o << "## Reference (from the descriptor)\n\n"
      << d.summary << ". The library's counterpart: " << d.library << ".\n\n";
    o << "### Parameters (`stage " << d.name << " --params` keys)\n\n| key | type | default | meaning |\n|---|---|---|---|\n";
    for (const auto& p : d.params)
        o << "| `" << p.name << "` | " << cell(p.type) << " | " << (p.default_value.empty() ? "required" : cell(p.default_value))
          << " | " << cell(p.doc) << " |\n";
    o << "\n### calibrate parameters (a report's sidecar keys)\n\n| key | type | default | meaning |\n|---|---|---|---|\n";
    for (const auto& p : d.calibration_params)
        o << "| `" << p.name << "` | " << cell(p.type) << " | " << (p.default_value.empty() ? "required" : cell(p.default_value))
          << " | " << cell(p.doc) << " |\n";
    o << "\nA report's top module name starting with `" << d.name << "`";
    for (const auto& a : d.aliases) o << " or `" << a << "`";
    o << " (case-insensitive) is of this kind.\n";
    o << "\n### Ports\n\n| port | words |\n|---|---|\n";
    for (const auto& p : d.inputs) o << "| `" << p.name << "` | " << cell(p.doc) << " |\n";
    for (const auto& p : d.outputs) o << "| `" << p.name << "` | " << cell(p.doc) << " |\n";
    o << "\n### Counters\n\n";
    if (d.statistics.empty()) o << "None of its own (every stage also reports the SystemC activity of docs/run-report.md).\n";
    else {
        o << "| counter | unit | meaning |\n|---|---|---|\n";
        for (const auto& s : d.statistics) o << "| `" << s.name << "` | " << s.unit << " | " << cell(s.doc) << " |\n";
    }
    o << "\n### Latency model loops\n\n";
    for (const auto& l : d.latency->loops()) o << "- " << l << "\n";
    if (const auto example = example_stage(d.name)) o << loop_table_markdown(d, *example);
    const resources::CoefficientSection section = d.resources->coefficients();
    o << "\n### Resource coefficients (`" << section.name << ":` in hw_config/resource_model.yaml)\n\n"
      << "| key | range | calibrate fits it for | meaning |\n|---|---|---|---|\n";
    for (const auto& f : section.fields)
        o << "| `" << f.key << "` | " << cell(range_text(f)) << " | " << resources::to_string(f.fit) << " | " << cell(f.doc)
          << " |\n";
    o << "\n### `stage` variants\n\n| variant | what it runs | old name |\n|---|---|---|\n";
    for (const auto& v : *d.stage_command) {
        std::string old;
        for (const auto& n : v.old_names) old += (old.empty() ? "`" : ", `") + n + "`";
        o << "| `" << v.variant << "`" << (&v == &d.stage_command->front() ? " (default)" : "") << " | " << cell(v.summary)
          << " | " << old << " |\n";
    }
    o << "\n" << kGeneratedEnd << "\n";
    return o.str();
}

std::string with_generated_section(const std::string& page, const graph::StageKindDescriptor& d) {
    const std::string generated = kind_info_markdown(d);
    const auto begin = page.find(kGeneratedBegin);
    if (begin == std::string::npos) {
        std::string out = page;
        if (!out.empty() && out.back() != '\n') out += "\n";
        return out + "\n" + generated;
    }
    auto end = page.find(kGeneratedEnd, begin);
    end = end == std::string::npos ? page.size() : end + std::string(kGeneratedEnd).size();
    if (end < page.size() && page[end] == '\n') ++end;
    return page.substr(0, begin) + generated + page.substr(end);
}

}  // namespace hls4pc::stages
