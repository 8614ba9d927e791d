#include "timing/estimate.hpp"

#include <algorithm>

#include "timing/latency_model.hpp"

namespace hls4pc::timing {

namespace {

using u64 = std::uint64_t;

// ---- the reference: every token played ------------------------------------------------------

// Plays a schedule for one frame with unbounded FIFOs: tokens_in[p] are the arrival
// cycles of input port p; returns the cycle each output token is written, per port, and
// (in `taken`) the cycle each input token is read.
std::vector<std::vector<u64>> play_tokens(const FrameSchedule& s, const std::vector<const std::vector<u64>*>& in,
                                          std::size_t outputs, std::vector<std::vector<u64>>* taken = nullptr) {
    std::vector<std::vector<u64>> out(outputs);
    if (taken) taken->assign(in.size(), {});
    std::vector<std::size_t> next(in.size(), 0);
    u64 t = 0;
    bool first_write = true;
    for (const auto& ph : s.phases)
        for (u64 r = 0; r < ph.repeat; ++r)
            for (const auto& st : ph.body) {
                const bool io = st.reads[0] || st.reads[1] || st.writes[0] || st.writes[1];
                // Steps without I/O in a row add up without looking at anything else.
                if (!io) {
                    t += st.count * st.cycles;
                    continue;
                }
                for (u64 c = 0; c < st.count; ++c) {
                    for (std::size_t p = 0; p < in.size(); ++p)
                        for (std::uint32_t j = 0; j < st.reads[p]; ++j) {
                            t = std::max(t, (*in[p])[next[p]++]);
                            if (taken) (*taken)[p].push_back(t);
                        }
                    t += st.cycles;
                    if (st.writes[0] || st.writes[1]) {
                        if (first_write) t += s.fill_cycles;
                        first_write = false;
                        for (std::size_t p = 0; p < outputs; ++p)
                            for (std::uint32_t j = 0; j < st.writes[p]; ++j) out[p].push_back(t);
                    }
                }
            }
    return out;
}

// ---- the same by arithmetic runs ------------------------------------------------------------
//
// A frame's token times on a channel are long arithmetic progressions (a stage busy a fixed
// number of cycles a pixel writes one every so many cycles, a source one a cycle), so the
// fast path keeps each channel as runs t0 + k*d and plays a step over a whole run at once:
// for one input run a_k = A + k*D and a step of `cy` cycles, start s_k = max(e_(k-1), a_k)
// and end e_k = s_k + cy give at most two runs (closed forms below). The FIFO occupancy is
// a maximum over runs too. Same results as the token-by-token play, exactly (a test plays
// both on random graphs).

struct Run {
    u64 t0 = 0, d = 0, n = 0;
    u64 last() const { return t0 + (n - 1) * d; }
};

// Nondecreasing token times as runs; appending merges runs that continue one another.
struct Seq {
    std::vector<Run> runs;
    u64 size = 0;
    void clear() {
        runs.clear();
        size = 0;
    }
    void push(u64 t0, u64 d, u64 n) {
        if (n == 0) return;
        size += n;
        if (n == 1) d = 0;
        if (!runs.empty()) {
            Run& b = runs.back();
            if (b.n == 1) {
                if (n == 1 || t0 - b.t0 == d) {
                    b.d = t0 - b.t0;
                    b.n += n;
                    return;
                }
            } else if ((n == 1 || d == b.d) && t0 == b.t0 + b.n * b.d) {
                b.n += n;
                return;
            }
        }
        runs.push_back({t0, d, n});
    }
    u64 front() const { return runs.front().t0; }
    u64 back() const { return runs.back().last(); }
};

struct Cursor {
    const Seq* seq = nullptr;
    std::size_t run = 0;
    u64 off = 0;
    u64 left_in_run() const { return seq->runs[run].n - off; }
    u64 now() const { return seq->runs[run].t0 + off * seq->runs[run].d; }
    u64 stride() const { return seq->runs[run].d; }
    void advance(u64 k) {  // k <= left_in_run()
        off += k;
        if (off == seq->runs[run].n) ++run, off = 0;
    }
};

// z_k = max(X0 + k*dx, Y0 + k*dy), k < n, as at most two runs emit(t0, d, n): the lines
// cross at most once.
template <class Emit>
void max_of(u64 x0, u64 dx, u64 y0, u64 dy, u64 n, Emit&& emit) {
    if (x0 < y0 || (x0 == y0 && dx < dy)) std::swap(x0, y0), std::swap(dx, dy);  // x leads at k = 0
    // x leads while x0 + k*dx >= y0 + k*dy, i.e. k <= (x0 - y0) / (dy - dx).
    const u64 lead = dx >= dy ? n : (x0 - y0) / (dy - dx) + 1;
    if (lead >= n) {
        emit(x0, dx, n);
    } else {
        emit(x0, dx, lead);
        emit(y0 + lead * dy, dy, n - lead);
    }
}

// Starts s_k = max(e_(k-1), a_k) of n iterations of `cy` cycles, e_k = s_k + cy, e_(-1) = t,
// inputs a_k = A + k*D: at most two runs emit(t0, d, n).
template <class Emit>
void starts(u64 t, u64 a, u64 d, u64 cy, u64 n, Emit&& emit) {
    if (d <= cy) {  // once started, the stage is never faster than its input arrives
        emit(std::max(t, a), cy, n);
    } else if (t <= a) {  // the input is slower: every step waits for its token
        emit(a, d, n);
    } else {  // busy while t + k*cy >= a + k*d, then waiting for the input
        const u64 busy = (t - a) / (d - cy) + 1;
        if (busy >= n) {
            emit(t, cy, n);
        } else {
            emit(t, cy, busy);
            emit(a + busy * d, d, n - busy);
        }
    }
}

struct Ports {
    std::size_t inputs = 0, outputs = 0;
    Cursor in[kMaxPorts];
    Seq* taken[kMaxPorts] = {};
    Seq* out[kMaxPorts] = {};
};

// One iteration of a step, token by token (the frame's first write, and steps of several
// tokens a port).
void play_one(const Step& st, u64& t, u64 fill, Ports& io) {
    for (std::size_t p = 0; p < io.inputs; ++p)
        for (std::uint32_t j = 0; j < st.reads[p]; ++j) {
            t = std::max(t, io.in[p].now());
            io.in[p].advance(1);
            io.taken[p]->push(t, 0, 1);
        }
    t += st.cycles + fill;
    for (std::size_t p = 0; p < io.outputs; ++p)
        for (std::uint32_t j = 0; j < st.writes[p]; ++j) io.out[p]->push(t, 0, 1);
}

// n iterations of a step reading at most one token a port, every read port inside one run.
void play_run(const Step& st, u64 n, u64& t, Ports& io) {
    const u64 cy = st.cycles;
    auto write = [&](u64 s0, u64 ds, u64 len) {  // ends = starts + cy
        for (std::size_t p = 0; p < io.outputs; ++p)
            if (st.writes[p]) io.out[p]->push(s0 + cy, ds, len);
    };
    const bool r0 = io.inputs > 0 && st.reads[0], r1 = io.inputs > 1 && st.reads[1];
    if (!r0 && !r1) {
        write(t, cy, n);
        t += n * cy;
        return;
    }
    if (!(r0 && r1)) {
        Cursor& c = io.in[r0 ? 0 : 1];
        Seq* taken = io.taken[r0 ? 0 : 1];
        u64 e = t;
        starts(t, c.now(), c.stride(), cy, n, [&](u64 s0, u64 ds, u64 len) {
            taken->push(s0, ds, len);
            write(s0, ds, len);
            e = s0 + (len - 1) * ds + cy;
        });
        t = e;
        c.advance(n);
        return;
    }
    // Two ports: a step starts at max(e_(k-1), a0_k, a1_k), the tokens' maximum being at most
    // two runs; port 1 (read last) takes its token then, port 0 took its own at
    // max(e_(k-1), a0_k), before waiting for port 1.
    Cursor &c0 = io.in[0], &c1 = io.in[1];
    const u64 a0 = c0.now(), d0 = c0.stride();
    u64 e = t, k = 0;
    max_of(a0, d0, c1.now(), c1.stride(), n, [&](u64 m0, u64 dm, u64 mlen) {
        starts(e, m0, dm, cy, mlen, [&](u64 s0, u64 ds, u64 len) {
            io.taken[0]->push(std::max(e, a0 + k * d0), 0, 1);
            if (len > 1)
                max_of(s0 + cy, ds, a0 + (k + 1) * d0, d0, len - 1,
                       [&](u64 z0, u64 dz, u64 zlen) { io.taken[0]->push(z0, dz, zlen); });
            io.taken[1]->push(s0, ds, len);
            write(s0, ds, len);
            e = s0 + (len - 1) * ds + cy;
            k += len;
        });
    });
    t = e;
    c0.advance(n);
    c1.advance(n);
}

void play_runs(const FrameSchedule& s, Ports& io) {
    u64 t = 0;
    bool first_write = true;
    for (const auto& ph : s.phases)
        for (u64 rep = 0; rep < ph.repeat; ++rep)
            for (const auto& st : ph.body) {
                const bool writes = st.writes[0] || st.writes[1];
                if (!writes && !st.reads[0] && !st.reads[1]) {
                    t += st.count * st.cycles;
                    continue;
                }
                u64 c = st.count;
                if (c == 0) continue;
                if (writes && first_write) {
                    play_one(st, t, s.fill_cycles, io);
                    first_write = false;
                    --c;
                }
                bool simple = true;
                for (int p = 0; p < kMaxPorts; ++p) simple = simple && st.reads[p] <= 1 && st.writes[p] <= 1;
                if (!simple) {
                    for (; c > 0; --c) play_one(st, t, 0, io);
                    continue;
                }
                while (c > 0) {
                    u64 n = c;
                    for (std::size_t p = 0; p < io.inputs; ++p)
                        if (st.reads[p]) n = std::min(n, io.in[p].left_in_run());
                    play_run(st, n, t, io);
                    c -= n;
                }
            }
}

// The most tokens a channel held: after each write, the tokens written minus those read
// strictly before it. Within a piece of writes where the reads before each write follow one
// run's formula (or stay constant), that count is monotone in the write's index, so the
// pieces' ends give the maximum.
u64 max_occupancy(const Seq& w, const Seq& r) {
    u64 most = 0, base = 0, before = 0;  // `before`: reads in the runs passed
    std::size_t q = 0;
    auto within = [&](u64 time) -> u64 {  // reads of run q before `time` (time <= its last)
        const Run& R = r.runs[q];
        return time <= R.t0 ? 0 : (time - R.t0 + R.d - 1) / R.d;
    };
    auto held = [](u64 index, u64 read) { return index + 1 - std::min(index + 1, read); };
    for (const Run& W : w.runs) {
        u64 i = 0;
        while (i < W.n) {
            const u64 time = W.t0 + i * W.d;
            while (q < r.runs.size() && r.runs[q].last() < time) before += r.runs[q++].n;
            if (q == r.runs.size()) {  // every read is before: the last write holds the most
                most = std::max(most, held(base + W.n - 1, before));
                break;
            }
            const Run& R = r.runs[q];
            u64 end = W.n - 1;
            if (W.d > 0) end = std::min(end, i + ((time <= R.t0 ? R.t0 : R.last()) - time) / W.d);
            most = std::max(most, held(base + i, before + within(time)));
            most = std::max(most, held(base + end, before + within(W.t0 + end * W.d)));
            i = end + 1;
        }
        base += W.n;
    }
    return most;
}

struct Buffers {
    std::vector<Seq> arrivals, reads;  // per channel
    Seq discarded[kMaxPorts];
};

void finish_channels(const graph::Graph& g, Estimate& e, const std::vector<u64>& occupancy_tokens) {
    for (std::size_t c = 0; c < g.channels.size(); ++c) {
        const u64 wpt = (u64)g.channels[c].words_per_token;
        e.fifo_occupancy.push_back(occupancy_tokens[c] * wpt);
        e.fifo_depths.push_back(g.channels[c].depth ? (u64)*g.channels[c].depth
                                                    : std::max(occupancy_tokens[c] * wpt, wpt));
    }
}

StageEstimate stage_estimate(const graph::StageNode& node, const FrameSchedule& s) {
    StageEstimate se;
    se.name = node.name;
    se.kind = node.kind();
    se.cycles_per_frame = s.busy_cycles();
    se.macs_per_frame = node.macs_per_frame;
    se.notes = s.notes;
    se.schedule = s.source;
    se.cycles_ideal = s.cycles_ideal;
    se.loops = s.loops;
    return se;
}

}  // namespace

Estimate estimate(const graph::Graph& g) {
    thread_local Buffers buf;
    if (buf.arrivals.size() < g.channels.size()) buf.arrivals.resize(g.channels.size()), buf.reads.resize(g.channels.size());
    for (std::size_t c = 0; c < g.channels.size(); ++c) buf.arrivals[c].clear(), buf.reads[c].clear();
    Estimate e;
    e.clock_mhz = g.clock_mhz;
    e.macs_per_frame = g.macs_per_frame();
    const FrameSchedule src = source_schedule(g);
    {
        Ports io;
        io.outputs = 1;
        io.out[0] = &buf.arrivals[g.input_channel];
        play_runs(src, io);
    }
    e.cycles_per_frame = src.busy_cycles();
    e.bottleneck = "source";
    e.cycles_per_frame_ideal = e.cycles_per_frame;
    e.bottleneck_ideal = "source";
    e.stages.reserve(g.stages.size());
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const auto& node = g.stages[i];
        const FrameSchedule s = stage_schedule(g, (int)i);
        Ports io;
        io.inputs = node.inputs.size();
        io.outputs = node.outputs.size();
        for (std::size_t p = 0; p < io.inputs; ++p) {
            io.in[p].seq = &buf.arrivals[node.inputs[p]];
            io.taken[p] = &buf.reads[node.inputs[p]];
        }
        for (std::size_t p = 0; p < io.outputs; ++p) {
            if (node.outputs[p] >= 0) {
                io.out[p] = &buf.arrivals[node.outputs[p]];
            } else {
                buf.discarded[p].clear();
                io.out[p] = &buf.discarded[p];
            }
        }
        play_runs(s, io);
        StageEstimate se = stage_estimate(node, s);
        if (io.outputs > 0 && io.out[0]->size > 0) {
            se.first_out = io.out[0]->front();
            se.last_out = io.out[0]->back();
        }
        if (se.cycles_per_frame > e.cycles_per_frame) {
            e.cycles_per_frame = se.cycles_per_frame;
            e.bottleneck = se.name;
        }
        if (se.cycles_ideal > e.cycles_per_frame_ideal) {
            e.cycles_per_frame_ideal = se.cycles_ideal;
            e.bottleneck_ideal = se.name;
        }
        e.stages.push_back(std::move(se));
    }
    std::vector<u64> occupancy(g.channels.size());
    const Seq none;
    for (std::size_t c = 0; c < g.channels.size(); ++c)
        occupancy[c] = max_occupancy(buf.arrivals[c], g.channels[c].consumer < 0 ? none : buf.reads[c]);
    finish_channels(g, e, occupancy);
    const Seq& first = buf.arrivals[g.input_channel];
    const Seq& last = buf.arrivals[g.output_channel];
    e.latency_cycles = last.size == 0 || first.size == 0 ? 0 : last.back() - first.front();
    return e;
}

Estimate estimate_reference(const graph::Graph& g) {
    Estimate e;
    e.clock_mhz = g.clock_mhz;
    e.macs_per_frame = g.macs_per_frame();
    std::vector<std::vector<u64>> arrivals(g.channels.size()), reads(g.channels.size());
    const FrameSchedule src = source_schedule(g);
    arrivals[g.input_channel] = play_tokens(src, {}, 1)[0];
    e.cycles_per_frame = src.busy_cycles();
    e.bottleneck = "source";
    e.cycles_per_frame_ideal = e.cycles_per_frame;
    e.bottleneck_ideal = "source";
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const auto& node = g.stages[i];
        const FrameSchedule s = stage_schedule(g, (int)i);
        std::vector<const std::vector<u64>*> in;
        for (int c : node.inputs) in.push_back(&arrivals[c]);
        std::vector<std::vector<u64>> taken;
        auto out = play_tokens(s, in, node.outputs.size(), &taken);
        for (std::size_t p = 0; p < node.inputs.size(); ++p) reads[node.inputs[p]] = std::move(taken[p]);
        StageEstimate se = stage_estimate(node, s);
        if (!out.empty() && !out[0].empty()) {
            se.first_out = out[0].front();
            se.last_out = out[0].back();
        }
        for (std::size_t p = 0; p < node.outputs.size(); ++p)
            if (node.outputs[p] >= 0) arrivals[node.outputs[p]] = std::move(out[p]);
        if (se.cycles_per_frame > e.cycles_per_frame) {
            e.cycles_per_frame = se.cycles_per_frame;
            e.bottleneck = se.name;
        }
        if (se.cycles_ideal > e.cycles_per_frame_ideal) {
            e.cycles_per_frame_ideal = se.cycles_ideal;
            e.bottleneck_ideal = se.name;
        }
        e.stages.push_back(std::move(se));
    }
    // Occupancy of each channel over the frame: tokens written minus tokens read, at every
    // write (a token read in the cycle it is written never waits).
    std::vector<u64> occupancy;
    for (std::size_t c = 0; c < g.channels.size(); ++c) {
        const auto& w = arrivals[c];
        const auto& r = reads[c];
        u64 most = 0;
        std::size_t j = 0;
        for (std::size_t i = 0; i < w.size(); ++i) {
            while (j < r.size() && r[j] < w[i]) ++j;
            most = std::max<u64>(most, i + 1 - std::min(i + 1, j));
        }
        occupancy.push_back(most);
    }
    finish_channels(g, e, occupancy);
    const auto& first = arrivals[g.input_channel];
    const auto& last = arrivals[g.output_channel];
    e.latency_cycles = last.empty() || first.empty() ? 0 : last.back() - first.front();
    return e;
}

}  // namespace hls4pc::timing
