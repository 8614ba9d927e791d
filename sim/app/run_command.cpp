// `hls4pc-sim run`: the command line of session::run_session (session/run_session.hpp) —
// the accelerator on a data set or synthetic clouds, accuracy and SystemC timing and bits
// (docs/pipeline.md, docs/accuracy.md). Here: the options, and writing and printing what
// the session returns.
#include <iostream>
#include <memory>
#include <optional>

#include "app/command.hpp"
#include "app/pipeline_options.hpp"
#include "app/run_outputs.hpp"
#include "check/dump_directory.hpp"
#include "check/library_compat.hpp"
#include "report/accuracy_report.hpp"
#include "report/html_report.hpp"
#include "report/library_compat_report.hpp"
#include "report/resources_report.hpp"
#include "report/run_report.hpp"
#include "session/run_session.hpp"
#include "session/stage_cycles.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/staged_directory.hpp"

namespace hls4pc::app {

namespace {

const char* kDefaultSweep = "4/4,6/6,8/4,8/8,16/16";

// The session's options and where `run` writes what it returns ("" = not written).
struct RunCliOptions {
    session::RunOptions run;
    std::string report, html, dump_dir, vcd, confusion, sweep_csv, sweep_svg, write_depths;
};

// --write-depths needs FIFOs a SystemC run sized and a place to write them: both checked
// before the run.
void check_write_depths(const RunCliOptions& o) {
    if (o.write_depths.empty()) return;
    const std::string& path = o.write_depths;
    if (o.run.functional || o.run.float_only)
        throw InputError("--write-depths " + path + ": a " + (o.run.functional ? "--functional" : "--float") +
                         " run has no FIFOs to size; drop " + (o.run.functional ? "--functional" : "--float") +
                         " (the SystemC run sizes them)");
    check_output_file(path, "--write-depths");
}

// An output option the run would silently not write is an error, before anything runs.
void check_outputs_are_written(const RunCliOptions& o) {
    const auto& r = o.run;
    auto refuse = [](const std::string& option, const std::string& value, const std::string& why) {
        throw InputError(option + " " + value + ": " + why);
    };
    for (const auto* opt : {&o.sweep_csv, &o.sweep_svg})
        if (!opt->empty() && r.precision_sweep.empty())
            refuse(opt == &o.sweep_csv ? "--sweep-csv" : "--sweep-svg", *opt,
                   "writes the precision sweep, and no --sweep-precision was given");
    if (!o.vcd.empty() && (r.functional || r.float_only))
        refuse("--vcd", o.vcd,
               std::string("traces the SystemC run, and a ") + (r.functional ? "--functional" : "--float") +
                   " run has none; drop " + (r.functional ? "--functional" : "--float"));
    if (!o.html.empty() && r.float_only)
        refuse("--html", o.html, "draws the fixed-point pipeline, and a --float run has none; drop --float");
    if (!o.html.empty()) check_output_file(o.html, "--html");
    if (!o.vcd.empty()) check_output_file(o.vcd, "--vcd");  // before the SystemC run, not after it
    if (r.vcd_clock && o.vcd.empty()) throw InputError("--vcd-clock: adds a clock to the --vcd trace, and no --vcd was given");
    if (!o.dump_dir.empty() && r.float_only)
        refuse("--dump-dir", o.dump_dir, "dumps the fixed-point streams, and a --float run has none; drop --float");
    if (!o.confusion.empty() && r.synthetic)
        refuse("--confusion", o.confusion, "needs labelled clouds, and --synthetic clouds have no labels; give --data");
}

int write_float_reference(const RunCliOptions& o, const session::FloatReferenceRun& f) {
    nlohmann::json j = {{"schema", "hls4pc-sim/run/1"}, {"mode", "float"}, {"model", f.model},
                        {"weights", f.weights}, {"data", f.data_source}};
    std::cout << "model " << f.model << ", float reference only (" << f.predicted.size() << " clouds, " << f.seconds
              << " s)\n  weights: " << f.weights << "\n";
    if (f.metrics) {
        const auto& m = *f.metrics;
        std::cout << "  OA " << 100 * m.oa() << "%  mA " << 100 * m.ma() << "%  (" << m.correct << "/" << m.samples
                  << ")\n";
        j["accuracy"] = {{"oa", m.oa()}, {"ma", m.ma()}, {"samples", m.samples}, {"correct", m.correct}};
        j["accuracy"]["per_class"] = nlohmann::json::array();
        for (const auto& c : m.per_class)
            j["accuracy"]["per_class"].push_back({{"name", c.name}, {"correct", c.correct}, {"total", c.total}});
        if (!o.confusion.empty()) write_text_file(o.confusion, m.confusion_csv());
    }
    j["frames"] = nlohmann::json::array();
    for (std::size_t i = 0; i < f.predicted.size(); ++i) {
        nlohmann::json frame = {{"index", i}, {"predicted", f.predicted[i]}};
        if (i < f.labels.size()) frame["label"] = f.labels[i];
        j["frames"].push_back(frame);
    }
    if (!o.report.empty()) write_text_file(o.report, j.dump(2) + "\n");
    return 0;
}

int run_pipeline(RunCliOptions o) {
    o.run.vcd = !o.vcd.empty();
    o.run.size_depths = !o.write_depths.empty();
    // Checked before the run, written at the end: a run never dies after minutes on a bad
    // directory.
    check_outputs_are_written(o);
    check_write_depths(o);
    std::optional<StagedDirectory> dump;
    std::optional<check::DumpWriter> dump_writer;  // writes each stream as the run hands it over
    if (!o.dump_dir.empty() && !o.run.float_only) {
        dump.emplace(o.dump_dir, check::kDumpManifest, "--dump-dir");
        o.run.stream_sink = [&](const graph::Graph& g, std::uint64_t frames, const std::string& source) {
            check::DumpWriter& w = dump_writer.emplace(*dump, g, frames, source);
            w.set_stage_cycles(session::stage_cycles(g));
            return &w;
        };
    }
    const session::RunResult r = session::run_session(o.run);
    if (r.float_reference) return write_float_reference(o, *r.float_reference);

    const report::RunSummary& s = r.summary;
    if (!o.confusion.empty() && r.evaluation && !s.labels.empty())
        write_text_file(o.confusion, r.evaluation->fixed_metrics.confusion_csv());
    if (dump_writer) dump_writer->finish();
    if (r.vcd) r.vcd->write(o.vcd);
    const auto& sweep = r.precision_sweep;
    if (!sweep.empty()) {
        if (!o.sweep_csv.empty()) write_text_file(o.sweep_csv, report::sweep_csv(sweep));
        if (!o.sweep_svg.empty())
            write_text_file(o.sweep_svg,
                            report::sweep_svg(sweep, r.evaluation->has_float ? r.evaluation->float_metrics.oa() : -1,
                                              r.graph->model_name + ": accuracy against model size",
                                              r.evaluation->fixed.size()));
    }
    if (!o.report.empty() || !o.html.empty()) {
        nlohmann::json j = report::run_report_json(s);
        j["resources"] = report::resources_json(r.resources);
        if (!sweep.empty()) {
            j["precision_sweep"] = nlohmann::json::array();
            for (const auto& row : sweep)
                j["precision_sweep"].push_back({{"precision", row.precision}, {"weight_bits", row.weight_bits},
                                                {"act_bits", row.act_bits}, {"model_kib", row.model_kib},
                                                {"oa", row.oa}, {"ma", row.ma},
                                                {"agreement_fixed_float", row.agreement ? nlohmann::json(*row.agreement)
                                                                                        : nlohmann::json(nullptr)}});
        }
        if (!o.report.empty()) write_text_file(o.report, j.dump(2) + "\n");
        if (!o.html.empty()) write_text_file(o.html, report::html_report(j));
    }
    if (!o.write_depths.empty()) write_text_file(o.write_depths, fifo_depths_config_yaml(o.run, r));
    if (dump) dump->commit();
    report::print_run_report(std::cout, s);
    report::print_resources(std::cout, r.resources, false);
    report::print_library_compat(std::cout, *r.graph, check::library_compatibility(*r.graph));
    if (!sweep.empty()) {
        std::cout << "\n";
        report::print_sweep(std::cout, sweep);
    }
    if (!o.write_depths.empty())
        std::cout << "FIFO depths written to " << o.write_depths << " ("
                  << r.sized_depths->kind << "; run --hw "
                  << o.write_depths << ")\n";
    return 0;
}

}  // namespace

void add_run_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<RunCliOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "run", "run the accelerator: accuracy on a data set (fixed point vs float) and SystemC timing and bits");
    add_pipeline_options(cmd, o->run.pipeline);
    cmd->add_option("--data", o->run.data,
                    "HDF5 data (a .h5 file, list file, directory or glob; docs/data.md); default: the bundled "
                    "data/procedural40");
    cmd->add_flag("--synthetic", o->run.synthetic, "synthetic clouds instead of a data set (no labels)");
    CLI::Option* frames =
        cmd->add_option("--frames", o->run.frames,
                        "clouds simulated in SystemC, back to back (the first of the data; with --sweep-precision "
                        "none unless given)")
            ->check(CLI::Range(1, 1 << 20))
            ->capture_default_str();
    cmd->add_option("--limit", o->run.limit, "use only N clouds of the data set (which: --pick; 0: all)")
        ->capture_default_str();
    cmd->add_option("--pick", o->run.pick,
                    "which clouds --limit takes: first (the first N; the real test files are sorted by class), "
                    "stride (evenly spread), random (seeded by --pick-seed) or balanced (the classes in turn)")
        ->capture_default_str();
    cmd->add_option("--pick-seed", o->run.pick_seed, "seed of --pick random")->capture_default_str();
    cmd->add_option("--selection", o->run.selection, "points of a cloud: first (the first N) or random (a seeded subsample)")
        ->capture_default_str();
    cmd->add_option("--subsample-seed", o->run.subsample_seed, "seed of --selection random")->capture_default_str();
    cmd->add_option("--data-seed", o->run.data_seed, "seed of the synthetic clouds")->capture_default_str();
    cmd->add_flag("--functional", o->run.functional, "bit-exact outputs only, no SystemC timing (fast)");
    cmd->add_flag("--float", o->run.float_only, "the float reference alone (e.g. the authors' Elite weights)");
    cmd->add_flag("--no-float", o->run.no_float, "skip the float reference beside the fixed-point run");
    cmd->add_flag("--with-float", o->run.with_float, "with --functional: run the float reference beside it too");
    cmd->add_option("--precision", o->run.precision, "re-quantize the float weights and activations to W/A bits, e.g. 6/6");
    cmd->add_option("--sweep-precision", o->run.precision_sweep, "run every W/A of this list (default list: " + std::string(kDefaultSweep) + ")")
        ->expected(0, 1)
        ->default_str(kDefaultSweep);
    cmd->add_option("--sweep-csv", o->sweep_csv, "write the precision sweep as CSV");
    cmd->add_option("--sweep-svg", o->sweep_svg, "write the precision sweep as an SVG chart");
    cmd->add_option("--confusion", o->confusion, "write the confusion matrix as CSV");
    cmd->add_option("--compare-frames", o->run.compare_frames, "frames for the per-layer fixed-vs-float errors")
        ->capture_default_str();
    cmd->add_option("--threads", o->run.threads, "worker threads of the accuracy run (default: one a core)")
        ->check(CLI::Range(1, 256));
    cmd->add_option("--report", o->report, "write the JSON report (docs/run-report.md) to this file");
    cmd->add_option("--html", o->html,
                    "write the report as one self-contained HTML page: dataflow graph, stages over time, fullest "
                    "FIFOs, resources, accuracy (docs/html-report.md)");
    cmd->add_option("--dump-dir", o->dump_dir, "write every stream of the first --frames frames as hex dumps: DIR/<frame>/<index>_<stage>_<port>.hex "
                    "and DIR/manifest.json (docs/crosscheck.md)");
    cmd->add_option("--vcd", o->vcd, "write FIFO occupancy and stage states as a VCD trace (docs/pipeline.md)");
    cmd->add_flag("--vcd-clock", o->run.vcd_clock,
                  "with --vcd: a clk variable too (two value changes a cycle: a far larger trace)");
    cmd->add_flag("!--no-fifo-search", o->run.fifo_search, "skip the search for each FIFO's smallest depth");
    cmd->add_option("--write-depths", o->write_depths,
                    "write FIFO depths that keep the SystemC run's throughput all at once as a hw config (base: "
                    "--hw, fifo.depths: the min depths, reduced together; the run's depths with --no-fifo-search); "
                    "docs/pipeline.md");
    cmd->add_option("--max-cycles", o->run.max_cycles, "stop the simulation after this many cycles (0: automatic)")
        ->check(CLI::Range(std::uint64_t(0), std::uint64_t(1) << 50))
        ->capture_default_str();
    cmd->callback([o, frames, &run] {
        o->run.frames_given = frames->count() > 0;
        run = [o] { return run_pipeline(*o); };
    });
}

}  // namespace hls4pc::app
