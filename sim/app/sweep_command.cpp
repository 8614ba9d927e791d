// `hls4pc-sim sweep`: every config of a parameter space (--set, --grid) estimated
// analytically (and with --timed by a SystemC timing-only run); CSV/JSON rows, a Pareto SVG,
// shards for array jobs. docs/sweep.md.
#include <iostream>
#include <sstream>

#include "app/command.hpp"
#include "app/cli_checks.hpp"
#include "app/pipeline_options.hpp"
#include "dse/parameter_space.hpp"
#include "dse/sweep.hpp"
#include "report/sweep_report.hpp"
#include "report/text_layout.hpp"
#include "resources/resources.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/progress_bar.hpp"

namespace hls4pc::app {

namespace {
struct SweepOptions {
    session::PipelineOptions pipeline;
    std::vector<std::string> sets;
    std::string grid;
    bool timed = false;
    std::uint64_t frames = 3;
    std::string out, json, pareto_svg, shard = "0/1", device;
    double safe_fraction = -1;
};

int run_sweep_command(const SweepOptions& o) {
    if (o.sets.empty() && o.grid.empty())
        throw InputError("sweep: nothing to sweep; give --set PATH=V1,V2,... (repeatable) and/or --grid FILE.yaml");
    if (o.timed && o.frames < 1) throw_bad_value("--frames", std::to_string(o.frames), "at least 1");
    const session::Pipeline p = session::load_pipeline(o.pipeline);
    dse::SweepSetup setup;
    setup.hw = p.hw;
    setup.model = p.model;
    setup.layers = graph::mvau_layer_names(p.model);
    const dse::ParameterSpace space = dse::make_space(o.grid, o.sets);
    space.validate(setup.hw, setup.layers);
    const dse::Shard shard = dse::parse_shard(o.shard);
    setup.resource_model = resources::load_resource_model(
        o.pipeline.resource_model.empty() ? resources::default_resource_model_path() : o.pipeline.resource_model);
    if (o.safe_fraction >= 0) {
        if (!(o.safe_fraction > 0 && o.safe_fraction <= 1))
            throw_bad_value("--safe-fraction", std::to_string(o.safe_fraction), "a fraction in (0, 1]");
        setup.resource_model.safe_fraction = o.safe_fraction;
    }
    const auto devices =
        resources::load_devices(o.pipeline.devices.empty() ? resources::default_devices_path() : o.pipeline.devices);
    setup.device = resources::find_device(devices, o.device.empty() ? p.hw.device : o.device);
    setup.timed = o.timed;
    setup.frames = o.frames;

    const std::size_t total = space.size();
    std::vector<dse::SweepRow> rows;
    {
        const std::size_t mine = total > shard.index ? (total - shard.index + shard.count - 1) / shard.count : 0;
        ProgressBar bar("sweep", mine, "configs");
        rows = dse::run_sweep(setup, space, shard, [&](std::size_t done, std::size_t) { bar.update(done); });
    }
    std::ostringstream csv;
    report::write_sweep_csv(csv, space, total, rows, o.timed);
    if (!o.out.empty()) write_file_atomically(o.out, [&](std::ostream& f) { f << csv.str(); });
    if (!o.json.empty())
        write_file_atomically(o.json, [&](std::ostream& f) {
            f << report::sweep_json(space, total, shard.text(), rows, o.timed).dump(2) << "\n";
        });
    if (!o.pareto_svg.empty())
        write_file_atomically(o.pareto_svg, [&](std::ostream& f) {
            f << report::pareto_svg(report::pareto_points(rows, space.columns), p.model.name + " on " + setup.device.name);
        });

    std::size_t ok = 0, fit = 0;
    const dse::SweepRow* best = nullptr;
    auto sps = [&](const dse::SweepRow& r) { return o.timed ? r.timed_samples_per_second : r.samples_per_second; };
    for (const auto& r : rows) {
        ok += r.ok;
        fit += r.ok && r.fits;
        if (r.ok && r.fits && (!best || sps(r) > sps(*best))) best = &r;
    }
    const bool to_files = !o.out.empty() || !o.json.empty();
    std::ostream& summary = to_files ? std::cout : std::cerr;
    if (!to_files) std::cout << csv.str();
    summary << "sweep: " << total << " configs" << (shard.count > 1 ? ", shard " + shard.text() : std::string()) << ": "
            << rows.size() << " evaluated, " << ok << " valid, " << rows.size() - ok << " invalid, " << fit
            << " fit " << setup.device.name << "\n";
    if (best)
        summary << "fastest that fits: config " << best->config << ", " << report::rate_text(sps(*best)) << " samples/s"
                << (o.timed ? " (timed)" : "") << " (" << best->cycles_per_frame << " cycles/frame analytic, bottleneck "
                << best->bottleneck
                << "), " << resources::count_text(best->res.lut) << " LUT, "
                << resources::count_text(best->res.bram18, true) << " BRAM18\n";
    return 0;
}
}  // namespace

void add_sweep_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<SweepOptions>();
    CLI::App* cmd = parent.add_subcommand("sweep", "estimate every config of a parameter space (docs/sweep.md)");
    cmd->add_option("--model", o->pipeline.model, "model topology (default: the hw config's model)");
    cmd->add_option("--hw", o->pipeline.hw, "base hardware config (default: hw_config/zc706_pointmlp_lite.yaml)");
    cmd->add_option("--set", o->sets,
                    "PATH=V1,V2,... a swept parameter (repeatable: the cross product; this or --grid is required); a "
                    "value may be a range "
                    "A..B, A..B:S (step S) or A..B:xF (times F), e.g. pe=1,2,4..64:x2");
    cmd->add_option("--grid", o->grid, "grid file (YAML: set: {path: [values]} and/or points: [{path: value}])");
    cmd->add_flag("--timed", o->timed, "also run each config through the SystemC timing-only simulation");
    cmd->add_option("--frames", o->frames, "--timed: frames a simulation")->capture_default_str();
    cmd->add_option("--out", o->out, "CSV, one row a config (default: CSV on stdout)");
    cmd->add_option("--json", o->json, "the rows as JSON");
    cmd->add_option("--pareto-svg", o->pareto_svg, "samples/s vs LUT and vs BRAM18, Pareto front marked");
    cmd->add_option("--shard", o->shard, "i/n: only configs with index % n == i (merge with sweep-merge)");
    cmd->add_option("--device", o->device, "device of the resource estimate (default: the hw config's)");
    cmd->add_option("--safe-fraction", o->safe_fraction, "fits_safe threshold (default: the resource model's)")
        ->check(fraction_up_to_1());
    cmd->add_option("--resource-model", o->pipeline.resource_model, "resource coefficients (default hw_config/resource_model.yaml)");
    cmd->add_option("--devices", o->pipeline.devices, "device table (default hw_config/devices.yaml)");
    cmd->add_flag("--skip-connections", o->pipeline.skip_connections, "residual adds in every block");
    add_schedule_options(cmd, o->pipeline);
    cmd->callback([o, &run] { run = [o] { return run_sweep_command(*o); }; });
}

}  // namespace hls4pc::app
