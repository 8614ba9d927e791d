// `hls4pc-sim export-hls`: the weight/bias memories and config.h an HLS project of this
// model and folding needs (sim/export/hls_export.hpp, docs/export-hls.md).
#include <spdlog/spdlog.h>

#include <iostream>

#include "app/command.hpp"
#include "app/pipeline_options.hpp"
#include "export/hls_export.hpp"
#include "check/library_compat.hpp"
#include "export/hls_project.hpp"
#include "report/library_compat_report.hpp"
#include "systemc/fifo_sizing.hpp"
#include "util/error.hpp"
#include "timing/estimate.hpp"
#include "util/staged_directory.hpp"

namespace hls4pc::app {

namespace {
struct ExportOptions {
    session::PipelineOptions pipeline;
    std::string out;
    std::string project;
    std::string depths = "auto";
};

// The FIFO depths of the project's STREAM pragmas: "auto" (the occupancy a two-frame
// timing-only run reaches, as `run` sizes them) or "min" (then the smallest depth of each
// that keeps the throughput, `run`'s min-depth search).
std::vector<std::uint64_t> project_depths(const graph::Graph& g, const std::string& how, std::string& method) {
    std::vector<std::uint64_t> depths = systemc::resolve_depths(g);
    method = "auto (configured, or the occupancy of a two-frame timing-only SystemC run)";
    if (how == "min") {
        const systemc::MinDepthSearch m = systemc::search_min_depths(g, depths, 2);
        for (std::size_t c = 0; c < depths.size() && c < m.min_depth.size(); ++c)
            if (m.min_depth[c] > 0) depths[c] = (std::uint64_t)m.min_depth[c];
        method = "min (" + m.method + ")";
    }
    return depths;
}

int run_project(const ExportOptions& o) {
    // The weights as `run` takes them (no bundled default), so the project matches a run
    // with the same options stream for stream.
    session::Pipeline p = session::load_pipeline(o.pipeline);
    if (!p.weights) spdlog::warn("no --weights: exporting seeded random weights (seed {})", o.pipeline.weight_seed);
    StagedDirectory out(o.project, hls::kExportManifest, "--project");
    const graph::Graph g = session::build_graph(p, o.pipeline);
    const timing::Estimate e = timing::estimate(g);
    hls::ProjectOptions po;
    po.depths = project_depths(g, o.depths, po.depths_method);
    hls::write_hls_project(out, g, e, po);
    out.commit();
    std::cout << "exported an HLS project of " << g.model_name << " on " << g.hw_name << " (weights " << g.weights_source
              << ", " << g.stages.size() << " stages) to " << o.project
              << "\n  C simulation: AP_TYPES_INCLUDE=<ap_types/include> HLS4PC_SRC=<hls4pc/src> " << o.project
              << "/run_csim.sh DUMP_DIR OUT_DIR\n  vendor tools: " << o.project << "/run_hls.tcl (README.md)\n";
    report::print_library_compat(std::cout, g, check::library_compatibility(g));
    return 0;
}

int run_export(const ExportOptions& o) {
    if (!o.project.empty()) return run_project(o);
    session::Pipeline p = session::load_pipeline(o.pipeline);
    if (!session::use_bundled_weights(p) && !p.weights)
        spdlog::warn("no --weights: exporting seeded random weights (seed {})", o.pipeline.weight_seed);
    StagedDirectory out(o.out, hls::kExportManifest, "--out");
    const graph::Graph g = session::build_graph(p, o.pipeline);
    const timing::Estimate e = timing::estimate(g);
    hls::write_hls_export(out, g, e);
    out.commit();
    std::size_t layers = 0;
    for (const auto& s : g.stages) layers += s.kind() == std::string("mvau");
    std::cout << "exported " << layers << " layers of " << g.model_name << " on " << g.hw_name << " (weights "
              << g.weights_source << ") to " << o.out << ": config.h, weights.h, <layer>_params.h, hex/, "
              << hls::kExportManifest << "\n  expected " << e.cycles_per_frame << " cycles a frame (bottleneck "
              << e.bottleneck << "), latency " << e.latency_cycles << " cycles\n";
    report::print_library_compat(std::cout, g, check::library_compatibility(g));
    return 0;
}
}  // namespace

void add_export_hls_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<ExportOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "export-hls", "write weight/bias memories ([PE][SIMD][tile], [PE][NF]) as hex and C headers, and config.h");
    add_pipeline_options(cmd, o->pipeline);
    auto* out = cmd->add_option("--out", o->out, "output directory (made whole or not at all); this or --project is required");
    auto* project = cmd->add_option("--project", o->project,
                                    "write a whole HLS project of the library's kernels instead (top.cpp, glue, "
                                    "weights, testbench, run_csim.sh, run_hls.tcl; docs/export-hls.md)");
    out->excludes(project);
    cmd->add_option("--depths", o->depths, "--project: FIFO depths, auto (sized by a timing-only run) or min "
                                           "(the smallest that keep the throughput)")
        ->check(CLI::IsMember({"auto", "min"}))
        ->capture_default_str();
    cmd->callback([o, &run] {
        run = [o] {
            if (o->out.empty() && o->project.empty()) throw InputError("export-hls: give --out DIR or --project DIR");
            return run_export(*o);
        };
    });
}

}  // namespace hls4pc::app
