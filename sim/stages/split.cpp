// Split (DuplicateStreams): timing/split.cpp, resources/split.cpp, docs/stages/split.md.
#include "stages/descriptor_support.hpp"

namespace hls4pc::stages {
namespace {

class SplitKernel final : public functional::StageKernel {
public:
    explicit SplitKernel(const graph::StageNode&) {}
    void run(const std::array<const kernels::Frame*, 2>& in, std::array<kernels::Frame, 2>& out,
             functional::StageCounters&) override {
        out[0].assign(in[0]->begin(), in[0]->end());
        out[1].assign(in[0]->begin(), in[0]->end());
    }
    void run_owned(std::array<kernels::Frame, 2>& in, std::array<kernels::Frame, 2>& out,
                   functional::StageCounters&) override {
        out[0].assign(in[0].begin(), in[0].end());
        out[1].swap(in[0]);
    }
};

void split_defines(hls::Defines& d, const graph::StageNode& s) {
    const auto& c = std::get<graph::SplitConfig>(s.config);
    d.add("CH", c.channels);
    d.add("LANES", c.lanes);
    d.add("PIXELS", s.pixels_in);
    d.format("FORMAT", c.format);
}

graph::StageNode split_calibration(io::ConfigNode& p) {
    graph::SplitConfig c;
    c.channels = calibration_int(p, "channels");
    c.lanes = calibration_int(p, "lanes");
    c.format = calibration_format(calibration_int(p, "bits", 8));
    if (c.channels % c.lanes) throw InputError(p.where("lanes") + ": lanes must divide channels");
    graph::StageNode n;
    n.config = c;
    return n;
}

StageOutputs run_split(StageParams& p, const StagePaths& paths) {
    const PixelStream shape = PixelStream::read(p);
    const fx::Format format = p.format("Input", kRndZero, kWrap);
    p.reject_unknown_keys();
    shape.check(p);
    StageOutputs r;
    const Frame in = read_frames(paths.in, shape.simd, format, shape.words_per_frame(), PixelStream::kFrame, &r.frames);
    r.out = kernels::pack(in, shape.simd, format);
    r.out2 = r.out;
    return r;
}

const std::vector<StageCommandVariant> split_commands = {
    {"default", "one stream copied to two (--out and --out2)", false, false, true, run_split, true, {}},
};

// Glue: one stream to two (hls4pc_glue::split).
void split_hls_stage(hls::StageEmitter& e, const graph::StageNode& s) {
    const auto& c = std::get<graph::SplitConfig>(s.config);
    const std::uint64_t words = s.pixels_in * (std::uint64_t)(c.channels / c.lanes);
    e.line("hls4pc_glue::split<" + std::to_string(words) + ", " + std::to_string(e.in_bits(0)) + ">(in0, out0, out1);");
}

}  // namespace
}  // namespace hls4pc::stages

template <>
const hls4pc::graph::StageKindDescriptor& hls4pc::graph::descriptor_of<hls4pc::graph::SplitConfig>() {
    using namespace hls4pc;
    static const StageKindDescriptor d = stages::describe<stages::SplitKernel>(
        {
        "split",
        "one stream copied to two outputs (the points to the embedding and the grouper; a residual's bypass)",
        "DuplicateStreams (FINN)",
        "docs/stages/split.md",
        {"duplicatestreams"},
        {{"IFMChannels", "int", "", "values a pixel (SplitConfig::channels)"},
         {"IFMDim", "int", "", "pixels a frame (`stage` only)"},
         {"SIMDWidth", "int", "", "lanes a word (SplitConfig::lanes); divides IFMChannels"},
         stages::format_param("Input", "", "the lanes (both outputs the same)")},
        {{"in0", "lanes of the format a word, C/lanes words a pixel"}},
        {{"out0", "the same words as in0"}, {"out1", "the same words as in0"}},
        {},
        {{"channels", "int", "", "C"}, {"lanes", "int", "", "lanes a word; divides channels"},
         {"bits", "int", "8", "lane width"}}},
        timing::make_split_latency(), resources::make_split_resources(), stages::split_defines,
        stages::split_calibration, stages::split_commands, stages::split_hls_stage);
    return d;
}
