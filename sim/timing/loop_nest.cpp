#include "timing/loop_nest.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

namespace hls4pc::timing {

using u64 = std::uint64_t;

const char* partition_name(Partition p) {
    switch (p) {
        case Partition::None: return "unpartitioned";
        case Partition::Block: return "block";
        case Partition::Cyclic: return "cyclic";
        case Partition::Complete: return "complete";
    }
    return "?";
}

u64 LoopSpec::trips_at(std::size_t i) const {
    if (trips.empty()) return 0;
    return trips.size() == 1 ? trips[0] : trips.at(i);
}

u64 LoopSpec::ideal_trips_at(std::size_t i) const {
    if (ideal_trips.empty()) return 0;
    return ideal_trips.size() == 1 ? ideal_trips[0] : ideal_trips.at(i);
}

u64 LoopSpec::max_trips() const { return trips.empty() ? 0 : *std::max_element(trips.begin(), trips.end()); }

u64 LoopTiming::entry_cycles(std::size_t i) const {
    if (per_entry.empty()) return 0;
    return per_entry.size() == 1 ? per_entry[0] : per_entry.at(i);
}

const LoopTiming& LoopSchedule::loop(const std::string& name) const {
    for (const auto& l : loops)
        if (l.name == name) return l;
    throw std::logic_error("no loop '" + name + "' in the schedule");
}

namespace {

const graph::OperatorLatency& table(const graph::LatencyParams& l) {
    if (l.ops) return *l.ops;
    // Stages built without a hw config (`stage`, `info` examples, tests) use the bundled table.
    static std::once_flag once;
    static std::shared_ptr<const graph::OperatorLatency> bundled;
    std::call_once(once, [] { bundled = graph::load_operator_latency(graph::default_operator_latency_path()); });
    return *bundled;
}

struct Context {
    const KernelLoops& k;
    const graph::LatencyParams& l;
    const graph::OperatorLatency& ops;
    u64 ideal_ii;
    double usable_ns;
    std::vector<LoopTiming>* out;
    int loop_ordinal = 0;  // loops met so far, depth first (Vitis HLS's loop names)
};

const ArraySpec& array(const Context& c, const std::string& name) {
    for (const auto& a : c.k.arrays)
        if (a.name == name) return a;
    throw std::logic_error(c.k.function + ": loop accesses undeclared array '" + name + "'");
}

// Accesses one bank receives for `a` (the busiest bank).
u64 bank_accesses(const ArraySpec& s, const Access& a) {
    switch (s.partition) {
        case Partition::Complete: return 0;  // registers: no ports
        case Partition::None: return a.count;
        case Partition::Block: return a.count;  // i..i+n-1 lie in one block; dynamic: any bank
        case Partition::Cyclic:
            return a.index == Index::Consecutive ? (a.count + std::min<u64>(a.count, s.factor) - 1) /
                                                        std::min<u64>(a.count, s.factor)
                                                  : a.count;
    }
    return a.count;
}

struct PortUse {
    u64 read_cycles = 0, write_cycles = 0, ii = 1;
    bool bram_read = false;
    std::string reason;  // the array bounding II, if any
    std::string remedy;
};

PortUse ports(const Context& c, const LoopSpec& L) {
    PortUse p;
    std::map<std::string, u64> per_bank;  // reads and writes share a bank's ports
    const u64 np = (u64)c.ops.ports_per_bank;
    auto cycles = [&](u64 n) { return (n + np - 1) / np; };
    for (const auto& a : L.reads) {
        const auto& s = array(c, a.array);
        const u64 b = bank_accesses(s, a);
        per_bank[a.array] += b;
        p.read_cycles = std::max(p.read_cycles, cycles(b));
        p.bram_read = p.bram_read || s.partition != Partition::Complete;
    }
    for (const auto& a : L.writes) {
        const auto& s = array(c, a.array);
        const u64 b = bank_accesses(s, a);
        per_bank[a.array] += b;
        p.write_cycles = std::max(p.write_cycles, cycles(b));
    }
    for (const auto& [name, n] : per_bank) {
        const u64 ii = cycles(n);
        if (ii > p.ii) {
            const auto& s = array(c, name);
            p.ii = ii;
            p.remedy = s.remedy;
            p.reason = name + ": " + std::to_string(n) + " accesses an iteration on one bank (" +
                       partition_name(s.partition) +
                       (s.partition == Partition::Block || s.partition == Partition::Cyclic
                            ? " factor " + std::to_string(s.factor)
                            : std::string()) +
                       ") of " + std::to_string(np) + " ports";
        }
    }
    return p;
}

// Cycles of a dependent operator chain: combinational delays packed into clock periods,
// registered operators' latencies added.
u64 chain_cycles(const Context& c, const std::vector<Op>& chain, double* delay_out = nullptr) {
    double delay = 0;
    u64 registered = 0;
    for (const auto& o : chain) {
        if (c.ops.latency.count(o.op) && !c.ops.delay_ns.count(o.op))
            registered += c.ops.cycles(o.op, o.width) * o.count;
        else if (o.op == "mem_read")
            registered += c.ops.cycles(o.op, o.width) * o.count;
        else
            delay += c.ops.delay(o.op, o.width) * o.count;
    }
    if (delay_out) *delay_out = delay;
    return registered + (u64)std::ceil(delay / c.usable_ns - 1e-9);
}

u64 stream_cycles(const LoopSpec& L, std::string* which = nullptr) {
    u64 m = 0;
    for (const auto& [s, n] : L.streams)
        if (n > m) {
            m = n;
            if (which) *which = s;
        }
    return m;
}

// One iteration's latency without its child loops.
u64 body_latency(const Context& c, const LoopSpec& L, const PortUse& p) {
    const u64 read_phase = p.read_cycles == 0 ? 0 : p.read_cycles - 1 + (p.bram_read ? c.ops.cycles("mem_read", 32) : 0);
    const u64 compute = chain_cycles(c, L.body);
    return std::max<u64>({1, stream_cycles(L), read_phase + compute + p.write_cycles});
}

bool auto_pipelined(const Context& c, const LoopSpec& L) {
    const auto& t = c.ops.tool(c.l.tool);
    if (t.auto_pipeline_min_trip_count == 0) return false;
    if (t.innermost_only && !L.children.empty()) return false;
    return L.max_trips() >= t.auto_pipeline_min_trip_count;
}

// Vitis HLS names an unlabeled loop after its line and its ordinal in the function.
std::string vitis_name(const LoopSpec& L, int ordinal) {
    if (L.hls_name.rfind("Loop ", 0) != 0) return L.hls_name;  // a label: both tools keep it
    return "VITIS_LOOP_" + std::to_string(L.line) + "_" + std::to_string(ordinal);
}

const graph::ReportedLoop* reported(const Context& c, const std::string& hls_name) {
    if (c.l.schedule != graph::ScheduleSource::Report || !c.l.report) return nullptr;
    return c.l.report->loop(hls_name);
}

std::size_t shape(const LoopSpec& L) { return std::max<std::size_t>(1, std::max(L.trips.size(), L.ideal_trips.size())); }

// Bottom-up: one entry's cycles (written and ideal) by the parent's iteration index, for L
// and its subtree; rows appended depth first, L's index returned. A loop whose trips vary
// with its parent's index needs a parent of constant trips, and holds only loops of
// constant trips.
std::size_t time_loop(Context& c, const LoopSpec& L, int level) {
    const std::size_t row = c.out->size();
    c.out->push_back({});
    {
        LoopTiming& t = (*c.out)[row];
        t.name = L.name;
        ++c.loop_ordinal;
        t.hls_name = c.l.tool == graph::HlsTool::VitisHls2022_2 ? vitis_name(L, c.loop_ordinal) : L.hls_name;
        t.code = L.code;
        t.level = level;
        t.trip_count = L.max_trips();
    }
    const std::size_t sh = shape(L);
    std::vector<std::size_t> kids;  // the children's rows
    for (const auto& ch : L.children) {
        if (sh > 1 && shape(ch) > 1)
            throw std::logic_error(c.k.function + ": loop '" + ch.name + "' varies inside the varying loop '" + L.name + "'");
        if (shape(ch) > 1 && (L.trips.size() != 1 || shape(ch) != L.trips[0]))
            throw std::logic_error(c.k.function + ": loop '" + ch.name + "' has " + std::to_string(shape(ch)) +
                                   " trip counts but its parent '" + L.name + "' is not a loop of that many trips");
        kids.push_back(time_loop(c, ch, level + 1));
    }
    LoopTiming& t = (*c.out)[row];
    const bool pipelined = L.pipeline_pragma || auto_pipelined(c, L);
    const auto& tool = c.ops.tool(c.l.tool);
    if (L.pipeline_pragma)
        t.pipelined_reason = "PIPELINE II=" + std::to_string(L.pragma_ii);
    else if (pipelined)
        t.pipelined_reason = std::string("no pragma; ") + graph::tool_title(c.l.tool) +
                             " pipelines innermost loops of trip count >= " +
                             std::to_string(tool.auto_pipeline_min_trip_count);
    else if (tool.auto_pipeline_min_trip_count == 0)
        t.pipelined_reason = std::string("no PIPELINE pragma (") + graph::tool_title(c.l.tool) +
                             " pipelines only loops that carry one)";
    else if (!L.children.empty() && tool.innermost_only)
        t.pipelined_reason = std::string("no PIPELINE pragma; holds loops (") + graph::tool_title(c.l.tool) +
                             " pipelines only innermost loops by itself)";
    else
        t.pipelined_reason = "no PIPELINE pragma; trip count " + std::to_string(L.max_trips()) + " < " +
                             std::to_string(tool.auto_pipeline_min_trip_count) + " (" + graph::tool_title(c.l.tool) +
                             "'s automatic pipelining)";
    // The II bounds, once: what PIPELINE reaches (pipelined or not) and what it did.
    const PortUse p = ports(c, L);
    std::string stream;
    const u64 sii = stream_cycles(L, &stream);
    double rec_delay = 0;
    const u64 rii = std::max<u64>(1, chain_cycles(c, L.recurrence, &rec_delay));
    // Pipelining a loop that holds loops unrolls them: no II to promise for it here.
    if (L.children.empty()) {
        t.unbanked_ii = std::max({L.pragma_ii, sii, rii});
        t.pipeline_ii = std::max(t.unbanked_ii, p.ii);
        if (p.ii > t.unbanked_ii) t.port_bound = p.reason, t.port_remedy = p.remedy;
    }
    u64 ii = 0;
    if (pipelined) {
        if (!L.children.empty()) throw std::logic_error(c.k.function + ": pipelined loop '" + L.name + "' holds loops");
        ii = L.pragma_ii;
        t.ii_reason = L.pipeline_pragma ? "the pragma's II" : "the tool's target II 1";
        if (p.ii > ii) ii = p.ii, t.ii_reason = p.reason;
        if (sii > ii) ii = sii, t.ii_reason = stream + ": " + std::to_string(sii) + " accesses an iteration, one a cycle";
        if (rii > ii) {
            ii = rii;
            char b[160];
            std::snprintf(b, sizeof b, "loop-carried chain of %.2f ns against %.2f ns usable a cycle", rec_delay,
                          c.usable_ns);
            t.ii_reason = b;
        }
    }
    const u64 il = body_latency(c, L, p);
    t.pipelined = pipelined;
    t.ii = ii;
    t.iteration_latency = il;
    const auto* rep = reported(c, t.hls_name);
    const bool vanishes = c.ops.trip_one_vanishes && L.trips.size() == 1 && L.trips[0] == 1 && !pipelined;
    t.vanished = vanishes;
    t.per_entry.assign(sh, 0);
    t.per_entry_ideal.assign(sh, 0);
    for (std::size_t v = 0; v < sh; ++v) {
        const u64 n = L.trips_at(v);
        u64 inner = 0, inner_ideal = 0;  // the children over this entry's n iterations
        for (const std::size_t k : kids) {
            const LoopTiming& ct = (*c.out)[k];
            if (ct.per_entry.size() == 1) {
                inner += n * ct.per_entry[0];
                inner_ideal += n * ct.per_entry_ideal[0];
            } else {
                for (u64 i = 0; i < n; ++i) inner += ct.per_entry[i], inner_ideal += ct.per_entry_ideal[i];
            }
        }
        u64 e;
        // A pipelined loop's Latency as the tools report it: (trips-1) x II + depth - 1
        // (docs/operator-latency.md, fact 4: one less than the textbook formula in every
        // report read).
        if (pipelined) e = (n == 0 ? 0 : (n - 1) * ii + il - 1) + c.ops.loop_entry_exit;
        else if (vanishes) e = il + inner;
        else e = n * il + inner + c.ops.loop_entry_exit;
        if (rep) {
            // A report's loop Latency is the loop's own (its parent's transition into it is
            // the model's loop_entry_exit); a loop whose trips vary with its parent's index is
            // reported as a range, so its II (or iteration latency, children included) is
            // played over this entry's trips.
            if (sh == 1 && rep->latency > 0) e = rep->latency;
            else if (rep->ii > 0) e = n == 0 ? 0 : (n - 1) * rep->ii + std::max<u64>(rep->iteration_latency, 1) - 1;
            else e = n * rep->iteration_latency;
            e += c.ops.loop_entry_exit;
        }
        t.per_entry[v] = e;
        t.per_entry_ideal[v] = (L.ideal_trips_at(v) + n * L.ideal_per_iteration) * c.ideal_ii + inner_ideal;
    }
    if (rep) {
        t.from_report = true;
        t.pipelined = rep->ii > 0;
        t.ii = rep->ii;
        t.iteration_latency = rep->iteration_latency;
        t.trip_count = rep->trip_count;
        t.ii_reason = "from " + c.l.report->file;
        t.pipelined_reason = "the report";
    }
    return row;
}

// Top-down: a frame's entries and cycles. `rounds`: how often the loop's whole range of
// parent indices is run a frame.
void totals(const LoopSpec& L, std::vector<LoopTiming>& rows, std::size_t& row, u64 rounds) {
    const std::size_t me = row++;
    LoopTiming& t = rows[me];
    const std::size_t sh = t.per_entry.size();
    u64 cyc = 0, cyc_ideal = 0, iterations = 0;
    for (std::size_t v = 0; v < sh; ++v) {
        cyc += t.per_entry[v];
        cyc_ideal += t.per_entry_ideal[v];
        iterations += L.trips_at(v);
    }
    t.entries = rounds * sh;
    t.cycles = rounds * cyc;
    t.cycles_ideal = rounds * cyc_ideal;
    for (const auto& ch : L.children) totals(ch, rows, row, shape(ch) > 1 ? rounds : rounds * iterations);
}

}  // namespace

// A loop of constant trip count 1 without a pragma is no loop to HLS: its body joins its
// parent's iteration (accesses, streams, chains, child loops, ideal iterations).
void absorb_trip_one(LoopSpec& L, std::vector<std::string>& notes) {
    std::vector<LoopSpec> kids;
    for (auto& ch : L.children) {
        absorb_trip_one(ch, notes);
        if (ch.trips.size() == 1 && ch.trips[0] == 1 && !ch.pipeline_pragma && ch.ideal_trips.size() <= 1) {
            L.reads.insert(L.reads.end(), ch.reads.begin(), ch.reads.end());
            L.writes.insert(L.writes.end(), ch.writes.begin(), ch.writes.end());
            L.streams.insert(L.streams.end(), ch.streams.begin(), ch.streams.end());
            L.body.insert(L.body.end(), ch.body.begin(), ch.body.end());
            L.recurrence.insert(L.recurrence.end(), ch.recurrence.begin(), ch.recurrence.end());
            L.ideal_per_iteration += ch.ideal_trips_at(0) + ch.ideal_per_iteration;
            notes.push_back(ch.hls_name + ": trip count 1, its body runs in " + L.hls_name + "'s iteration");
            for (auto& g : ch.children) kids.push_back(std::move(g));
        } else {
            kids.push_back(std::move(ch));
        }
    }
    L.children = std::move(kids);
}

LoopSchedule schedule_loops(const KernelLoops& written, const graph::LatencyParams& l, u64 ideal_ii) {
    const auto& ops = table(l);
    LoopSchedule s;
    KernelLoops k = written;
    if (ops.trip_one_vanishes)
        for (auto& L : k.loops) absorb_trip_one(L, s.notes);
    Context c{k, l, ops, ideal_ii, ops.usable_ns(l.clock_mhz > 0 ? l.clock_mhz : 100.0, l.tool), &s.loops};
    for (const auto& L : k.loops) time_loop(c, L, 0);
    std::size_t row = 0;
    for (const auto& L : k.loops) totals(L, s.loops, row, 1);
    for (const auto& t : s.loops)
        if (t.level == 0) s.cycles += t.cycles, s.cycles_ideal += t.cycles_ideal;
    return s;
}

}  // namespace hls4pc::timing
