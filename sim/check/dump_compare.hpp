// Two dump directories compared stream by stream (docs/crosscheck.md): the expected one
// from the simulator (with its manifest), the actual one from an HLS C simulation, an RTL
// co-simulation or the board, laid out the same way. Streams are matched by name; a stream
// the actual side lacks is listed, not fatal. The place to look is the earliest differing
// stream in dataflow order: its producer is the first stage whose output departs while
// its inputs (upstream) still agree.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "check/dump_directory.hpp"
#include "check/stream_compare.hpp"

namespace hls4pc::check {

enum class StreamStatus { Identical, Different, Missing };

struct StreamResult {
    std::uint64_t frame = 0;
    std::size_t stream = 0;  // index into DumpComparison::expected.streams
    StreamStatus status = StreamStatus::Missing;
    StreamComparison comparison;  // when not missing
};

struct FirstDifference {
    std::size_t result = 0;  // index into DumpComparison::results
    // What the producer's input streams (same frame) did: "identical", "different",
    // "missing" (some were not in the actual directory) or "none" (the point source).
    std::string inputs;
};

struct DumpComparison {
    DumpManifest expected;
    std::string actual_dir;
    std::vector<StreamResult> results;    // frame by frame, each in dataflow order
    std::vector<std::string> unexpected;  // .hex files of the actual side matching no stream
    std::optional<FirstDifference> first;
    std::size_t count(StreamStatus s) const;
    bool identical() const { return count(StreamStatus::Different) == 0; }  // missing streams aside
};

// Throws InputError for a bad manifest, an unreadable or malformed dump (file and line),
// or an actual directory holding none of the expected streams.
DumpComparison compare_dump_directories(const std::string& expected_dir, const std::string& actual_dir,
                                        std::size_t keep_mismatches = 10);

// The same against any source of the actual side (an RTL trace's transactions): the given
// streams (indices into expected.streams; all when empty) of every frame; `actual` returns
// nothing for a stream it lacks. `actual_name` is what the report calls that side.
using ActualStreamSource = std::function<std::optional<fx::PackedStream>(std::uint64_t frame, std::size_t stream)>;
DumpComparison compare_dump_streams(DumpManifest expected, const std::string& actual_name,
                                    const std::vector<std::size_t>& streams, const ActualStreamSource& actual,
                                    std::size_t keep_mismatches = 10);

}  // namespace hls4pc::check
