#include "functional/functional_run.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "util/error.hpp"

namespace hls4pc::functional {

FunctionalPipeline::FunctionalPipeline(const graph::Graph& g, bool fuse, bool narrow) : g_(g) {
    // The kernels of fused stages are made only when a frame runs them one by one (streams
    // asked for): an MVAU engine's planning is a good part of a run's start.
    kernels_.resize(g.stages.size());
    fused_.resize(g.stages.size());
    if (fuse)
        for (std::size_t i = 0; i < g.stages.size(); ++i)
            if ((fused_[i] = FusedMvau::at(g, i))) {
                ++fused_count_;
                i += fused_[i]->stages() - 1;
            }
    // The narrow hand-offs (functional/fused_mvau.hpp), once every chain is in place (each
    // keeps a pointer to its reader's engine: fused_ is not resized after this).
    handoff_to_.assign(g.stages.size(), -1);
    prepacked_.assign(g.stages.size(), false);
    for (std::size_t i = 0; narrow && i < fused_.size(); ++i) {
        if (!fused_[i]) continue;
        const int j = fused_[i]->narrow_reader(g);
        if (j > (int)i && fused_[(std::size_t)j] && fused_[i]->hand_off_to(*fused_[(std::size_t)j])) {
            handoff_to_[i] = j;
            prepacked_[(std::size_t)j] = true;
            ++handoff_count_;
        }
    }
}

StageKernel& FunctionalPipeline::kernel(std::size_t i) {
    if (!kernels_[i]) kernels_[i] = make_stage_kernel(g_.stages[i]);
    return *kernels_[i];
}

Frame FunctionalPipeline::take_buffer(int channel) {
    if (pool_.empty()) return Frame();
    // Best fit by size: the smallest buffer already holding the values this output will have
    // (a resize to a smaller size writes nothing), else the largest one.
    const std::size_t need =
        channel >= 0
            ? (std::size_t)(g_.channels[channel].tokens_per_frame * (std::uint64_t)g_.channels[channel].values_per_token)
            : 0;
    std::size_t best = 0;
    for (std::size_t k = 1; k < pool_.size(); ++k) {
        const std::size_t a = pool_[k].size(), b = pool_[best].size();
        if (b >= need ? (a >= need && a < b) : a > b) best = k;
    }
    // A small stream does not take a buffer many times its size: shrunk, that buffer would
    // be zero-filled again up to its size by the next large stream that takes it. A new
    // small one costs less.
    if (pool_[best].size() > 4 * need + 4096) return Frame();
    Frame f;
    f.swap(pool_[best]);
    pool_[best].swap(pool_.back());
    pool_.pop_back();
    return f;
}

FrameResult FunctionalPipeline::run_frame(const Frame& points, std::vector<Frame>* streams) {
    if (points.size() != (std::size_t)g_.points * 3)
        throw InputError("cloud has " + std::to_string(points.size() / 3) + " points, the model expects " +
                         std::to_string(g_.points));
    // values_ and pool_ live across frames: a stream's buffer, once its consumer has run,
    // goes back to the pool and becomes a later stage's output, so a warm pipeline reuses
    // the same few buffers every frame (no allocation, no first-touch page faults) and holds
    // only the live streams. The bits do not depend on which buffer a stage gets (kernels
    // overwrite their outputs).
    std::vector<Frame>& values = values_;
    values.resize(g_.channels.size());
    for (auto& v : values)
        if (v.capacity()) {
            pool_.push_back(std::move(v));
            v = Frame();
        }
    values[g_.input_channel].assign(points.begin(), points.end());
    FrameResult r;
    r.counters.resize(g_.stages.size());
    last_grouper_ = -1;
    for (std::size_t i = 0; i < g_.stages.size(); ++i) {
        const auto& s = g_.stages[i];
        if (!streams && fused_[i]) {  // MVAU + requant (+ ReLU) in one pass; inputs consumed
            FusedMvau& f = *fused_[i];
            Frame out = f.hands_off() ? Frame() : take_buffer(f.output_channel());
            Frame& in = values[s.inputs[0]];
            if (prepacked_[i]) {  // the chain handing off to this one wrote its input
                const auto& ch = g_.channels[(std::size_t)s.inputs[0]];
                const auto& cfg = std::get<kernels::MvauConfig>(s.config);
                f.run_prepacked((std::size_t)(ch.tokens_per_frame * (std::uint64_t)ch.values_per_token) /
                                    (std::size_t)cfg.in_channels,
                                out, &r.counters[i]);
            } else {
                const std::vector<std::int64_t>* neighbours = nullptr;
                if (f.grouper_stage() >= 0 && f.grouper_stage() == last_grouper_)
                    neighbours = &r.grouping.back().neighbours;
                f.run(in, out, &r.counters[i], neighbours);
            }
            if (in.capacity()) pool_.push_back(std::move(in));
            in = Frame();
            if (handoff_to_[i] >= 0) {  // no output frame; the DWCs up to the reader count nothing
                i = (std::size_t)handoff_to_[i] - 1;
                continue;
            }
            values[f.output_channel()].swap(out);
            if (out.capacity()) pool_.push_back(std::move(out));
            i += f.stages() - 1;
            continue;
        }
        std::array<Frame, 2> out;
        for (std::size_t p = 0; p < s.outputs.size() && p < 2; ++p) out[p] = take_buffer(s.outputs[p]);
        // Without `streams`, a stage's inputs are read by nobody after it (one consumer a
        // channel; the scores are kept for the result): it may consume them.
        bool owned = !streams;
        for (int c : s.inputs) owned = owned && c != g_.score_channel;
        if (owned) {
            std::array<Frame, 2> in;
            for (std::size_t p = 0; p < s.inputs.size(); ++p) in[p].swap(values[s.inputs[p]]);
            kernel(i).run_owned(in, out, r.counters[i]);
            for (auto& f : in)
                if (f.capacity()) pool_.push_back(std::move(f));
        } else {
            std::array<const Frame*, 2> in{nullptr, nullptr};
            for (std::size_t p = 0; p < s.inputs.size(); ++p) in[p] = &values[s.inputs[p]];
            kernel(i).run(in, out, r.counters[i]);
        }
        Grouping gr;
        if (kernel(i).last_grouping(gr.sampled, gr.neighbours)) {
            r.grouping.push_back(std::move(gr));
            last_grouper_ = (int)i;
        }
        for (std::size_t p = 0; p < s.outputs.size(); ++p) {
            if (s.outputs[p] >= 0) values[s.outputs[p]].swap(out[p]);
            // A discarded output, or the channel's old buffer. Pooled buffers keep their size
            // too: a kernel's resize() to a size they already have then writes no zeros.
            if (out[p].capacity()) pool_.push_back(std::move(out[p]));
        }
    }
    r.scores = values[g_.score_channel];
    r.predicted = values[g_.output_channel].empty() ? -1 : values[g_.output_channel][0];
    if (streams) *streams = values;
    return r;
}

std::vector<FrameResult> run_functional(const graph::Graph& g, const std::vector<Frame>& clouds, int threads) {
    std::vector<FrameResult> results(clouds.size());
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto worker = [&] {
        try {
            FunctionalPipeline p(g);
            for (std::size_t i = next++; i < clouds.size(); i = next++) results[i] = p.run_frame(clouds[i]);
        } catch (...) {
            std::lock_guard<std::mutex> lock(error_mutex);
            if (!error) error = std::current_exception();
            next = clouds.size();
        }
    };
    const int n = std::max(1, std::min<int>(threads, (int)clouds.size()));
    std::vector<std::thread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    return results;
}

}  // namespace hls4pc::functional
