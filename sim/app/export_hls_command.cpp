// `hls4pc-sim export-hls`: the weight/bias memories and config.h an HLS project of this
// model and folding needs (sim/export/hls_export.hpp, docs/export-hls.md).
#include <spdlog/spdlog.h>

#include <iostream>

#include "app/command.hpp"
#include "app/pipeline_options.hpp"
#include "export/hls_export.hpp"
#include "timing/estimate.hpp"
#include "util/staged_directory.hpp"

namespace hls4pc::app {

namespace {
struct ExportOptions {
    session::PipelineOptions pipeline;
    std::string out;
};

int run_export(const ExportOptions& o) {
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
    return 0;
}
}  // namespace

void add_export_hls_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<ExportOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "export-hls", "write weight/bias memories ([PE][SIMD][tile], [PE][NF]) as hex and C headers, and config.h");
    add_pipeline_options(cmd, o->pipeline);
    cmd->add_option("--out", o->out, "output directory (made whole or not at all)")->required();
    cmd->callback([o, &run] { run = [o] { return run_export(*o); }; });
}

}  // namespace hls4pc::app
