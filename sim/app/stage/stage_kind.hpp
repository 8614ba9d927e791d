// One `stage` kind: a name, its ports, and a function that reads its parameters, runs the
// kernel on the input dumps and returns the output streams. Outputs are written only after
// the kernel finished, so a failure never leaves a partial output file.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/stage/stage_params.hpp"
#include "fixed/format.hpp"
#include "fixed/packed_stream.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::app::stage {

// Paths given on the command line; empty when not given.
struct StagePaths {
    std::string in, in2, weights, bias, out, out2;
};

struct StageOutputs {
    fx::PackedStream out;
    fx::PackedStream out2;  // empty (no lanes) when the kind has one output
    kernels::OverflowCounts overflows;  // summed over all frames of the stream
    std::size_t frames = 0;
};

struct StageKind {
    std::string name;
    std::string summary;
    bool needs_in2 = false, needs_weights = false, has_out2 = false;
    std::function<StageOutputs(StageParams&, const StagePaths&)> run;
    bool needs_in = true;  // false: the kind generates its stream (urs)
};

void add_arith_stage_kinds(std::vector<StageKind>& kinds);     // stage_kinds_arith.cpp
void add_sampling_stage_kinds(std::vector<StageKind>& kinds);  // stage_kinds_sampling.cpp

// Helpers for the kinds.
// Reads a dump of `lanes` x `format` and unpacks it to raws.
kernels::Frame read_stream(const std::string& path, int lanes, const fx::Format& format);
// The number of frames in a stream of `words` words where one frame is `words_per_frame`;
// an InputError naming `path` unless it is a whole, non-zero number.
std::size_t whole_frames(const std::string& path, std::size_t words, std::size_t words_per_frame,
                         const std::string& what_a_frame_is);
// Adds `more` into `sum` by conversion name.
void accumulate(kernels::OverflowCounts& sum, const kernels::OverflowCounts& more);

}  // namespace hls4pc::app::stage
