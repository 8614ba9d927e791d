#include "accuracy/evaluation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "fixed/quantize.hpp"
#include "reference/float_model.hpp"
#include "util/progress_bar.hpp"

namespace hls4pc::accuracy {

kernels::Frame quantize_cloud(const std::vector<float>& cloud, const fx::Format& point, std::uint64_t* overflows) {
    kernels::Frame out;
    out.reserve(cloud.size());
    for (float v : cloud) out.push_back(fx::from_double((double)v, point, overflows, "point coordinate"));
    return out;
}

std::vector<kernels::Frame> quantize_clouds(const std::vector<std::vector<float>>& clouds, const fx::Format& point,
                                            std::uint64_t* overflows) {
    std::vector<kernels::Frame> out(clouds.size());
    for (std::size_t c = 0; c < clouds.size(); ++c) out[c] = quantize_cloud(clouds[c], point, overflows);
    return out;
}

io::WeightsFile dequantized_weights(const graph::Graph& g) {
    io::WeightsFile w;
    w.model = g.model_name;
    w.source = "dequantized from " + g.weights_source;
    w.point_format = g.point_format;
    for (const auto& s : g.stages) {
        const auto* c = std::get_if<kernels::MvauConfig>(&s.config);
        if (!c) continue;
        io::LayerWeights l;
        l.out_channels = c->out_channels;
        l.in_channels = c->in_channels;
        l.weight = kernels::mvau_weight_matrix(*c, *s.weights);
        l.bias = kernels::mvau_bias_vector(*c, *s.weights);
        l.weight_format = c->weight;
        l.bias_format = c->bias;
        for (auto v : l.weight) l.weight_float.push_back((float)std::ldexp((double)v, -c->weight.frac_bits()));
        for (auto v : l.bias) l.bias_float.push_back((float)std::ldexp((double)v, -c->bias.frac_bits()));
        w.layers[s.layer] = std::move(l);
    }
    return w;
}

namespace {

// Runs f(i, worker) for i in [0, n) over `threads` workers (worker in [0, threads));
// the first exception is rethrown. Results must not depend on which worker ran what.
template <class F>
void parallel_for(std::size_t n, int threads, ProgressBar* bar, F&& f) {
    std::atomic<std::size_t> next{0}, done{0};
    std::exception_ptr error;
    std::mutex m;
    auto worker = [&](int id) {
        try {
            for (std::size_t i = next++; i < n; i = next++) {
                f(i, id);
                ++done;
                if (id == 0 && bar) bar->update(done);
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(m);
            if (!error) error = std::current_exception();
            next = n;
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
    worker(0);
    for (auto& t : pool) t.join();
    if (bar) bar->update(done);
    if (error) std::rethrow_exception(error);
}

std::vector<reference::Grouping> to_reference(const std::vector<functional::Grouping>& g) {
    std::vector<reference::Grouping> r;
    for (const auto& x : g) r.push_back({x.sampled, x.neighbours});
    return r;
}

}  // namespace

Evaluation evaluate(const graph::Graph& g, const graph::ModelSpec& model, const io::WeightsFile& weights,
                    const LabelledClouds& data, const EvaluationOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    Evaluation e;
    const std::size_t n = data.clouds.size();
    e.fixed.resize(n);
    const int threads = std::max(1, std::min<int>(o.threads, (int)std::max<std::size_t>(n, 1)));
    // One pass: each cloud quantized, through the fixed-point pipeline, then the float
    // reference on its groups, which are then dropped. A run over many clouds holds their
    // scores and counters, not their points as raws nor their groups (docs/robustness.md,
    // "Memory").
    std::optional<reference::FloatModel> fm;
    std::vector<std::vector<float>> logits;
    if (o.with_float) {
        reference::FloatOptions fo;
        fo.lfsr = o.lfsr;
        fm.emplace(model, weights, fo);
        logits.resize(n);
        e.float_predicted.assign(n, -1);
    }
    {
        ProgressBar bar(fm ? "fixed point and float" : "fixed point", n);
        std::vector<std::unique_ptr<functional::FunctionalPipeline>> pipes;  // one per worker: kernels own scratch
        for (int t = 0; t < threads; ++t) pipes.push_back(std::make_unique<functional::FunctionalPipeline>(g));
        std::vector<std::uint64_t> overflows((std::size_t)threads, 0);
        parallel_for(n, threads, n > 8 ? &bar : nullptr, [&](std::size_t i, int w) {
            const kernels::Frame frame = quantize_cloud(data.clouds[i], g.point_format, &overflows[(std::size_t)w]);
            functional::FrameResult& fixed = e.fixed[i] = pipes[(std::size_t)w]->run_frame(frame);
            if (fm) {
                const auto given = to_reference(fixed.grouping);
                auto r = fm->run(data.clouds[i], &given, false);
                logits[i] = std::move(r.logits);
                e.float_predicted[i] = r.predicted;
            }
            fixed.grouping = {};
        });
        for (std::uint64_t v : overflows) e.input_overflows += v;
    }
    for (const auto& r : e.fixed) e.fixed_predicted.push_back(r.predicted);

    if (fm) {
        e.has_float = true;
        std::size_t agree = 0;
        const int score_frac = std::get<kernels::LabelSelectConfig>(g.stages.back().config).input.frac_bits();
        for (std::size_t i = 0; i < n; ++i) {
            agree += e.float_predicted[i] == e.fixed_predicted[i];
            for (std::size_t c = 0; c < logits[i].size() && c < e.fixed[i].scores.size(); ++c)
                e.max_logit_diff = std::max(
                    e.max_logit_diff, std::abs(std::ldexp((double)e.fixed[i].scores[c], -score_frac) - (double)logits[i][c]));
        }
        e.agreement = n ? (double)agree / (double)n : 0;

        // Per-layer errors on the first frames: the MVAU outputs, dequantized, against the
        // float reference's pre-ReLU outputs on the same groups.
        functional::FunctionalPipeline pipe(g);
        std::vector<double> sum2, sum2f, maxe;
        std::vector<std::uint64_t> count;
        std::vector<int> mvaus;
        for (std::size_t s = 0; s < g.stages.size(); ++s)
            if (g.stages[s].kind() == "mvau") mvaus.push_back((int)s);
        sum2.assign(mvaus.size(), 0);
        sum2f = sum2;
        maxe = sum2;
        count.assign(mvaus.size(), 0);
        e.compared_frames = std::min(n, o.compare_frames);
        for (std::size_t i = 0; i < e.compared_frames; ++i) {
            std::vector<kernels::Frame> streams;
            std::uint64_t counted_above = 0;
            const auto fr = pipe.run_frame(quantize_cloud(data.clouds[i], g.point_format, &counted_above), &streams);
            const auto given = to_reference(fr.grouping);
            const auto ref = fm->run(data.clouds[i], &given, true);
            for (std::size_t k = 0; k < mvaus.size(); ++k) {
                // The layer's output: the MVAU's, or its requant stage's (the wanted format).
                const auto& st = g.stages[g.layer_output_stage(mvaus[k])];
                const int out_frac = g.channels[st.outputs[0]].format.frac_bits();
                const auto& fixed_values = streams[st.outputs[0]];
                auto it = ref.layers.find(st.layer);
                if (it == ref.layers.end() || it->second.size() != fixed_values.size()) continue;
                for (std::size_t v = 0; v < fixed_values.size(); ++v) {
                    const double fv = std::ldexp((double)fixed_values[v], -out_frac);
                    const double d = fv - (double)it->second[v];
                    sum2[k] += d * d;
                    sum2f[k] += (double)it->second[v] * it->second[v];
                    maxe[k] = std::max(maxe[k], std::abs(d));
                }
                count[k] += fixed_values.size();
            }
        }
        for (std::size_t k = 0; k < mvaus.size(); ++k) {
            if (!count[k]) continue;
            e.layers.push_back({g.stages[mvaus[k]].layer, std::sqrt(sum2[k] / (double)count[k]), maxe[k],
                                std::sqrt(sum2f[k] / (double)count[k]), count[k]});
        }
    }
    if (!data.labels.empty()) {
        e.fixed_metrics = classification_metrics(data.labels, e.fixed_predicted, data.class_names);
        if (e.has_float) e.float_metrics = classification_metrics(data.labels, e.float_predicted, data.class_names);
    }
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return e;
}

}  // namespace hls4pc::accuracy
