// The AXI-stream transactions of an RTL trace (a VCD from Vivado/Vitis cosim, Verilator or
// Icarus), stream by stream, as a dump directory's streams: a transaction is a rising edge
// of the map's clock where TVALID and TREADY are both 1, sampled with the values the
// signals had before the edge (what the flip-flops see). Cycle 0 is the trace's first
// rising edge. Frames are the manifest's: transaction n belongs to frame n / words.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "check/dump_directory.hpp"
#include "check/rtl_trace_map.hpp"
#include "fixed/packed_stream.hpp"

namespace hls4pc::check {

// One frame of a stream as the trace shows it: its first and last transaction, and the
// edges between them where the stream did not move — TVALID low (the producer had nothing:
// `idle`) or TVALID high with TREADY low (the consumer held it: `blocked`).
struct RtlFrame {
    std::uint64_t first = 0, last = 0;
    std::uint64_t idle = 0, blocked = 0;
    std::uint64_t words = 0;  // < the manifest's words: the trace ended inside the frame
};

struct RtlStream {
    std::size_t stream = 0;  // index into the manifest's streams
    std::string tdata;       // the map's signal names, for the report
    int tdata_bits = 0;
    std::uint64_t transactions = 0;  // all the trace has
    fx::PackedStream words;  // the transactions kept (read_rtl_trace's keep_frames), in order
    std::vector<std::uint64_t> cycles;  // the edge of each kept one
    std::vector<RtlFrame> frames;
    std::uint64_t unknown_words = 0, first_unknown_cycle = 0;  // TDATA with x/z bits (read as 0 and 1)
    std::uint64_t unknown_handshakes = 0;                      // edges with TVALID or TREADY x/z
    std::uint64_t tlast_wrong = 0, first_tlast_wrong_word = 0;  // TLAST not exactly on frames' last words
    bool has_tlast = false;
};

struct RtlTrace {
    std::string vcd, map, clock, timescale;
    std::uint64_t bytes = 0;
    double seconds = 0;
    std::uint64_t edges = 0;           // rising edges of the clock
    std::uint64_t edges_in_reset = 0;  // of which the reset held
    std::uint64_t edges_dumped_off = 0;  // of which the trace was off ($dumpoff) yet showed the clock
    std::uint64_t dumpoffs = 0;          // $dumpoff sections: what happened in them is not in the trace
    std::vector<RtlStream> streams;    // the map's, in dataflow order
};

// Reads the trace once, in memory bounded by what it keeps: the words and edges of the
// first `keep_frames` frames a stream (0: all; every frame's RtlFrame either way). `clock`
// replaces the map's when not empty. Throws InputError naming the map's field for a signal the trace
// lacks (with its nearest name), a stream the manifest lacks, a TDATA narrower than the
// stream's words, a 1-bit signal that is a vector; the VCD reader's errors name the line.
RtlTrace read_rtl_trace(const std::string& vcd, const RtlTraceMap& map, const DumpManifest& expected,
                        const std::string& clock = "", std::uint64_t keep_frames = 0,
                        const std::function<void(std::uint64_t, std::uint64_t)>& progress = {});

// The transactions of frame f of a trace's stream (the whole frame or what the trace had).
fx::PackedStream rtl_frame_words(const RtlStream& s, const DumpManifest& m, std::uint64_t frame);

// Writes the trace as a dump directory (into a staging path the caller commits): the
// mapped streams' hex dumps of the frames kept, a `<file stem>.cycles` beside each (the edge of each word, a
// line a word), and a manifest of those streams with their measured cycles.
void write_rtl_dump(StagedDirectory& out, const RtlTrace& t, const DumpManifest& expected);

}  // namespace hls4pc::check
