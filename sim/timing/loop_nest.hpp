// A kernel's loops as the library writes them, and their schedule (docs/schedules.md).
//
// Each stage kind describes its kernel's loop nest once (LoopSpec: trip counts, pragmas,
// the arrays each iteration touches and how they are partitioned, the operator chain of an
// iteration and of its loop-carried recurrence, and the iterations spec section 8 gives the
// loop). schedule_loops() then times it three ways from that one description:
//   ideal      section 8: `ideal_trips` iterations at the configured II, nothing else;
//   as-written what `hls_tool` builds: pipelined only where a pragma (or Vitis's automatic
//              pipelining) asks; II from memory ports, streams and the recurrence;
//              unpipelined iterations from the operator table; loop entry/exit overhead;
//   report     a synthesis report's loop of the same HLS name replaces the model's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graph/hw_spec.hpp"

namespace hls4pc::timing {

enum class Partition { None, Block, Cyclic, Complete };

// An array of the kernel and its ARRAY_PARTITION (factor: banks for block/cyclic).
struct ArraySpec {
    ArraySpec(std::string n, Partition p = Partition::None, std::uint64_t f = 1, std::string r = "")
        : name(std::move(n)), partition(p), factor(f), remedy(std::move(r)) {}
    std::string name;
    Partition partition = Partition::None;
    std::uint64_t factor = 1;
    std::string remedy;  // the partition that removes its port bound, for reports
};

// How the accesses of one (unrolled) iteration index an array.
enum class Index {
    Consecutive,  // i, i+1, ..., i+n-1 from the unrolled loop variable (i a multiple of n)
    Dynamic,      // data-dependent (idxs[k], sampled_idx[s]): HLS accesses every bank
};

struct Access {
    std::string array;
    std::uint32_t count = 1;  // accesses an iteration
    Index index = Index::Consecutive;
};

// One operator on a chain: its table name ("add", "compare", "select", "mux_level",
// "mul_lut", "mul_dsp", "mem_read", "urem", ...), operand width and how many in series.
struct Op {
    std::string op;
    int width = 32;
    std::uint32_t count = 1;
};

struct LoopSpec {
    std::string name;      // ours, as reports print it: "read", "dist", "scan", ...
    std::string hls_name;  // what an HLS report calls it: the label, or "Loop 5.2.1"
    std::string code;      // where and what, for docs: "urs.hpp:361 for (i = k; i < N; i++) UNROLL factor=PEs"
    int line = 0;          // its line in the library's source (Vitis HLS names unlabeled loops VITIS_LOOP_<line>_<n>)
    // Trips of the rolled loop (after UNROLL) per entry: one value, or one per iteration of
    // the parent (a trip count depending on the parent's index, as `for (i = k; ...)`).
    std::vector<std::uint64_t> trips;
    std::vector<std::uint64_t> ideal_trips;  // section 8's iterations per entry, same shape
    std::uint64_t ideal_per_iteration = 0;   // section 8's iterations a written iteration (absorbed loops')
    bool pipeline_pragma = false;
    std::uint64_t pragma_ii = 1;
    std::vector<Access> reads, writes;  // one iteration's array accesses
    std::vector<std::pair<std::string, std::uint32_t>> streams;  // stream, reads/writes an iteration
    std::vector<Op> body;        // an iteration's dependent chain (after its reads, before its writes)
    std::vector<Op> recurrence;  // the loop-carried chain (bounds a pipelined II)
    std::vector<LoopSpec> children;  // run in order once an iteration, after `body`
    bool flattened = false;  // a perfect nest HLS flattens into this one loop (trips = the product)

    std::uint64_t trips_at(std::size_t parent_iteration) const;
    std::uint64_t ideal_trips_at(std::size_t parent_iteration) const;
    std::uint64_t max_trips() const;
};

struct KernelLoops {
    std::string function;  // the library function: "grouper_urs", "Conv1D_pointwise_mac"
    std::vector<ArraySpec> arrays;
    std::vector<LoopSpec> loops;  // top level, in program order
};

// One loop's schedule, as reports print it.
struct LoopTiming {
    std::string name, hls_name, code;
    int level = 0;                    // nesting depth (0 = top level)
    std::uint64_t trip_count = 0;     // per entry (the largest when it varies)
    std::uint64_t entries = 0;        // times entered a frame
    bool pipelined = false;
    std::string pipelined_reason;     // "PIPELINE II=1", "no PIPELINE pragma (Vivado HLS 2019.2 pipelines only those)"
    std::uint64_t ii = 0;             // pipelined: achieved II; else 0
    std::string ii_reason;            // what bounds it ("dists: 4 accesses on one bank of 2 ports")
    std::uint64_t iteration_latency = 0;  // pipelined: depth; else one iteration's own body
    // What PIPELINE would reach as the loop stands (unpipelined loops too): the larger of the
    // port, stream and recurrence bounds; and without the port bound (a better partition).
    std::uint64_t pipeline_ii = 0, unbanked_ii = 0;
    std::string port_bound;  // "" = the ports do not bound it; else the array and why
    std::string port_remedy; // the bounding array's remedy (ArraySpec::remedy)
    std::uint64_t cycles = 0;         // a frame: every entry, overhead included
    std::uint64_t cycles_ideal = 0;   // the same loop under section 8
    std::uint64_t entry_cycles(std::size_t parent_iteration) const;  // one entry
    std::vector<std::uint64_t> per_entry;  // cycles of one entry by parent iteration (size 1 if constant)
    std::vector<std::uint64_t> per_entry_ideal;
    bool from_report = false;
    bool vanished = false;  // a top-level loop of constant trip count 1: HLS reports no loop
    std::vector<std::string> notes;
};

struct LoopSchedule {
    std::vector<LoopTiming> loops;  // depth first, program order
    std::vector<std::string> notes; // loops HLS removes (constant trip count 1: merged into the parent)
    std::uint64_t cycles = 0;       // the top-level loops' sum (a frame)
    std::uint64_t cycles_ideal = 0;
    const LoopTiming& loop(const std::string& name) const;  // logic_error when absent
};

// The loop nest timed under `l.schedule` (ideal / as-written / report) with `l.tool`,
// `l.ops` and `l.report`; ideal cycles beside each loop whatever the source.
LoopSchedule schedule_loops(const KernelLoops& k, const graph::LatencyParams& l, std::uint64_t ideal_ii);

const char* partition_name(Partition p);

}  // namespace hls4pc::timing
