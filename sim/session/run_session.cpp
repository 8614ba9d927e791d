#include "session/run_session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "accuracy/precision.hpp"
#include "functional/functional_run.hpp"
#include "io/cloud_pick.hpp"
#include "io/dataset.hpp"
#include "io/synthetic_clouds.hpp"
#include "reference/float_model.hpp"
#include "systemc/fifo_sizing.hpp"
#include "systemc/pipeline_sim.hpp"
#include "timing/estimate.hpp"
#include "util/error.hpp"
#include "util/progress_bar.hpp"

namespace hls4pc::session {

namespace {

// The bundled default: the procedural data set and the weights trained on it, for the
// default model.
void apply_defaults(RunOptions& o) {
    if (!o.data.empty() || o.synthetic) return;
    if (!std::filesystem::exists(bundled_path("data/procedural40/test_files.txt"))) return;
    o.data = bundled_path("data/procedural40");
    spdlog::info("data: the bundled procedural data set ({}); --synthetic for synthetic clouds", o.data);
}

accuracy::LabelledClouds load_data(const RunOptions& o, const Pipeline& p) {
    accuracy::LabelledClouds d;
    if (o.data.empty()) {
        // Synthetic clouds: quantized like any data before they enter the pipeline; no labels.
        d.clouds = io::synthetic_float_clouds(o.frames, p.model.points, o.data_seed);
        return d;
    }
    const io::CloudPick pick = io::parse_cloud_pick(o.pick);
    io::DatasetOptions dopt;
    dopt.points = p.model.points;
    dopt.selection = o.selection;
    dopt.seed = o.subsample_seed;
    dopt.limit = pick == io::CloudPick::First ? o.limit : 0;  // the others choose among all
    dopt.classes = p.model.classes;
    io::Dataset ds = io::load_dataset(o.data, dopt);
    for (const auto& n : ds.notes) spdlog::info("{}", n);
    d.clouds = std::move(ds.clouds);
    d.labels = std::move(ds.labels);
    if (pick != io::CloudPick::First) {
        const auto keep = io::pick_clouds(d.labels, o.limit, pick, o.pick_seed);
        d.total_clouds = d.clouds.size();
        std::vector<std::vector<float>> clouds;
        std::vector<int> labels;
        for (std::size_t i : keep) {
            clouds.push_back(std::move(d.clouds[i]));
            labels.push_back(d.labels[i]);
        }
        d.clouds = std::move(clouds);
        d.labels = std::move(labels);
    }
    d.class_names = std::move(ds.class_names);
    d.class_names.resize((std::size_t)p.model.classes);
    return d;
}

std::string data_description(const RunOptions& o, const accuracy::LabelledClouds& d) {
    if (o.data.empty())
        return "synthetic: " + std::to_string(d.clouds.size()) + " clouds uniform in the unit ball (seed " +
               std::to_string(o.data_seed) + ")";
    std::string picked;
    if (d.total_clouds)
        picked = ", --pick " + o.pick + " of " + std::to_string(d.total_clouds) +
                 (o.pick == "random" ? " (seed " + std::to_string(o.pick_seed) + ")" : "");
    return std::to_string(d.clouds.size()) + " clouds from " + o.data + " (" + o.selection + " points" + picked + ")";
}

bool has_float_weights(const io::WeightsFile& w) {
    for (const auto& [name, l] : w.layers)
        if (l.weight_float.empty()) return false;
    return !w.layers.empty();
}

// The float weights the reference runs: the file's float originals (not copied: a copy of
// the default weights costs 40 ms of a run's start), else the graph's own weights
// dequantized, kept in *made.
const io::WeightsFile& reference_weights(const Pipeline& p, const graph::Graph* g,
                                         std::optional<io::WeightsFile>& made) {
    if (p.weights && has_float_weights(*p.weights)) return *p.weights;
    if (!g) throw InputError("--float needs a weights file with float weights (weight_float)");
    made = accuracy::dequantized_weights(*g);
    return *made;
}

// The first clouds, which calibrate a re-quantization.
std::vector<std::vector<float>> calibration_clouds(const accuracy::LabelledClouds& d) {
    return {d.clouds.begin(), d.clouds.begin() + std::min<std::size_t>(16, d.clouds.size())};
}

FloatReferenceRun run_float_only(const RunOptions& o, const Pipeline& p, const accuracy::LabelledClouds& d) {
    std::optional<io::WeightsFile> made;
    const io::WeightsFile& w = reference_weights(p, nullptr, made);
    reference::FloatOptions fo;
    fo.lfsr = p.hw.lfsr;
    const reference::FloatModel fm(p.model, w, fo);
    FloatReferenceRun f;
    f.model = p.model.name;
    f.weights = w.file.empty() ? w.source : w.file;
    f.data_source = data_description(o, d);
    f.labels = d.labels;
    ProgressBar bar("float reference", d.clouds.size());
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < d.clouds.size(); ++i) {
        f.predicted.push_back(fm.run(d.clouds[i]).predicted);
        bar.update(i + 1);
    }
    bar.finish();
    f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!d.labels.empty()) f.metrics = accuracy::classification_metrics(d.labels, f.predicted, d.class_names);
    return f;
}

std::vector<report::SweepRow> run_sweep(const RunOptions& o, const Pipeline& p, const accuracy::LabelledClouds& d,
                                        const io::WeightsFile& floats, const accuracy::Evaluation& base) {
    const auto precisions = accuracy::parse_precision_list(o.precision_sweep, "--sweep-precision");
    const auto cal = accuracy::calibrate(p.model, floats, calibration_clouds(d), p.hw.lfsr);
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
        if (!base.float_predicted.empty() && !e.fixed_predicted.empty()) {
            std::size_t agree = 0;
            for (std::size_t i = 0; i < e.fixed_predicted.size() && i < base.float_predicted.size(); ++i)
                agree += e.fixed_predicted[i] == base.float_predicted[i];
            r.agreement = (double)agree / (double)e.fixed_predicted.size();
        }
        spdlog::info("precision {}: OA {:.2f}%", r.precision, 100 * r.oa);
        rows.push_back(r);
    }
    return rows;
}

// The SystemC run of the timed frames into `result` (summary.sim, streams, vcd); returns
// the FIFO depths it ran with.
std::vector<std::uint64_t> simulate_frames(const RunOptions& o, const graph::Graph& g,
                                           const std::vector<kernels::Frame>& frames,
                                           const accuracy::Evaluation* evaluation, RunResult& result) {
    report::RunSummary& s = result.summary;
    s.mode = "systemc";
    const std::vector<std::uint64_t> depths = systemc::resolve_depths(g);
    if (o.vcd) result.vcd = std::make_unique<trace::VcdWriter>(g.clock_mhz, o.vcd_clock);
    systemc::SimOptions so;
    so.frames = frames.size();
    so.clouds = &frames;
    so.vcd = result.vcd.get();
    so.stream_sink = o.stream_sink ? o.stream_sink(g, frames.size(), "systemc") : nullptr;
    so.stream_frames = frames.size();
    so.max_cycles = o.max_cycles ? o.max_cycles
                                 : 20 * (s.estimate.latency_cycles + frames.size() * s.estimate.cycles_per_frame) +
                                       1000000;
    spdlog::info("simulating {} frames in SystemC", frames.size());
    systemc::SimResult r = systemc::simulate(g, depths, so);
    if (!r.completed) throw InputError(r.diagnosis);
    if (evaluation)
        for (std::size_t f = 0; f < frames.size(); ++f)
            if (r.frames[f].scores != evaluation->fixed[f].scores)
                throw std::logic_error("frame " + std::to_string(f) +
                                       ": the SystemC run and the functional path disagree (a simulator bug)");
    s.fifo_sizing = "auto depths: occupancy reached in a 2-frame timing-only run with those FIFOs unbounded.";
    SizedFifoDepths sized{depths, "the run's depths", ""};
    if (o.fifo_search) {
        std::optional<ProgressBar> bar;
        const auto search = systemc::search_min_depths(g, depths, 3, [&](std::size_t done, std::size_t n) {
            if (!bar) bar.emplace("sizing FIFOs", n, "FIFOs");
            bar->update(done);
        });
        for (std::size_t i = 0; i < r.fifos.size(); ++i) r.fifos[i].min_depth = search.min_depth[i];
        s.fifo_sizing += " min depth: " + search.method + ".";
        if (o.size_depths) {
            std::optional<ProgressBar> joint_bar;
            const auto joint = systemc::joint_min_depths(g, depths, search, 3, [&](std::size_t done, std::size_t n) {
                if (!joint_bar) joint_bar.emplace("FIFOs together", n, "FIFOs");
                joint_bar->update(done);
            });
            sized.words = joint.words;
            const bool reduced = joint.words != depths;
            sized.kind = joint.minima ? "the min depths" : reduced ? "jointly reduced depths" : "the run's depths";
            sized.origin = joint.method + " (the min depths: " + search.method + ")";
        }
    } else {
        s.fifo_sizing += " min depth: not searched (--no-fifo-search).";
        const bool any_auto = std::any_of(g.channels.begin(), g.channels.end(), [](const auto& c) { return !c.depth; });
        sized.origin = std::string(any_auto ? "configured, or auto: the occupancy reached in a 2-frame timing-only run "
                                              "with those FIFOs unbounded"
                                            : "all configured") +
                       "; min depths not searched (--no-fifo-search)";
    }
    if (o.size_depths) result.sized_depths = std::move(sized);
    s.sim = std::move(r);
    return depths;
}

}  // namespace

RunResult run_session(RunOptions o) {
    const auto t0 = std::chrono::steady_clock::now();
    if (o.frames < 1) throw_bad_value("--frames", std::to_string(o.frames), "at least 1");
    if (o.selection != "first" && o.selection != "random")
        throw_bad_value("--selection", o.selection, "first or random");
    io::parse_cloud_pick(o.pick);  // a bad value before anything is loaded
    if (o.pick != "first" && o.limit == 0)
        throw InputError("--pick " + o.pick + ": chooses the clouds of --limit N, and no --limit was given (all clouds are used)");
    apply_defaults(o);
    // The float originals only for what uses them: the float reference (beside the fixed-point
    // run or alone) and re-quantization (--precision, --sweep-precision). Reading them is
    // about a third of a functional run's start.
    const bool with_float = o.functional ? o.with_float && !o.no_float : !o.no_float;
    // The sweep is about accuracy: its runs are functional, and SystemC frames beside them
    // only when asked for.
    const bool sweep_only = !o.precision_sweep.empty() && !o.functional && !o.frames_given && !o.vcd && !o.size_depths;
    o.pipeline.float_weights =
        o.pipeline.float_weights && (o.float_only || with_float || !o.precision.empty() || !o.precision_sweep.empty());
    Pipeline p = load_pipeline(o.pipeline);
    if (o.data == bundled_path("data/procedural40")) use_bundled_weights(p, o.pipeline.float_weights);
    if (!p.weights && !o.data.empty())
        spdlog::warn("no --weights: the network has seeded random weights (seed {}), so its accuracy on {} is "
                     "chance level and says nothing about the hardware; give --weights W.h5 (docs/weights-format.md)",
                     o.pipeline.weight_seed, o.data);
    const accuracy::LabelledClouds d = load_data(o, p);
    RunResult result;
    if (o.float_only) {
        result.float_reference = run_float_only(o, p, d);
        return result;
    }

    // --precision: the float originals re-quantized (calibrated on the first clouds).
    std::optional<io::WeightsFile> requantized;
    if (!o.precision.empty()) {
        const auto pr = accuracy::parse_precision(o.precision, "--precision");
        if (!p.weights || !has_float_weights(*p.weights))
            throw InputError("--precision " + o.precision + ": needs --weights with float weights (weight_float)");
        requantized =
            accuracy::requantize(p.model, *p.weights, pr, accuracy::calibrate(p.model, *p.weights, calibration_clouds(d), p.hw.lfsr));
    }
    result.graph = std::make_unique<const graph::Graph>(build_graph(p, o.pipeline, requantized ? &*requantized : nullptr));
    const graph::Graph& g = *result.graph;
    report::RunSummary& s = result.summary;
    s.graph = &g;
    s.estimate = timing::estimate(g);
    s.data_source = data_description(o, d);
    s.labels.assign(d.labels.begin(), d.labels.end());
    s.class_names = d.class_names;
    s.accuracy_context.published = p.model.published;
    if (p.weights) s.accuracy_context.weights_training = p.weights->source;

    // Accuracy: every cloud through the functional path, the float reference beside it.
    const bool accuracy_run = !o.data.empty();
    if (accuracy_run) {
        std::optional<io::WeightsFile> made;
        static const io::WeightsFile none;  // evaluate reads the float weights only with_float
        const io::WeightsFile& floats =
            requantized ? *requantized : with_float ? reference_weights(p, &g, made) : none;
        accuracy::EvaluationOptions eo;
        eo.threads = o.threads;
        // --functional is the fast bit-exact path: the float reference (as costly as the
        // fixed-point run) only on request there.
        eo.with_float = with_float;
        eo.compare_frames = o.compare_frames;
        eo.lfsr = p.hw.lfsr;
        result.evaluation = std::make_unique<const accuracy::Evaluation>(accuracy::evaluate(g, p.model, floats, d, eo));
        s.evaluation = result.evaluation.get();
    }
    const std::size_t timed = std::min<std::size_t>(o.frames, d.clouds.size());
    const std::vector<std::vector<float>> timed_clouds(d.clouds.begin(), d.clouds.begin() + timed);
    std::uint64_t ignored = 0;
    const auto frames = accuracy::quantize_clouds(timed_clouds, g.point_format, &ignored);
    std::vector<std::uint64_t> fifo_depths = s.estimate.fifo_depths;
    if (o.functional || sweep_only) {
        s.mode = "functional";
        if (sweep_only)
            s.no_systemc_reason = "--sweep-precision runs no SystemC frames unless asked; --frames N simulates them too";
        if (!accuracy_run)
            result.functional_frames = std::make_unique<const std::vector<functional::FrameResult>>(
                functional::run_functional(g, frames, o.threads));
        s.functional = accuracy_run ? &result.evaluation->fixed : result.functional_frames.get();
        if (graph::StreamSink* sink = o.stream_sink ? o.stream_sink(g, frames.size(), "functional") : nullptr) {
            functional::FunctionalPipeline pipeline(g);
            std::vector<kernels::Frame> streams;
            for (std::size_t f = 0; f < frames.size(); ++f) {
                pipeline.run_frame(frames[f], &streams);
                for (std::size_t c = 0; c < streams.size(); ++c) sink->stream_done(f, c, std::move(streams[c]));
            }
        }
        s.fifo_sizing = "no FIFOs in a functional run";
    } else {
        fifo_depths = simulate_frames(o, g, frames, result.evaluation.get(), result);
    }
    if (!o.precision_sweep.empty()) {
        if (!accuracy_run) throw InputError("--sweep-precision needs --data (a labelled data set)");
        if (!p.weights || !has_float_weights(*p.weights))
            throw InputError("--sweep-precision needs --weights with float weights (weight_float)");
        result.precision_sweep = run_sweep(o, p, d, *p.weights, *result.evaluation);
    }
    // One simulated frame measures a latency, not a steady state: the estimate's rate then.
    const bool steady = s.sim && s.sim->frames.size() >= 2;
    const double sps = steady ? g.clock_mhz * 1e6 / s.sim->cycles_per_frame() : s.estimate.samples_per_second();
    result.resources = resource_report(o.pipeline, g, fifo_depths, sps);
    s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace hls4pc::session
