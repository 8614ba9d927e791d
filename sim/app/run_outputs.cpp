#include "app/run_outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "graph/hw_spec.hpp"
#include "util/atomic_file.hpp"

namespace hls4pc::app {

namespace fs = std::filesystem;

void write_text_file(const std::string& path, const std::string& text) {
    write_file_atomically(path, [&](std::ostream& o) { o << text; });
}

namespace {

// A YAML double-quoted scalar (JSON's string syntax is a subset): channel names hold '>'
// and ':', paths may hold anything.
std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

std::string absolute_path(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

// `text` as "# " comment lines of at most about 100 characters (words are not split).
std::string comment(const std::string& text) {
    std::istringstream words(text);
    std::string out, line = "#";
    for (std::string w; words >> w;) {
        if (line.size() > 1 && line.size() + 1 + w.size() > 100) {
            out += line + "\n";
            line = "#";
        }
        line += " " + w;
    }
    return out + line + "\n";
}

std::string cycles_text(double cycles) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.1f", cycles);
    return buf;
}

}  // namespace

std::string fifo_depths_config_yaml(const session::RunOptions& o, const session::RunResult& r) {
    if (!r.sized_depths || !r.graph || !r.summary.sim)
        throw std::logic_error("fifo_depths_config_yaml: not a SystemC run (the caller checks --functional)");
    const graph::Graph& g = *r.graph;
    const session::SizedFifoDepths& d = *r.sized_depths;
    const auto& p = o.pipeline;
    const std::string hw = absolute_path(p.hw.empty() ? graph::default_hw_path() : p.hw);
    std::ostringstream y;
    y << comment("FIFO depths sized by `hls4pc-sim run` (docs/pipeline.md, \"--write-depths\"), words a FIFO.");
    y << comment("Model " + g.model_name + " (" + (p.model.empty() ? "the hw config's" : absolute_path(p.model)) +
                 ") on hw config " + g.hw_name + " (" + hw + "); schedule: " +
                 (p.schedule.empty() ? "the hw config's" : p.schedule) + "; HLS tool: " +
                 (p.hls_tool.empty() ? "the hw config's" : p.hls_tool) + ".");
    y << comment("The run: " + std::to_string(r.summary.sim->frames.size()) + " frames in SystemC (" +
                 r.summary.data_source + "), " + cycles_text(r.summary.sim->cycles_per_frame()) +
                 " cycles a frame. Depths do not depend on the data or the weights: they come from timing-only "
                 "runs of the latency models.");
    y << comment("Depths: " + d.kind + ": " + d.origin + ".");
    std::string again;
    if (!p.schedule.empty()) again += " --schedule " + p.schedule;
    if (!p.hls_tool.empty()) again += " --hls-tool " + p.hls_tool;
    if (p.skip_connections) again += " --skip-connections";
    y << comment("Use: hls4pc-sim run --hw <this file>" + again +
                 (again.empty() ? "" : " (options this file does not hold)") +
                 ", or copy the fifo: block into a hw config of the same model and folding.");
    y << "base: " << quoted(hw) << "\n";
    if (!p.model.empty()) y << "model: " << quoted(absolute_path(p.model)) << "\n";
    y << "fifo:\n  depths:\n";
    for (std::size_t i = 0; i < g.channels.size(); ++i) y << "    " << quoted(g.channels[i].name) << ": " << d.words.at(i) << "\n";
    return y.str();
}

}  // namespace hls4pc::app
