// What the kinds' descriptors (sim/stages/<kind>.cpp) share: the documentation of the
// library's format keys, calibrate's parameter readers and the registration of a
// descriptor for its config type.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "export/hls_defines.hpp"
#include "export/hls_stage_emitter.hpp"
#include "functional/stage_kernel.hpp"
#include "graph/stage_kind.hpp"
#include "io/yaml_config.hpp"
#include "resources/resource_model_of.hpp"
#include "stages/stage_command.hpp"
#include "timing/models.hpp"

namespace hls4pc::stages {

using kernels::Frame;

// `<X>Precision`, `<X>IntPrecision` (+ our `<X>Quant`, `<X>Overflow`, `<X>Signed`): one
// documented parameter for the group.
inline graph::ParamDoc format_param(const std::string& prefix, const std::string& fallback, const std::string& doc) {
    return {prefix + "{Precision,IntPrecision,Quant,Overflow,Signed}", "format", fallback,
            doc + " (Precision, IntPrecision; modes default to AP_RND_ZERO, AP_WRAP, Signed to true)"};
}

// calibrate: a bit count read as an 8..-bit signed format (only widths matter to the
// resource models).
inline fx::Format calibration_format(int bits) { return fx::Format::make(bits, std::max(1, std::min(bits, 3)), true); }
inline int calibration_int(io::ConfigNode& n, const std::string& key) { return (int)n.integer(key, 1, 10000000); }
inline int calibration_int(io::ConfigNode& n, const std::string& key, int fallback) {
    return (int)n.integer(key, fallback, 1, 10000000);
}
// A kernel's validate() names the field; calibrate adds where the parameters came from.
template <class Config>
void validate_for_calibration(const Config& c, io::ConfigNode& n) {
    try {
        c.validate();
    } catch (const InputError& e) {
        throw InputError(n.file() + ": " + e.what());
    }
}

// The pixel count and the formats every pixel-wise kind exports.
// "W, I": a format as the library's (Precision, IntPrecision) template arguments.
inline std::string width_int(const fx::Format& f) { return std::to_string(f.width) + ", " + std::to_string(f.int_bits); }

inline void pixel_defines(hls::Defines& d, const graph::StageNode& s, int channels, int simd) {
    d.add("CH", channels);
    d.add("SIMD", simd);
    d.add("PIXELS", s.pixels_in);
}

// `stage KIND` of a one-in, one-out kind converting SIMD lanes of Input into Output a word
// (relu, requant): the pixel stream's shape, the two formats, the frames one by one through
// `kernel(cfg, frame, counters*)`.
template <class Config, class Counters, class Kernel>
StageOutputs run_lanewise(StageParams& p, const StagePaths& paths, Kernel kernel) {
    const PixelStream shape = PixelStream::read(p);
    Config cfg;
    cfg.channels = shape.channels;
    cfg.simd = shape.simd;
    cfg.input = p.format("Input", kRndZero, kWrap);
    cfg.output = p.format("Output", kRndZero, kWrap);
    p.reject_unknown_keys();
    shape.check(p);
    cfg.validate();
    StageOutputs r;
    const Frame in = read_frames(paths.in, cfg.simd, cfg.input, shape.words_per_frame(), PixelStream::kFrame, &r.frames);
    const Frame out = frame_by_frame(in, in.size() / r.frames, [&](const Frame& f) {
        Counters c;
        Frame o = kernel(cfg, f, &c);
        accumulate(r.overflows, c.overflows());
        return o;
    });
    r.out = kernels::pack(out, cfg.simd, cfg.output);
    return r;
}

// A kind's descriptor from its documentation and its pieces: the kernel binding `Kernel`
// (a functional::StageKernel constructed from the stage), its latency and resource models
// (kept for the program's life, as the descriptor is), its export block, its calibrate
// stage and its `stage` variants.
template <class Kernel>
graph::StageKindDescriptor describe(graph::StageKindDocs docs, std::unique_ptr<timing::LatencyModel> latency,
                                    std::unique_ptr<resources::ResourceModelOf> resources,
                                    void (*hls_defines)(hls::Defines&, const graph::StageNode&),
                                    graph::StageNode (*calibration_stage)(io::ConfigNode&),
                                    const std::vector<StageCommandVariant>& stage_command,
                                    void (*hls_stage)(hls::StageEmitter&, const graph::StageNode&)) {
    graph::StageKindDescriptor d;
    static_cast<graph::StageKindDocs&>(d) = std::move(docs);
    d.latency = latency.release();
    d.resources = resources.release();
    d.make_kernel = [](const graph::StageNode& n) -> std::unique_ptr<functional::StageKernel> {
        return std::make_unique<Kernel>(n);
    };
    d.hls_defines = hls_defines;
    d.hls_stage = hls_stage;
    d.calibration_stage = calibration_stage;
    d.stage_command = &stage_command;
    return d;
}

}  // namespace hls4pc::stages
