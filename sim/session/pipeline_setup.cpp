#include "session/pipeline_setup.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "check/library_compat.hpp"
#include "resources/resource_estimate.hpp"
#include "util/error.hpp"
#include "resources/resources.hpp"

namespace hls4pc::session {

Pipeline load_pipeline(const PipelineOptions& o) {
    Pipeline p;
    p.hw = graph::load_hw_spec(o.hw.empty() ? graph::default_hw_path() : o.hw);
    p.hw.force_schedule(o.schedule.empty() ? std::nullopt : graph::parse_schedule(o.schedule),
                        o.hls_tool.empty() ? std::nullopt : graph::parse_tool(o.hls_tool));
    if (!o.schedule.empty() && !graph::parse_schedule(o.schedule))
        throw InputError("--schedule '" + o.schedule + "': expected ideal, as-written or report");
    if (!o.hls_tool.empty() && !graph::parse_tool(o.hls_tool))
        throw InputError("--hls-tool '" + o.hls_tool + "': expected vivado-hls-2019.2 or vitis-hls-2022.2");
    if (o.library_strict) p.hw.library = graph::LibraryMode::Strict;
    p.model = graph::load_model_spec(o.model.empty() ? p.hw.model : o.model);
    if (o.skip_connections) p.model.skip_connections = true;
    if (!o.weights.empty()) {
        p.weights = io::load_weights_file(o.weights, io::WeightsReadOptions{o.float_weights});
        if (p.weights->model != p.model.name)
            spdlog::warn("{}: made for model '{}', running model '{}'", o.weights, p.weights->model, p.model.name);
    }
    return p;
}

std::string bundled_path(const std::string& relative) { return std::string(HLS4PC_SOURCE_DIR) + "/" + relative; }

bool use_bundled_weights(Pipeline& p, bool float_weights) {
    const std::string file = bundled_path("data/procedural40/pointmlp_lite_w8a8.h5");
    if (p.weights || p.model.name != "pointmlp-lite" || !std::filesystem::exists(file)) return false;
    p.weights = io::load_weights_file(file, io::WeightsReadOptions{float_weights});
    spdlog::info("weights: the bundled ones trained on data/procedural40 ({}); --weights for others", file);
    return true;
}

graph::Graph build_graph(const Pipeline& p, const PipelineOptions& o, const io::WeightsFile* override_weights) {
    graph::BuildOptions b;
    b.seed = o.weight_seed;
    b.weights_file = override_weights ? override_weights : p.weights ? &*p.weights : nullptr;
    graph::Graph g = graph::build_graph(p.model, p.hw, b);
    check::enforce_strict_library(g, o.library_strict ? "--library-strict (" + p.hw.file + ")" : p.hw.file);
    spdlog::info("{} ({}) on {} ({}): {} stages, {} FIFOs, weights {}", p.model.name, p.model.file, p.hw.name,
                 p.hw.file, g.stages.size(), g.channels.size(), g.weights_source);
    return g;
}

graph::Graph build_pipeline(const PipelineOptions& o) { return build_graph(load_pipeline(o), o); }

report::ResourceReport resource_report(const PipelineOptions& o, const graph::Graph& g,
                                       const std::vector<std::uint64_t>& fifo_depths, double samples_per_second) {
    const auto model = resources::load_resource_model(o.resource_model.empty() ? resources::default_resource_model_path()
                                                                                : o.resource_model);
    const auto devices = resources::load_devices(o.devices.empty() ? resources::default_devices_path() : o.devices);
    const auto& device = resources::find_device(devices, g.device);
    report::ResourceReport r;
    r.estimate = resources::estimate_resources(g, fifo_depths, model, device);
    r.roofline = resources::roofline(g, device, model, g.clock_mhz);
    r.samples_per_second = samples_per_second;
    r.published = g.published;
    return r;
}

}  // namespace hls4pc::session
