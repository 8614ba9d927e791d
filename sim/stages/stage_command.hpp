// `stage KIND [--variant V]`: a variant of a stage kind (graph/stage_kind.hpp) runs one
// kernel on dumped streams: its ports, and a function that reads its parameters (the
// library's template parameters), runs the kernel on the input dumps and returns the output
// streams. Outputs are written only after the kernel finished, so a failure never leaves a
// partial output file. Each kind's variants are listed in its descriptor (sim/stages/<kind>.cpp).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "stages/stage_params.hpp"
#include "fixed/format.hpp"
#include "fixed/packed_stream.hpp"
#include "kernels/kernel_common.hpp"
#include "util/error.hpp"

namespace hls4pc::stages {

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

using StageRun = std::function<StageOutputs(StageParams&, const StagePaths&)>;

struct StageCommandVariant {
    std::string variant;  // "conv", "fc", ...; the kind's first variant is its default
    std::string summary;
    bool needs_in2 = false, needs_weights = false, has_out2 = false;
    StageRun run;
    bool needs_in = true;  // false: the variant generates its stream (the grouper's urs sampling)
    std::vector<std::string> old_names;  // the names `stage` took before kinds had variants ("mvau-conv")
};

// Helpers for the kinds.
// Reads a dump of `lanes` x `format` and unpacks it to raws.
kernels::Frame read_stream(const std::string& path, int lanes, const fx::Format& format);
// The number of frames in a stream of `words` words where one frame is `words_per_frame`;
// an InputError naming `path` unless it is a whole, non-zero number.
std::size_t whole_frames(const std::string& path, std::size_t words, std::size_t words_per_frame,
                         const std::string& what_a_frame_is);
// Adds `more` into `sum` by conversion name.
void accumulate(kernels::OverflowCounts& sum, const kernels::OverflowCounts& more);

// The library's default modes of a format key group (spec section 3).
inline constexpr fx::Quant kRndZero = fx::Quant::RND_ZERO;
inline constexpr fx::Overflow kWrap = fx::Overflow::WRAP;
// Runs `per_frame` on consecutive slices of `in` (values_per_frame each) and concatenates.
kernels::Frame frame_by_frame(const kernels::Frame& in, std::size_t values_per_frame,
                              const std::function<kernels::Frame(const kernels::Frame&)>& per_frame);
// Reads a stream of `lanes` x `format` that must hold whole frames of `words_per_frame`.
kernels::Frame read_frames(const std::string& path, int lanes, const fx::Format& format, std::size_t words_per_frame,
                           const std::string& what_a_frame_is, std::size_t* frames);
void require_value(const StageParams& p, const std::string& key, int value, int wanted, const std::string& why);
void require_positive(const StageParams& p, const std::string& key, int value);

// The shape every element-wise stage shares: IFMDim pixels of IFMChannels values in words of
// SIMDWidth lanes. The keys are read here; checked by check() once all keys are read.
struct PixelStream {
    int channels = 0, dim = 0, simd = 0;
    static PixelStream read(StageParams& p) {
        PixelStream s;
        s.channels = p.integer("IFMChannels");
        s.dim = p.integer("IFMDim");
        s.simd = p.integer("SIMDWidth");
        return s;
    }
    void check(const StageParams& p) const {
        require_positive(p, "IFMDim", dim);
        require_positive(p, "SIMDWidth", simd);
        p.require_divides("SIMDWidth", simd, "IFMChannels", channels);
    }
    std::size_t words_per_frame() const { return (std::size_t)dim * (std::size_t)(channels / simd); }
    static constexpr const char* kFrame = "IFMDim pixels of IFMChannels/SIMDWidth words";
};

}  // namespace hls4pc::stages
