// `run` as a library call: the accelerator on a data set or synthetic clouds — accuracy of
// the fixed-point pipeline against the float reference (all clouds, functional path, all
// cores), SystemC timing and bits of the first frames (or the functional path alone), the
// resource estimate, and optionally a precision sweep (docs/pipeline.md, docs/accuracy.md).
// Options in, results out: nothing is printed or written here (spdlog logs, and the
// accuracy runs' progress bars on a terminal's stderr); `hls4pc-sim run` parses its
// command line into RunOptions and writes what RunResult holds (app/run_command.cpp).
// Errors in the options or inputs are InputError, naming the `run` option they come from.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "accuracy/evaluation.hpp"
#include "accuracy/metrics.hpp"
#include "graph/graph.hpp"
#include "graph/stream_sink.hpp"
#include "kernels/kernel_common.hpp"
#include "report/accuracy_report.hpp"
#include "report/resources_report.hpp"
#include "report/run_report.hpp"
#include "session/pipeline_setup.hpp"
#include "trace/vcd_writer.hpp"

namespace hls4pc::session {

struct RunOptions {
    PipelineOptions pipeline;
    std::uint64_t frames = 3;  // clouds simulated in SystemC, back to back (the first of the data)
    // --frames was given. A precision sweep runs no SystemC unless asked: by --frames, or by
    // an output only SystemC makes (vcd, size_depths).
    bool frames_given = false;
    std::string data;          // HDF5 data (docs/data.md); "" = the bundled data/procedural40
    bool synthetic = false;    // synthetic clouds instead of a data set (no labels)
    std::uint64_t data_seed = 7;     // of the synthetic clouds
    std::size_t limit = 0;           // only N clouds of the data set (0: all), chosen by `pick`
    std::string pick = "first";      // first | stride | random | balanced (io/cloud_pick.hpp)
    std::uint64_t pick_seed = 0;     // of pick "random"
    std::string selection = "first";  // points of a cloud: "first" or "random" (a seeded subsample)
    std::uint64_t subsample_seed = 0;
    bool functional = false;  // bit-exact outputs only, no SystemC timing
    int threads = (int)std::max(1u, std::thread::hardware_concurrency());  // of the accuracy run
    // Every stream of the timed frames: called once the graph is built, with it, the number
    // of timed frames and the path that runs them ("systemc", "functional"); the sink it
    // returns (the caller's) receives each stream as the run goes (run --dump-dir).
    std::function<graph::StreamSink*(const graph::Graph&, std::uint64_t frames, const std::string& source)> stream_sink;
    bool vcd = false;              // trace FIFO occupancy and stage states (RunResult::vcd)
    bool vcd_clock = false;        // with a clk variable: two value changes a cycle (trace/vcd_writer.hpp)
    bool fifo_search = true;       // search each FIFO's smallest depth (SystemC runs)
    bool size_depths = false;      // and depths that keep the throughput together (RunResult::sized_depths)
    std::uint64_t max_cycles = 0;  // stop the simulation there (0: automatic)
    std::string precision;         // "W/A": the float weights re-quantized ("" = as given)
    std::string precision_sweep;   // a list of W/A, each run over the data ("" = no sweep)
    bool float_only = false;       // the float reference alone
    bool no_float = false;         // no float reference beside the fixed-point run
    bool with_float = false;       // functional runs: the float reference beside them too
    std::size_t compare_frames = 4;  // frames for the per-layer fixed-vs-float errors
};

// RunOptions::float_only: the float reference alone, no fixed-point pipeline.
struct FloatReferenceRun {
    std::string model, weights, data_source;
    std::vector<std::int64_t> predicted;
    std::vector<int> labels;  // the data's, when it has them
    std::optional<accuracy::ClassificationMetrics> metrics;  // when labelled
    double seconds = 0;
};

// The FIFO depths a SystemC run sized (RunOptions::size_depths, `run --write-depths`): per
// graph channel, in words, depths that keep the run's throughput all at once — the searched
// minima when together they do, else reduced FIFO by FIFO from the run's depths
// (systemc::joint_min_depths); the run's depths (configured, or auto) when nothing was
// searched.
struct SizedFifoDepths {
    std::vector<std::uint64_t> words;  // per graph channel
    std::string kind;                  // "the min depths", "jointly reduced depths", "the run's depths"
    std::string origin;                // one sentence: how they were found
};

struct RunResult {
    std::optional<FloatReferenceRun> float_reference;  // set: a float-only run, nothing below is

    // Held by pointer so that `summary`, which points at them, stays valid when the result moves.
    std::unique_ptr<const graph::Graph> graph;
    std::unique_ptr<const accuracy::Evaluation> evaluation;  // accuracy runs (a data set), else null
    // A functional run without a data set: its frames (summary.functional points here or
    // at evaluation->fixed).
    std::unique_ptr<const std::vector<functional::FrameResult>> functional_frames;
    report::RunSummary summary;                 // the timing and bits (its mode: "systemc" or "functional")
    report::ResourceReport resources;           // at the run's FIFO depths and throughput
    std::vector<report::SweepRow> precision_sweep;
    std::unique_ptr<trace::VcdWriter> vcd;             // the `vcd` option: the SystemC run's trace
    std::optional<SizedFifoDepths> sized_depths;        // size_depths, SystemC runs (a functional run has no FIFOs)
};

RunResult run_session(RunOptions options);

}  // namespace hls4pc::session
