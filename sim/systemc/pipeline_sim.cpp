#include "systemc/pipeline_sim.hpp"

#include <systemc>

#include <memory>
#include <sstream>
#include <variant>
#include <vector>

#include "kernels/mvau.hpp"
#include "systemc/fifo_channel.hpp"
#include "systemc/source_sink.hpp"
#include "systemc/stage_module.hpp"
#include "timing/latency_model.hpp"

namespace hls4pc::systemc {

namespace {

// SystemC allows one elaboration per context: start each simulation in a new one. The old
// context is left behind on purpose (deleting it tears down state SystemC still points
// to); it is a few kB a simulation.
void fresh_context() {
    sc_core::sc_curr_simcontext = new sc_core::sc_simcontext();
    sc_core::sc_default_global_context = sc_core::sc_curr_simcontext;
}

// The MVAU kernels of the last simulation with data, kept for the next one: an MVAU's
// engine plans its fast path from the weights when it is built (a fifth of a one-frame
// run), and a caller that simulates the same graph again (a benchmark, repeated runs)
// need not pay that twice. A kernel depends only on its config and weights, and keeps
// nothing from one call to the next but scratch buffers; one is reused only for the very
// same weights (held here, so their address cannot come back as other weights) and an
// equal config. Only the last simulation's are kept, so memory stays bounded.
struct KeptKernel {
    std::shared_ptr<const kernels::MvauWeights> weights;
    kernels::MvauConfig config;
    std::unique_ptr<functional::StageKernel> kernel;
};
std::vector<KeptKernel>& kept_kernels() {
    static std::vector<KeptKernel> kept;
    return kept;
}

bool same_mvau(const kernels::MvauConfig& a, const kernels::MvauConfig& b) {
    static_assert(sizeof(kernels::MvauConfig) == 20 + 6 * sizeof(fx::Format),
                  "a field was added to MvauConfig: compare it here too");
    return a.variant == b.variant && a.in_channels == b.in_channels && a.out_channels == b.out_channels &&
           a.pe == b.pe && a.simd == b.simd && a.input == b.input && a.weight == b.weight && a.bias == b.bias &&
           a.mul == b.mul && a.acc == b.acc && a.output == b.output;
}

std::unique_ptr<functional::StageKernel> stage_kernel(const graph::StageNode& s) {
    const auto* cfg = std::get_if<kernels::MvauConfig>(&s.config);
    if (cfg && s.weights)
        for (auto& k : kept_kernels())
            if (k.kernel && k.weights == s.weights && same_mvau(k.config, *cfg)) return std::move(k.kernel);
    return functional::make_stage_kernel(s);
}

std::string describe_wait(const Activity& a, std::uint64_t words_per_token_hint) {
    std::ostringstream o;
    o << a.name() << " " << to_string(a.state());
    if (const FifoChannel* f = a.waiting_on()) {
        o << " on FIFO " << f->name() << " (" << f->occupancy() << "/";
        if (f->depth()) o << f->depth();
        else o << "unbounded";
        o << " words, tokens of " << f->words_per_token() << ")";
    }
    o << " since cycle " << a.since();
    (void)words_per_token_hint;
    return o.str();
}

// The classifier's scores of every frame, for the result, and a copy of the first frames'
// to the caller's sink beside the other channels.
class ScoreTap final : public graph::StreamSink {
public:
    ScoreTap(std::vector<kernels::Frame>& scores, graph::StreamSink* forward, std::uint64_t forward_frames)
        : scores_(scores), forward_(forward), forward_frames_(forward_frames) {}
    void stream_done(std::uint64_t frame, std::size_t channel, kernels::Frame&& values) noexcept override {
        if (forward_ && frame < forward_frames_) forward_->stream_done(frame, channel, kernels::Frame(values));
        if (frame < scores_.size()) scores_[frame] = std::move(values);
    }
    void stream_cycles(std::uint64_t frame, std::size_t channel, std::uint64_t first, std::uint64_t last) noexcept override {
        if (forward_ && frame < forward_frames_) forward_->stream_cycles(frame, channel, first, last);
    }

private:
    std::vector<kernels::Frame>& scores_;
    graph::StreamSink* forward_;
    std::uint64_t forward_frames_;
};

}  // namespace

SimResult simulate(const graph::Graph& g, const std::vector<std::uint64_t>& depths, const SimOptions& opt) {
    fresh_context();
    SimResult result;
    result.frames.resize(opt.frames);
    const bool with_data = opt.clouds && !opt.clouds->empty();

    std::vector<std::unique_ptr<FifoChannel>> fifos;
    for (std::size_t i = 0; i < g.channels.size(); ++i) {
        const auto& c = g.channels[i];
        fifos.push_back(std::make_unique<FifoChannel>(c.name, c.words_per_token, depths[i]));
    }
    std::vector<kernels::Frame> scores(opt.frames);
    graph::StreamSink* const streams = with_data ? opt.stream_sink : nullptr;
    ScoreTap score_tap(scores, streams, opt.stream_frames);
    if (with_data) {
        fifos[g.score_channel]->tap(&score_tap, (std::size_t)g.score_channel, opt.frames);
        for (std::size_t i = 0; streams && i < g.channels.size(); ++i)
            if ((int)i != g.score_channel) fifos[i]->tap(streams, i, opt.stream_frames);
    }

    auto source = std::make_unique<SourceModule>("source", timing::source_schedule(g), fifos[g.input_channel].get(),
                                                 with_data ? opt.clouds : nullptr, opt.frames, &result.frames);
    std::vector<std::unique_ptr<StageModule>> modules;
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const auto& s = g.stages[i];
        std::vector<PortBinding> in, out;
        for (int c : s.inputs) in.push_back(PortBinding{fifos[c].get(), g.channels[c].values_per_token});
        for (int c : s.outputs)
            out.push_back(c >= 0 ? PortBinding{fifos[c].get(), g.channels[c].values_per_token} : PortBinding{});
        const std::string sc_name = systemc_name(s.name);
        modules.push_back(std::make_unique<StageModule>(sc_core::sc_module_name(sc_name.c_str()), s.name, timing::stage_schedule(g, (int)i),
                                                        with_data ? stage_kernel(s) : nullptr,
                                                        std::move(in), std::move(out), opt.frames));
    }
    auto sink = std::make_unique<SinkModule>("sink", fifos[g.output_channel].get(),
                                             g.channels[g.output_channel].tokens_per_frame, opt.frames,
                                             &result.frames);

    if (opt.vcd) {
        opt.vcd->comment("pipeline.fifos.*: a FIFO's occupancy in words, at each cycle the most it held during the "
                         "cycle (a word written and read in one cycle shows; the run report's max_occupancy is the "
                         "trace's maximum; depths and widths: the run report)");
        opt.vcd->comment("the last timestamp is one cycle after the run's last cycle, with every variable's final value");
        std::string states = "pipeline.stages.*: a stage's state from that cycle on, an enum:";
        for (int s = 0; s <= (int)StageState::Done; ++s)
            states += std::string(s ? "," : "") + " " + std::to_string(s) + " " + to_string((StageState)s);
        opt.vcd->comment(states + " (GTKWave: Data Format, Translate Filter File docs/gtkwave/stage_states.txt)");
        for (std::size_t i = 0; i < fifos.size(); ++i)
            fifos[i]->trace(opt.vcd, opt.vcd->add_var("fifos", g.channels[i].name, 32, fifos[i]->occupancy()));
        for (auto& m : modules)
            m->activity().trace(opt.vcd, opt.vcd->add_var("stages", m->activity().name(), 3,
                                                          (std::uint64_t)m->activity().state()));
    }

    if (opt.max_cycles) sc_core::sc_start(cycles(opt.max_cycles), sc_core::SC_EXIT_ON_STARVATION);
    else sc_core::sc_start();
    result.end_cycle = now_cycles();

    bool all_done = sink->frames_done() == opt.frames;
    for (auto& m : modules)
        if (m->activity().state() != StageState::Done) all_done = false;
    result.completed = all_done;
    if (!all_done) {
        std::ostringstream o;
        // Events still pending means the limit stopped a live simulation; none, a deadlock.
        const bool limit = sc_core::sc_pending_activity();
        o << (limit ? "the simulation reached its limit of " + std::to_string(opt.max_cycles) + " cycles"
                    : "the pipeline is stuck (no module can make progress)")
          << " at cycle " << result.end_cycle << ", " << sink->frames_done() << " of " << opt.frames
          << " frames done. Waiting:";
        std::vector<const Activity*> stalled, idle;
        for (auto& m : modules) {
            const Activity& a = m->activity();
            if (a.state() == StageState::Done || !a.waiting_on()) continue;
            (a.state() == StageState::Idle ? idle : stalled).push_back(&a);
        }
        for (const Activity* a : stalled) o << "\n  - " << describe_wait(*a, 0);
        if (idle.size() <= 5) {
            for (const Activity* a : idle) o << "\n  - " << describe_wait(*a, 0);
        } else {
            o << "\n  - " << idle.size() << " more stages idle, waiting for their frame's first token (" << idle[0]->name()
              << ", " << idle[1]->name() << ", ...)";
        }
        for (auto& m : modules)
            if (m->activity().state() == StageState::StallOut) {
                o << "\nA full FIFO whose reader waits elsewhere means a path that must buffer more than its "
                     "depth (e.g. the points beside a stage that reads a whole frame first): deepen it "
                     "(hw config fifo.depths) or use fifo.default_depth: auto.";
                break;
            }
        result.diagnosis = o.str();
    }
    // Close the accounting at the end of time so the four states sum to end_cycle.
    for (auto& m : modules) m->activity().set(m->activity().state(), m->activity().waiting_on());
    if (opt.vcd) {  // one cycle past the last, where every FIFO shows what it holds at the end
        for (auto& f : fifos) f->trace_end();
        opt.vcd->end(result.end_cycle + 1);
    }

    for (std::size_t i = 0; i < modules.size(); ++i) {
        auto& m = *modules[i];
        StageStats st;
        st.name = g.stages[i].name;
        st.kind = g.stages[i].kind();
        st.busy = m.activity().total(StageState::Busy);
        st.stall_in = m.activity().total(StageState::StallIn);
        st.stall_out = m.activity().total(StageState::StallOut);
        st.idle = m.activity().total(StageState::Idle) + m.activity().total(StageState::Done);
        st.tokens_in = m.tokens_in();
        st.tokens_out = m.tokens_out();
        for (int c : g.stages[i].inputs) st.words_in += fifos[c]->words_written();
        for (int c : g.stages[i].outputs)
            if (c >= 0) st.words_out += fifos[c]->words_written();
        st.frames_done = m.frames_done();
        st.schedule_cycles = m.schedule().busy_cycles();
        st.notes = m.schedule().notes;
        st.counters = m.counters();
        st.frames = m.frame_spans();
        result.stages.push_back(std::move(st));
    }
    for (std::size_t i = 0; i < fifos.size(); ++i) {
        FifoStats f;
        f.name = g.channels[i].name;
        f.width_bits = g.channels[i].width_bits();
        f.words_per_token = g.channels[i].words_per_token;
        f.depth = depths[i];
        f.depth_auto = !g.channels[i].depth.has_value();
        f.max_occupancy = fifos[i]->max_occupancy();
        f.words = fifos[i]->words_written();
        f.occupancy = fifos[i]->occupancy_trace(result.end_cycle);
        result.fifos.push_back(f);
    }
    for (std::size_t f = 0; f < result.frames.size(); ++f)
        for (auto& m : modules) {
            result.frames[f].overflows += m->frame_counters(f).total_overflows();
            for (const auto& [k, v] : m->frame_counters(f).hazards) result.frames[f].hazards += v;
        }
    if (with_data) {
        // A stuck run's last frames are partial: only the scores (its diagnosis shows them).
        for (std::size_t i = 0; i < fifos.size(); ++i)
            if ((int)i == g.score_channel || result.completed) fifos[i]->flush_tap();
        for (std::size_t f = 0; f < result.frames.size(); ++f) result.frames[f].scores = std::move(scores[f]);
    }
    if (with_data) {
        auto& kept = kept_kernels();
        kept.clear();
        for (std::size_t i = 0; i < modules.size(); ++i) {
            const auto& s = g.stages[i];
            if (const auto* cfg = std::get_if<kernels::MvauConfig>(&s.config); cfg && s.weights)
                kept.push_back(KeptKernel{s.weights, *cfg, modules[i]->release_kernel()});
        }
    }
    // Modules go while their context is current.
    sink.reset();
    modules.clear();
    source.reset();
    return result;
}

}  // namespace hls4pc::systemc
