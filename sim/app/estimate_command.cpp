// `hls4pc-sim estimate`: throughput, latency and per-stage cycles from the latency models
// alone, in milliseconds (no data, no SystemC).
#include <iostream>

#include "app/command.hpp"
#include "app/pipeline_options.hpp"
#include "report/run_report.hpp"
#include "timing/estimate.hpp"
#include "util/atomic_file.hpp"

namespace hls4pc::app {

namespace {
struct EstimateOptions {
    session::PipelineOptions pipeline;
    std::string report;
    bool per_stage = false;
};
}  // namespace

void add_estimate_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<EstimateOptions>();
    CLI::App* cmd = parent.add_subcommand("estimate", "throughput and latency from the latency models, no simulation");
    add_pipeline_options(cmd, o->pipeline);
    cmd->add_option("--report", o->report, "also write the estimate as JSON to this file");
    cmd->add_flag("--resources-per-stage", o->per_stage, "print every stage's resources");
    cmd->callback([o, &run] {
        run = [o] {
            const graph::Graph g = session::build_pipeline(o->pipeline);
            const timing::Estimate e = timing::estimate(g);
            const auto res = session::resource_report(o->pipeline, g, e.fifo_depths, e.samples_per_second());
            if (!o->report.empty())
                write_file_atomically(o->report, [&](std::ostream& f) {
                    auto j = report::estimate_json(e, g);
                    j["resources"] = report::resources_json(res);
                    f << j.dump(2) << "\n";
                });
            report::print_estimate(std::cout, e, g);
            std::cout << "\n";
            report::print_resources(std::cout, res, o->per_stage);
            return 0;
        };
    });
}

}  // namespace hls4pc::app
