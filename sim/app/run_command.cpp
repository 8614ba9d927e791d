// `hls4pc-sim run`: the accelerator on a data set or synthetic clouds — accuracy of the
// fixed-point pipeline against the float reference (all clouds, functional path, all
// cores), and SystemC timing and bits of the first frames (docs/pipeline.md,
// docs/accuracy.md).
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "accuracy/evaluation.hpp"
#include "accuracy/precision.hpp"
#include "app/command.hpp"
#include "app/pipeline_options.hpp"
#include "app/run_outputs.hpp"
#include "check/dump_directory.hpp"
#include "functional/functional_run.hpp"
#include "io/dataset.hpp"
#include "io/synthetic_clouds.hpp"
#include "reference/float_model.hpp"
#include "report/accuracy_report.hpp"
#include "report/run_report.hpp"
#include "systemc/fifo_sizing.hpp"
#include "systemc/pipeline_sim.hpp"
#include "timing/estimate.hpp"
#include "trace/vcd_writer.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/progress_bar.hpp"

namespace hls4pc::app {

namespace {

const char* kDefaultSweep = "4/4,6/6,8/4,8/8,16/16";

struct RunOptions {
    PipelineOptions pipeline;
    std::uint64_t frames = 3;
    std::string data;
    bool synthetic = false;
    std::uint64_t data_seed = 7;
    std::size_t limit = 0;
    std::string selection = "first";
    std::uint64_t subsample_seed = 0;
    bool functional = false;
    int threads = (int)std::max(1u, std::thread::hardware_concurrency());
    std::string report, dump_dir, vcd, confusion;
    bool fifo_search = true;
    std::uint64_t max_cycles = 0;
    std::string precision;
    std::string sweep;  // "" = no sweep
    std::string sweep_csv, sweep_svg;
    bool float_only = false, no_float = false, with_float = false;
    std::size_t compare_frames = 4;
};

// The bundled default: the procedural data set and the weights trained on it, for the
// default model.
void apply_defaults(RunOptions& o, const Pipeline& p) {
    if (!o.data.empty() || o.synthetic) return;
    if (!std::filesystem::exists(bundled_path("data/procedural40/test_files.txt"))) return;
    o.data = bundled_path("data/procedural40");
    spdlog::info("data: the bundled procedural data set ({}); --synthetic for synthetic clouds", o.data);
}

accuracy::LabelledClouds load_data(const RunOptions& o, const Pipeline& p) {
    accuracy::LabelledClouds d;
    if (o.data.empty()) {
        // Synthetic clouds: quantized later like any data; no labels.
        d.clouds = io::synthetic_float_clouds(o.frames, p.model.points, o.data_seed);
        return d;
    }
    io::DatasetOptions dopt;
    dopt.points = p.model.points;
    dopt.selection = o.selection;
    dopt.seed = o.subsample_seed;
    dopt.limit = o.limit;
    dopt.classes = p.model.classes;
    io::Dataset ds = io::load_dataset(o.data, dopt);
    d.clouds = std::move(ds.clouds);
    d.labels = std::move(ds.labels);
    d.class_names = std::move(ds.class_names);
    d.class_names.resize((std::size_t)p.model.classes);
    return d;
}

std::string data_description(const RunOptions& o, const accuracy::LabelledClouds& d) {
    if (o.data.empty())
        return "synthetic: " + std::to_string(d.clouds.size()) + " clouds uniform in the unit ball (seed " +
               std::to_string(o.data_seed) + ")";
    return std::to_string(d.clouds.size()) + " clouds from " + o.data + " (" + o.selection + " points)";
}

bool has_float_weights(const io::WeightsFile& w) {
    for (const auto& [name, l] : w.layers)
        if (l.weight_float.empty()) return false;
    return !w.layers.empty();
}

// The float weights the reference runs: the file's float originals, else the graph's own
// weights dequantized.
io::WeightsFile reference_weights(const Pipeline& p, const graph::Graph* g) {
    if (p.weights && has_float_weights(*p.weights)) return *p.weights;
    if (!g) throw InputError("--float needs a weights file with float weights (weight_float)");
    return accuracy::dequantized_weights(*g);
}

int run_float_only(const RunOptions& o, const Pipeline& p, const accuracy::LabelledClouds& d) {
    const io::WeightsFile w = reference_weights(p, nullptr);
    reference::FloatOptions fo;
    fo.lfsr = p.hw.lfsr;
    const reference::FloatModel fm(p.model, w, fo);
    std::vector<std::int64_t> predicted;
    ProgressBar bar("float reference", d.clouds.size());
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < d.clouds.size(); ++i) {
        predicted.push_back(fm.run(d.clouds[i]).predicted);
        bar.update(i + 1);
    }
    bar.finish();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json j = {{"schema", "hls4pc-sim/run/1"}, {"mode", "float"}, {"model", p.model.name},
                        {"weights", w.file.empty() ? w.source : w.file}, {"data", data_description(o, d)}};
    std::cout << "model " << p.model.name << ", float reference only (" << d.clouds.size() << " clouds, " << secs
              << " s)\n  weights: " << (w.file.empty() ? w.source : w.file) << "\n";
    if (!d.labels.empty()) {
        const auto m = accuracy::classification_metrics(d.labels, predicted, d.class_names);
        std::cout << "  OA " << 100 * m.oa() << "%  mA " << 100 * m.ma() << "%  (" << m.correct << "/" << m.samples
                  << ")\n";
        j["accuracy"] = {{"oa", m.oa()}, {"ma", m.ma()}, {"samples", m.samples}, {"correct", m.correct}};
        j["accuracy"]["per_class"] = nlohmann::json::array();
        for (const auto& c : m.per_class)
            j["accuracy"]["per_class"].push_back({{"name", c.name}, {"correct", c.correct}, {"total", c.total}});
        if (!o.confusion.empty()) write_text_file(o.confusion, m.confusion_csv());
    }
    j["frames"] = nlohmann::json::array();
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        nlohmann::json f = {{"index", i}, {"predicted", predicted[i]}};
        if (i < d.labels.size()) f["label"] = d.labels[i];
        j["frames"].push_back(f);
    }
    if (!o.report.empty()) write_text_file(o.report, j.dump(2) + "\n");
    return 0;
}

std::vector<report::SweepRow> run_sweep(const RunOptions& o, const Pipeline& p, const accuracy::LabelledClouds& d,
                                        const io::WeightsFile& floats, const accuracy::Evaluation& base) {
    const auto precisions = accuracy::parse_precision_list(o.sweep, "--sweep-precision");
    std::vector<std::vector<float>> calib(d.clouds.begin(), d.clouds.begin() + std::min<std::size_t>(16, d.clouds.size()));
    const auto cal = accuracy::calibrate(p.model, floats, calib, p.hw.lfsr);
    std::vector<report::SweepRow> rows;
    for (const auto& pr : precisions) {
        const io::WeightsFile wq = accuracy::requantize(p.model, floats, pr, cal);
        const graph::Graph g = build_graph(p, o.pipeline, &wq);
        accuracy::EvaluationOptions eo;
        eo.threads = o.threads;
        eo.with_float = false;
        const auto e = accuracy::evaluate(g, p.model, wq, d, eo);
        report::SweepRow r;
        r.precision = pr.label();
        r.weight_bits = pr.weight_bits;
        r.act_bits = pr.act_bits;
        r.model_kib = accuracy::model_bits(wq) / 8 / 1024;
        r.oa = e.fixed_metrics.oa();
        r.ma = e.fixed_metrics.ma();
        std::size_t agree = 0;
        for (std::size_t i = 0; i < e.fixed_predicted.size() && i < base.float_predicted.size(); ++i)
            agree += e.fixed_predicted[i] == base.float_predicted[i];
        r.agreement = e.fixed_predicted.empty() ? 0 : (double)agree / (double)e.fixed_predicted.size();
        spdlog::info("precision {}: OA {:.2f}%", r.precision, 100 * r.oa);
        rows.push_back(r);
    }
    return rows;
}

int run_pipeline(RunOptions o) {
    const auto t0 = std::chrono::steady_clock::now();
    if (o.frames < 1) throw_bad_value("--frames", std::to_string(o.frames), "at least 1");
    if (o.selection != "first" && o.selection != "random")
        throw_bad_value("--selection", o.selection, "first or random");
    Pipeline p = load_pipeline(o.pipeline);
    apply_defaults(o, p);
    if (o.data == bundled_path("data/procedural40")) use_bundled_weights(p);
    const accuracy::LabelledClouds d = load_data(o, p);
    if (o.float_only) return run_float_only(o, p, d);

    // --precision: the float originals re-quantized (calibrated on the first clouds).
    std::optional<io::WeightsFile> requantized;
    if (!o.precision.empty()) {
        const auto pr = accuracy::parse_precision(o.precision, "--precision");
        if (!p.weights || !has_float_weights(*p.weights))
            throw InputError("--precision " + o.precision + ": needs --weights with float weights (weight_float)");
        std::vector<std::vector<float>> calib(d.clouds.begin(),
                                              d.clouds.begin() + std::min<std::size_t>(16, d.clouds.size()));
        requantized = accuracy::requantize(p.model, *p.weights, pr, accuracy::calibrate(p.model, *p.weights, calib, p.hw.lfsr));
    }
    const graph::Graph g = build_graph(p, o.pipeline, requantized ? &*requantized : nullptr);
    // Checked now, written at the end: a run never dies after minutes on a bad directory.
    std::optional<StagedDirectory> dump;
    if (!o.dump_dir.empty()) dump.emplace(o.dump_dir, check::kDumpManifest, "--dump-dir");
    report::RunSummary s;
    s.graph = &g;
    s.estimate = timing::estimate(g);
    s.data_source = data_description(o, d);
    s.labels.assign(d.labels.begin(), d.labels.end());

    // Accuracy: every cloud through the functional path, the float reference beside it.
    accuracy::Evaluation evaluation;
    io::WeightsFile floats;
    const bool accuracy_run = !o.data.empty();
    if (accuracy_run) {
        floats = requantized ? *requantized : reference_weights(p, &g);
        accuracy::EvaluationOptions eo;
        eo.threads = o.threads;
        // --functional is the fast bit-exact path: the float reference (as costly as the
        // fixed-point run) only on request there.
        eo.with_float = o.functional ? o.with_float && !o.no_float : !o.no_float;
        eo.compare_frames = o.compare_frames;
        eo.lfsr = p.hw.lfsr;
        evaluation = accuracy::evaluate(g, p.model, floats, d, eo);
        s.evaluation = &evaluation;
        if (!o.confusion.empty() && !d.labels.empty())
            write_text_file(o.confusion, evaluation.fixed_metrics.confusion_csv());
    }
    const std::size_t timed = std::min<std::size_t>(o.frames, d.clouds.size());
    std::vector<std::vector<float>> timed_clouds(d.clouds.begin(), d.clouds.begin() + timed);
    std::uint64_t ignored = 0;
    const auto frames = accuracy::quantize_clouds(timed_clouds, g.point_format, &ignored);
    std::vector<std::uint64_t> fifo_depths = s.estimate.fifo_depths;
    if (o.functional) {
        s.mode = "functional";
        s.functional = accuracy_run ? evaluation.fixed : functional::run_functional(g, frames, o.threads);
        if (dump) {
            std::vector<std::vector<kernels::Frame>> streams(frames.size());
            functional::FunctionalPipeline pipeline(g);
            for (std::size_t f = 0; f < frames.size(); ++f) pipeline.run_frame(frames[f], &streams[f]);
            check::write_dump_directory(*dump, g, streams, "functional");
        }
        s.fifo_sizing = "no FIFOs in a functional run";
    } else {
        s.mode = "systemc";
        const std::vector<std::uint64_t> depths = systemc::resolve_depths(g);
        fifo_depths = depths;
        std::unique_ptr<trace::VcdWriter> vcd;
        if (!o.vcd.empty()) vcd = std::make_unique<trace::VcdWriter>((std::uint64_t)(1e6 / g.clock_mhz + 0.5));
        systemc::SimOptions so;
        so.frames = timed;
        so.clouds = &frames;
        so.vcd = vcd.get();
        so.capture_frames = dump ? timed : 0;
        so.max_cycles = o.max_cycles ? o.max_cycles
                                     : 20 * (s.estimate.latency_cycles + timed * s.estimate.cycles_per_frame) + 1000000;
        spdlog::info("simulating {} frames in SystemC", timed);
        systemc::SimResult r = systemc::simulate(g, depths, so);
        if (!r.completed) throw InputError(r.diagnosis);
        if (accuracy_run)
            for (std::size_t f = 0; f < timed; ++f)
                if (r.frames[f].scores != evaluation.fixed[f].scores)
                    throw std::logic_error("frame " + std::to_string(f) +
                                           ": the SystemC run and the functional path disagree (a simulator bug)");
        s.fifo_sizing = "auto depths: occupancy reached in a 2-frame timing-only run with those FIFOs unbounded.";
        if (o.fifo_search) {
            std::optional<ProgressBar> bar;
            const auto search = systemc::search_min_depths(g, depths, 3, [&](std::size_t done, std::size_t n) {
                if (!bar) bar.emplace("sizing FIFOs", n, "FIFOs");
                bar->update(done);
            });
            for (std::size_t i = 0; i < r.fifos.size(); ++i) r.fifos[i].min_depth = search.min_depth[i];
            s.fifo_sizing += " min depth: " + search.method + ".";
        } else {
            s.fifo_sizing += " min depth: not searched (--no-fifo-search).";
        }
        if (dump) check::write_dump_directory(*dump, g, r.captured_streams, "systemc");
        if (vcd) vcd->write(o.vcd);
        s.sim = std::move(r);
    }
    std::vector<report::SweepRow> sweep;
    if (!o.sweep.empty()) {
        if (!accuracy_run) throw InputError("--sweep-precision needs --data (a labelled data set)");
        if (!p.weights || !has_float_weights(*p.weights))
            throw InputError("--sweep-precision needs --weights with float weights (weight_float)");
        sweep = run_sweep(o, p, d, *p.weights, evaluation);
        if (!o.sweep_csv.empty()) write_text_file(o.sweep_csv, report::sweep_csv(sweep));
        if (!o.sweep_svg.empty())
            write_text_file(o.sweep_svg, report::sweep_svg(sweep, evaluation.has_float ? evaluation.float_metrics.oa() : -1,
                                                           p.model.name + ": accuracy against model size"));
    }
    const double sps = s.sim ? g.clock_mhz * 1e6 / s.sim->cycles_per_frame() : s.estimate.samples_per_second();
    const auto res = resource_report(o.pipeline, g, fifo_depths, sps);
    s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!o.report.empty()) {
        nlohmann::json j = report::run_report_json(s);
        j["resources"] = report::resources_json(res);
        if (!sweep.empty()) {
            j["precision_sweep"] = nlohmann::json::array();
            for (const auto& r : sweep)
                j["precision_sweep"].push_back({{"precision", r.precision}, {"weight_bits", r.weight_bits},
                                                {"act_bits", r.act_bits}, {"model_kib", r.model_kib}, {"oa", r.oa},
                                                {"ma", r.ma}, {"agreement_fixed_float", r.agreement}});
        }
        write_text_file(o.report, j.dump(2) + "\n");
    }
    if (dump) dump->commit();
    report::print_run_report(std::cout, s);
    report::print_resources(std::cout, res, false);
    if (!sweep.empty()) report::print_sweep(std::cout, sweep);
    return 0;
}

}  // namespace

void add_run_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<RunOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "run", "run the accelerator: accuracy on a data set (fixed point vs float) and SystemC timing and bits");
    add_pipeline_options(cmd, o->pipeline);
    cmd->add_option("--data", o->data,
                    "HDF5 data (a .h5 file, list file, directory or glob; docs/data.md); default: the bundled "
                    "data/procedural40");
    cmd->add_flag("--synthetic", o->synthetic, "synthetic clouds instead of a data set (no labels)");
    cmd->add_option("--frames", o->frames, "clouds simulated in SystemC, back to back (the first of the data)")
        ->check(CLI::Range(1, 1 << 20));
    cmd->add_option("--limit", o->limit, "use only the first N clouds of the data set");
    cmd->add_option("--selection", o->selection, "points of a cloud: first (the first N) or random (a seeded subsample)");
    cmd->add_option("--subsample-seed", o->subsample_seed, "seed of --selection random");
    cmd->add_option("--data-seed", o->data_seed, "seed of the synthetic clouds");
    cmd->add_flag("--functional", o->functional, "bit-exact outputs only, no SystemC timing (fast)");
    cmd->add_flag("--float", o->float_only, "the float reference alone (e.g. the authors' Elite weights)");
    cmd->add_flag("--no-float", o->no_float, "skip the float reference beside the fixed-point run");
    cmd->add_flag("--with-float", o->with_float, "with --functional: run the float reference beside it too");
    cmd->add_option("--precision", o->precision, "re-quantize the float weights and activations to W/A bits, e.g. 6/6");
    cmd->add_option("--sweep-precision", o->sweep, "run every W/A of this list (default list: " + std::string(kDefaultSweep) + ")")
        ->expected(0, 1)
        ->default_str(kDefaultSweep);
    cmd->add_option("--sweep-csv", o->sweep_csv, "write the precision sweep as CSV");
    cmd->add_option("--sweep-svg", o->sweep_svg, "write the precision sweep as an SVG chart");
    cmd->add_option("--confusion", o->confusion, "write the confusion matrix as CSV");
    cmd->add_option("--compare-frames", o->compare_frames, "frames for the per-layer fixed-vs-float errors");
    cmd->add_option("--threads", o->threads, "worker threads of the accuracy run")->check(CLI::Range(1, 256));
    cmd->add_option("--report", o->report, "write the JSON report (docs/run-report.md) to this file");
    cmd->add_option("--dump-dir", o->dump_dir, "write every stream of the first --frames frames as hex dumps: DIR/<frame>/<index>_<stage>_<port>.hex "
                    "and DIR/manifest.json (docs/crosscheck.md)");
    cmd->add_option("--vcd", o->vcd, "write FIFO occupancy and stage states as a VCD trace");
    cmd->add_flag("!--no-fifo-search", o->fifo_search, "skip the search for each FIFO's smallest depth");
    cmd->add_option("--max-cycles", o->max_cycles, "stop the simulation after this many cycles (0: automatic)")
        ->check(CLI::Range(std::uint64_t(0), std::uint64_t(1) << 50));
    cmd->callback([o, &run] {
        run = [o] { return run_pipeline(*o); };
    });
}

}  // namespace hls4pc::app
