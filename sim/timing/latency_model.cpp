#include "timing/latency_model.hpp"

#include "graph/stage_kind.hpp"
#include "timing/models.hpp"
#include "util/error.hpp"

#include <optional>

namespace hls4pc::timing {

std::uint64_t FrameSchedule::busy_cycles() const {
    std::uint64_t c = fill_cycles;
    for (const auto& ph : phases) {
        std::uint64_t body = 0;
        for (const auto& s : ph.body) body += s.count * s.cycles;
        c += ph.repeat * body;
    }
    return c;
}

std::uint64_t FrameSchedule::tokens_read(int port) const {
    std::uint64_t n = 0;
    for (const auto& ph : phases)
        for (const auto& s : ph.body) n += ph.repeat * s.count * s.reads[port];
    return n;
}

std::uint64_t FrameSchedule::tokens_written(int port) const {
    std::uint64_t n = 0;
    for (const auto& ph : phases)
        for (const auto& s : ph.body) n += ph.repeat * s.count * s.writes[port];
    return n;
}

std::uint64_t effective_ii(const graph::LatencyParams& l, std::uint64_t fold) {
    return l.ii_fold ? fold : (std::uint64_t)l.ii;
}

std::uint64_t ceil_div(std::uint64_t a, std::uint64_t b) { return (a + b - 1) / b; }

FrameSchedule LatencyModel::schedule(const graph::StageNode& n) const {
    const KernelLoops k = kernel_loops(n);
    LoopSchedule loops = schedule_loops(k, n.latency, ideal_ii(n));
    FrameSchedule ideal = frame(n, loops, true);
    finish_frame(ideal, loops, true, n);
    const std::uint64_t cycles_ideal = ideal.busy_cycles();
    FrameSchedule f;
    if (n.latency.schedule == graph::ScheduleSource::Ideal) {
        f = std::move(ideal);
    } else {
        f = frame(n, loops, false);
        finish_frame(f, loops, false, n);
        if (n.latency.schedule == graph::ScheduleSource::Report && n.latency.report) {
            bool from_report = false;
            for (const auto& t : loops.loops) from_report = from_report || t.from_report;
            apply_report_total(f, *n.latency.report, from_report);
        }
    }
    f.source = n.latency.schedule;
    if (n.latency.report_missing) f.notes.push_back("no synthesis report for this stage: timed as written");
    f.cycles_ideal = cycles_ideal;
    f.loops = std::move(loops);
    return f;
}

namespace {
// A pipelined loop's last iteration ends after its depth, not a whole II later: the steps
// (II each) may exceed the loop's cycles by up to II - 1; those come off the frame's last
// steps, split off their repeats so every other iteration keeps its II.
void shave(FrameSchedule& f, std::uint64_t excess, const graph::StageNode& n) {
    while (excess > 0) {
        if (f.phases.empty()) throw std::logic_error("latency model of " + n.name + ": steps exceed its loops' cycles");
        Phase& last = f.phases.back();
        if (last.repeat > 1) {
            Phase copy{1, last.body};
            --last.repeat;
            f.phases.push_back(copy);
            continue;
        }
        std::vector<Step>& body = last.body;
        std::size_t i = body.size();
        while (i > 0 && (body[i - 1].cycles == 0 || body[i - 1].count == 0)) --i;
        if (i == 0) throw std::logic_error("latency model of " + n.name + ": steps exceed its loops' cycles");
        Step& st = body[i - 1];
        if (st.count > 1) {
            Step one = st;
            one.count = 1;
            --st.count;
            body.insert(body.begin() + (std::ptrdiff_t)i, one);
            continue;
        }
        const std::uint64_t cut = std::min(excess, st.cycles);
        st.cycles -= cut;
        excess -= cut;
        if (excess > 0) {
            // Move the exhausted step ahead of the phase's remainder and keep cutting earlier ones.
            Phase rest{1, std::vector<Step>(body.begin() + (std::ptrdiff_t)i - 1, body.end())};
            body.erase(body.begin() + (std::ptrdiff_t)i - 1, body.end());
            if (body.empty()) f.phases.pop_back();
            std::uint64_t left = excess;
            excess = 0;
            shave(f, left, n);
            f.phases.push_back(rest);
        }
    }
}
}  // namespace

void finish_frame(FrameSchedule& f, const LoopSchedule& loops, bool ideal, const graph::StageNode& n) {
    if (ideal) {
        f.fill_cycles = (std::uint64_t)n.latency.depth;
        return;
    }
    // The loops' cycles the steps do not hold (pipeline depths, loop entry and exit, an
    // iteration's cycles that do not divide among its tokens): paid before the first write.
    f.fill_cycles = 0;
    const std::uint64_t steps = f.busy_cycles();
    if (steps > loops.cycles) shave(f, steps - loops.cycles, n);
    f.fill_cycles = loops.cycles - f.busy_cycles();
}

void apply_report_total(FrameSchedule& f, const graph::ReportedSchedule& r, bool loops_from_report) {
    // The module's own figure rules: a measured (cosim) interval first, then the report's
    // interval, then its latency; the loops' steps keep their shape, the difference is idle
    // time at the end of the frame.
    std::optional<std::uint64_t> total = r.cosim_interval ? r.cosim_interval : r.interval ? r.interval : r.latency;
    if (!total) return;
    const std::uint64_t busy = f.busy_cycles();
    if (*total > busy) {
        Step idle;
        idle.cycles = *total - busy;
        f.phases.push_back(Phase{1, {idle}});
        f.notes.push_back("module " + r.module + ": " + std::to_string(*total) + " cycles a frame from " +
                          (r.cosim_interval ? r.cosim_file + " (cosim interval)" : r.file) + ", " +
                          std::to_string(*total - busy) + " beyond its loops'");
    } else if (*total < busy && (!loops_from_report || r.cosim_interval)) {
        // No loop of the report is one of the model's, or the interval was measured (cosim):
        // that total is the module's.
        // The steps shrink in proportion (their tokens kept), what rounding leaves goes to the fill.
        const auto scale = [&](std::uint64_t c) {
            return (std::uint64_t)((unsigned __int128)c * *total / busy);
        };
        for (auto& ph : f.phases)
            for (auto& st : ph.body) st.cycles = scale(st.cycles);
        f.fill_cycles = scale(f.fill_cycles);
        f.fill_cycles += *total - f.busy_cycles();
        f.notes.push_back("module " + r.module + ": " + std::to_string(*total) + " cycles a frame from " +
                          (r.cosim_interval ? r.cosim_file + " (cosim interval)" : r.file) +
                          " replace the model's loops' " + std::to_string(busy) +
                          (r.cosim_interval ? " (measured)" : " (no loop of the report is one of the model's)"));
    } else if (*total < busy) {
        f.notes.push_back("module " + r.module + ": the report's " + std::to_string(*total) +
                          " cycles are below its loops' sum " + std::to_string(busy) +
                          " (overlapping loops?); the loops' sum is used");
    }
}

const LatencyModel& latency_model(const std::string& kind) { return *graph::stage_kind(kind).latency; }

FrameSchedule stage_schedule(const graph::Graph& g, int stage) {
    const auto& node = g.stages[stage];
    FrameSchedule s = graph::stage_kind_of(node.config).latency->schedule(node);
    for (std::size_t p = 0; p < node.inputs.size(); ++p)
        if (node.inputs[p] >= 0 && s.tokens_read((int)p) != g.channels[node.inputs[p]].tokens_per_frame)
            throw std::logic_error("latency model of " + node.name + " reads " +
                                   std::to_string(s.tokens_read((int)p)) + " tokens on port " + std::to_string(p) +
                                   ", its channel carries " +
                                   std::to_string(g.channels[node.inputs[p]].tokens_per_frame));
    for (std::size_t p = 0; p < node.outputs.size(); ++p)
        if (node.outputs[p] >= 0 && s.tokens_written((int)p) != g.channels[node.outputs[p]].tokens_per_frame)
            throw std::logic_error("latency model of " + node.name + " writes " +
                                   std::to_string(s.tokens_written((int)p)) + " tokens on port " + std::to_string(p));
    return s;
}

FrameSchedule source_schedule(const graph::Graph& g) {
    const auto& c = g.channels[g.input_channel];
    FrameSchedule s;
    Step st;
    st.count = c.tokens_per_frame;
    st.cycles = (std::uint64_t)c.words_per_token;
    st.writes[0] = 1;
    s.phases.push_back(Phase{1, {st}});
    return s;
}

}  // namespace hls4pc::timing
