// `hls4pc-sim estimate`: throughput, latency and per-stage cycles from the latency models
// alone, in milliseconds (no data, no SystemC). --write-csynth DIR: each stage's timed loops as
// the csynth.xml of its tool (export/csynth_from_schedule.hpp), which `calibrate --csynth DIR
// --write-hw` reads back.
#include <cctype>
#include <iostream>
#include <optional>

#include "app/command.hpp"
#include "app/pipeline_options.hpp"
#include "check/library_compat.hpp"
#include "export/csynth_from_schedule.hpp"
#include "report/html_report.hpp"
#include "report/library_compat_report.hpp"
#include "report/run_report.hpp"
#include "timing/estimate.hpp"
#include "util/ascii.hpp"
#include "util/atomic_file.hpp"
#include "util/staged_directory.hpp"

namespace hls4pc::app {

namespace {
struct EstimateOptions {
    session::PipelineOptions pipeline;
    std::string report, html;
    std::string write_csynth;
    bool per_stage = false;
};

// The part a report names: the hw config's device when it is a full part number of the
// table's device ("xc7z045ffg900-2"), else the table's part ("xc7z045").
std::string part_of(const graph::Graph& g, const resources::Device& d) {
    const std::string dev = ascii_lower(g.device), part = d.part;
    return !part.empty() && dev.size() > part.size() && dev.compare(0, part.size(), part) == 0 ? g.device
                                                                                              : (part.empty() ? g.device : part);
}
}  // namespace

void add_estimate_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<EstimateOptions>();
    CLI::App* cmd = parent.add_subcommand("estimate", "throughput and latency from the latency models, no simulation");
    add_pipeline_options(cmd, o->pipeline);
    cmd->add_option("--report", o->report, "also write the estimate as JSON to this file");
    cmd->add_option("--html", o->html,
                    "write the estimate as one self-contained HTML page: dataflow graph, output windows, resources "
                    "(docs/html-report.md)");
    cmd->add_option("--write-csynth", o->write_csynth,
                    "write each stage's loops, as timed under its schedule, as DIR/<stage>_csynth.xml in its "
                    "--hls-tool's layout (made whole or not at all; calibrate --csynth DIR --write-hw reads them)");
    cmd->add_flag("--resources-per-stage", o->per_stage, "print every stage's resources");
    cmd->callback([o, &run] {
        run = [o] {
            if (!o->html.empty()) check_output_file(o->html, "--html");
            std::optional<StagedDirectory> csynth;
            if (!o->write_csynth.empty()) csynth.emplace(o->write_csynth, hls::kCsynthManifest, "--write-csynth");
            const graph::Graph g = session::build_pipeline(o->pipeline);
            const timing::Estimate e = timing::estimate(g);
            const auto res = session::resource_report(o->pipeline, g, e.fifo_depths, e.samples_per_second());
            if (csynth) hls::write_csynth_reports(*csynth, g, e, part_of(g, res.estimate.device));
            if (!o->report.empty() || !o->html.empty()) {
                auto j = report::estimate_json(e, g);
                j["resources"] = report::resources_json(res);
                if (!o->report.empty())
                    write_file_atomically(o->report, [&](std::ostream& f) { f << j.dump(2) << "\n"; });
                if (!o->html.empty())
                    write_file_atomically(o->html, [&](std::ostream& f) { f << report::html_report(j); });
            }
            if (csynth) csynth->commit();
            report::print_estimate(std::cout, e, g);
            std::cout << "\n";
            report::print_resources(std::cout, res, o->per_stage);
            report::print_library_compat(std::cout, g, check::library_compatibility(g));
            if (csynth)
                std::cout << "\nwrote " << g.stages.size() << " synthesis reports (one a stage, <stage>_csynth.xml) to "
                          << o->write_csynth << "\n";
            return 0;
        };
    });
}

}  // namespace hls4pc::app
