// An RTL trace held against a simulator dump (crosscheck --rtl-vcd, docs/crosscheck.md):
// the bits of every mapped stream, as the dump directories are compared, and the cycles —
// per stream and frame the first and last transaction and the interval between frames
// beside the simulator's, per stage the measured cycles a frame beside its latency model's.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "check/dump_compare.hpp"
#include "check/rtl_trace.hpp"

namespace hls4pc::check {

// One frame of one stream. Measured cycles count from the reference transaction (the first
// of the earliest mapped stream); the simulator's from its first token on that stream.
struct RtlStreamFrameTiming {
    std::size_t trace_stream = 0;  // index into RtlTrace::streams
    std::uint64_t frame = 0;
    bool complete = false;         // the trace had all its words
    std::uint64_t first = 0, last = 0;  // relative
    std::uint64_t idle = 0, blocked = 0;
    std::optional<std::uint64_t> interval;  // first transaction since the last frame's
    std::optional<FrameCycles> simulated;   // relative, when the dump has cycles
    std::optional<std::uint64_t> simulated_interval;
};

// A stage whose input and output streams are mapped: its cycles a frame measured — from its
// first input transaction to its last output transaction, inclusive — beside its latency
// model's.
struct RtlStageTiming {
    std::string stage, kind, schedule;
    std::string measure;         // "first input to last output", or "" (no whole frame)
    std::string why_not;         // when measure is ""
    std::uint64_t frames = 0;    // frames measured
    double measured = 0;         // cycles a frame, the mean over those frames
    std::uint64_t measured_min = 0, measured_max = 0;
    std::optional<std::uint64_t> model;  // the manifest's cycles_per_frame
    std::uint64_t pixels = 0;    // output pixels a frame (0: layout unknown)
    double input_idle = 0, output_blocked = 0;  // a frame, mean: cycles the stage waited on its neighbours
};

// A frame from the earliest mapped stream's first transaction to the latest's last, measured
// and as the SystemC run that wrote the dump timed it (its tokens' cycles).
struct RtlEndToEnd {
    std::string from, to;  // stream files
    std::uint64_t frames = 0, simulated_frames = 0;  // the trace's whole frames; of which the dump timed
    double measured = 0;              // mean over `frames`
    std::optional<double> simulated;  // mean over `simulated_frames`
};

struct RtlCrosscheck {
    RtlTrace trace;
    DumpComparison bits;
    std::string reference_stream;  // file of the earliest mapped stream
    std::uint64_t reference_cycle = 0;
    std::optional<std::uint64_t> simulated_reference;  // the simulator's first token there
    std::vector<RtlStreamFrameTiming> streams;
    std::vector<RtlStageTiming> stages;
    std::optional<RtlEndToEnd> end_to_end;
    std::vector<std::uint64_t> beyond;  // per trace stream: transactions after the dump's frames
    bool identical() const;             // bits identical, no x/z data, TLAST right
};

// `keep_all`: keep every frame's words (--write-dump), not only the dump's frames.
RtlCrosscheck crosscheck_rtl_trace(const std::string& vcd, const std::string& map_path,
                                   const std::string& expected_dir, const std::string& clock = "",
                                   std::size_t keep_mismatches = 10, bool keep_all = false,
                                   const std::function<void(std::uint64_t, std::uint64_t)>& progress = {});

// The stage timings of a trace against a manifest (what crosscheck_rtl_trace computes;
// calibrate --rtl-vcd reads them too).
std::vector<RtlStageTiming> rtl_stage_timing(const RtlTrace& t, const DumpManifest& m);

}  // namespace hls4pc::check
