// A dump directory: every stream between stages of the first N frames, one hex dump a
// stream (docs/dump-format.md), laid out as
//   <dir>/manifest.json              what each stream is (stage, port, lanes, format, words)
//   <dir>/<frame>/<index>_<stage>_<port>.hex
// Streams are named after the stage and output port that write them, `input` being the
// point source; <index> is the stream's place in dataflow order (producers in topological
// order), zero-padded, so a directory listing reads upstream to downstream. This is what
// `run --dump-dir` writes and `crosscheck --expected-dir` reads (docs/crosscheck.md).
#pragma once

#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "fixed/format.hpp"
#include "graph/graph.hpp"
#include "graph/stream_sink.hpp"
#include "kernels/kernel_common.hpp"
#include "util/staged_directory.hpp"

namespace hls4pc::check {

inline constexpr const char* kDumpManifest = "manifest.json";
inline constexpr const char* kDumpSchema = "hls4pc-sim/dump/1";

// The simulator's cycles of one frame of a stream: its first and last transfer. A SystemC
// run's are token times — a pixel is written when its last word is — so `first` is the
// first pixel's last word; an RTL trace's (crosscheck --write-dump) are word times.
struct FrameCycles {
    std::uint64_t first = 0, last = 0;
};

// What a stage's latency model says (the run's schedule source), written beside the streams
// so a trace compared with the dump is held against the same configuration.
struct StageCycles {
    std::string stage, kind;
    std::string schedule;                // "ideal", "as-written", "report"
    std::uint64_t cycles_per_frame = 0;  // busy when never stalled, fill included
    std::uint64_t cycles_ideal = 0;      // the same under the ideal schedule
};

struct DumpStream {
    int index = 0;          // dataflow order
    std::string file;       // "<index>_<stage>_<port>.hex", relative to a frame directory
    std::string stage;      // producer stage ("input" for the point source)
    std::string kind;       // the producer's kind ("source", "mvau", ...)
    std::string port;       // "out0", "out1", ...
    std::string consumer;   // the stage reading it ("output" for the label sink)
    std::string consumer_port;  // "in0", ...
    std::string channel;    // the graph's channel name (hw config fifo.depths key)
    int lanes = 1;
    fx::Format format;      // of each lane
    std::uint64_t words = 0;  // a frame
    // Values a pixel when the stream is pixel-major with the channels in order — word w,
    // lane l holds channel (w % (channels/lanes))*lanes + l of pixel w / (channels/lanes),
    // as every stream between the graph's stages does; 0 = unknown (a manifest written
    // before the field, or a stream laid out otherwise).
    int channels = 0;
    std::vector<FrameCycles> cycles;  // a frame each, when the writer knew them (SystemC runs, RTL traces)
};

// Where a lane of a dumped stream sits in its frame, when the manifest says (channels).
struct LanePlace {
    std::uint64_t pixel = 0;
    int channel = 0;
};
std::optional<LanePlace> lane_place(const DumpStream& s, std::uint64_t word, int lane);

struct DumpManifest {
    std::string dir;  // where it was read from (errors)
    std::string model, hw, weights, source;
    std::uint64_t frames = 0;
    std::vector<DumpStream> streams;  // in dataflow order
    std::vector<StageCycles> stages;  // the latency models' figures, when the writer gave them
    const DumpStream* find(const std::string& file_stem) const;  // by file name without ".hex"
};

// The manifest.json text of `m` (dir is not written).
std::string dump_manifest_text(const DumpManifest& m);

// The streams of a graph in dataflow order; `channel_of[i]` is the graph channel of stream i.
std::vector<DumpStream> dump_streams(const graph::Graph& g, std::vector<int>* channel_of = nullptr);

// Writes a dump directory as a run goes: each stream's hex dump when the run hands it over
// (graph::StreamSink), so the run holds the frames in flight, not every frame. `source`
// says which path ran ("systemc", "functional"). Writes into the staging directory; the
// caller commits it after finish(), so the directory appears whole or not at all.
class DumpWriter final : public graph::StreamSink {
public:
    DumpWriter(StagedDirectory& out, const graph::Graph& g, std::uint64_t frames, std::string source);
    void stream_done(std::uint64_t frame, std::size_t channel, kernels::Frame&& values) noexcept override;
    void stream_cycles(std::uint64_t frame, std::size_t channel, std::uint64_t first, std::uint64_t last) noexcept override;
    // The stages' latency-model figures for the manifest (the session computes them).
    void set_stage_cycles(std::vector<StageCycles> stages) { stages_ = std::move(stages); }
    // Rethrows the first write's failure, checks that every stream of every frame came,
    // then writes the manifest.
    void finish();

private:
    StagedDirectory& out_;
    const graph::Graph& g_;
    std::uint64_t frames_;
    std::string source_;
    std::vector<DumpStream> streams_;
    std::vector<int> stream_of_channel_;
    std::vector<StageCycles> stages_;
    std::uint64_t written_ = 0;
    std::exception_ptr failure_;
};

// The manifest.json text of a dump directory of `frames` frames of g's streams (what
// DumpWriter writes; an exported HLS project's testbench writes the same).
std::string dump_manifest_text(const graph::Graph& g, std::uint64_t frames, const std::string& source);

// Reads and validates <dir>/manifest.json; errors name the file, the stream and the field.
DumpManifest read_dump_manifest(const std::string& dir);

// "<frame>/<file>".
std::string dump_stream_path(std::uint64_t frame, const DumpStream& s);

}  // namespace hls4pc::check
