// Data-width converter (StreamingDataWidthConverter): kernels/dwc.hpp, timing/dwc.cpp, resources/dwc.cpp, docs/stages/dwc.md.
#include "fixed/hex_dump.hpp"
#include "kernels/dwc.hpp"
#include "stages/descriptor_support.hpp"

namespace hls4pc::stages {
namespace {

class DwcKernel final : public functional::StageKernel {
public:
    explicit DwcKernel(const graph::StageNode& n) : cfg_(std::get<kernels::DwcConfig>(n.config)) {}
    void run(const std::array<const kernels::Frame*, 2>& in, std::array<kernels::Frame, 2>& out,
             functional::StageCounters&) override {
        (void)kernels::dwc_check(cfg_, *in[0]);  // the values pass unchanged: a DWC only regroups lanes
        out[0].assign(in[0]->begin(), in[0]->end());
    }
    void run_owned(std::array<kernels::Frame, 2>& in, std::array<kernels::Frame, 2>& out,
                   functional::StageCounters&) override {
        // The pipeline's path: the shape is checked here, the raws by the consumer, which
        // reads this channel's format and checks its input raws itself (every kind but split
        // and dwc does) — one pass over the frame instead of two.
        cfg_.validate();
        kernels::items_of(in[0].size(), (std::size_t)cfg_.channels, "dwc input", "pixel");
        out[0].swap(in[0]);
    }

private:
    kernels::DwcConfig cfg_;
};

void dwc_defines(hls::Defines& d, const graph::StageNode& s) {
    const auto& c = std::get<kernels::DwcConfig>(s.config);
    d.add("CH", c.channels);
    d.add("IN_WIDTH", c.in_word_bits(), "bits a word in");
    d.add("OUT_WIDTH", c.out_word_bits(), "bits a word out");
    d.add("PIXELS", s.pixels_in);
    d.format("FORMAT", c.format);
}

graph::StageNode dwc_calibration(io::ConfigNode& p) {
    kernels::DwcConfig c;
    c.channels = calibration_int(p, "channels");
    c.in_lanes = calibration_int(p, "in_lanes");
    c.out_lanes = calibration_int(p, "out_lanes");
    c.format = calibration_format(calibration_int(p, "bits", 8));
    c.validate(p.file());
    graph::StageNode n;
    n.config = c;
    return n;
}

StageOutputs run_dwc(StageParams& p, const StagePaths& paths) {
    kernels::DwcConfig cfg;
    cfg.channels = p.integer("IFMChannels");
    const int dim = p.integer("IFMDim");
    const int in_width = p.integer("InWidth"), out_width = p.integer("OutWidth");
    cfg.format = p.format("Input", kRndZero, kWrap);
    p.reject_unknown_keys();
    require_positive(p, "IFMDim", dim);
    for (auto [key, v] : {std::pair{"InWidth", in_width}, {"OutWidth", out_width}})
        if (v < 1 || v % cfg.format.width != 0)
            p.fail(key, std::to_string(v), "a positive multiple of InputPrecision (" + std::to_string(cfg.format.width) + " bits)");
    cfg.in_lanes = in_width / cfg.format.width;
    cfg.out_lanes = out_width / cfg.format.width;
    cfg.validate();
    StageOutputs r;
    const fx::PackedStream in = fx::read_hex_dump(paths.in, cfg.in_lanes, cfg.format.width);
    r.frames = whole_frames(paths.in, in.size(), kernels::dwc_words_in(cfg, (std::size_t)dim),
                            "IFMDim pixels of IFMChannels*InputPrecision/InWidth words");
    r.out = kernels::dwc_words(cfg, in);
    return r;
}

const std::vector<StageCommandVariant> dwc_commands = {
    {"default", "data-width converter between InWidth and OutWidth bit words", false, false, false, run_dwc, true, {}},
};

// Glue: the data-width converter (hls4pc_glue::dwc, through lcm(in, out) lanes).
void dwc_hls_stage(hls::StageEmitter& e, const graph::StageNode& s) {
    const auto& c = std::get<kernels::DwcConfig>(s.config);
    const std::uint64_t groups = s.pixels_in * (std::uint64_t)(c.channels / c.lcm_lanes());
    e.line("hls4pc_glue::dwc<" + std::to_string(groups) + ", " + std::to_string(c.in_lanes) + ", " +
           std::to_string(c.out_lanes) + ", " + std::to_string(c.lcm_lanes()) + ", " + std::to_string(c.format.width) +
           ">(in0, out0);");
}

}  // namespace
}  // namespace hls4pc::stages

template <>
const hls4pc::graph::StageKindDescriptor& hls4pc::graph::descriptor_of<hls4pc::kernels::DwcConfig>() {
    using namespace hls4pc;
    static const StageKindDescriptor d = stages::describe<stages::DwcKernel>(
        {
        "dwc",
        "data-width converter: regroups lanes between a producer's PE and a consumer's SIMD, values unchanged",
        "StreamingDataWidthConverter (FINN); inserted by the simulator",
        "docs/stages/dwc.md",
        {"streamingdatawidthconverter"},
        {{"IFMChannels", "int", "", "values a pixel (DwcConfig::channels)"},
         {"IFMDim", "int", "", "pixels a frame (`stage` only)"},
         {"InWidth", "int", "", "bits a word in: in_lanes x the lane width"},
         {"OutWidth", "int", "", "bits a word out: out_lanes x the lane width"},
         stages::format_param("Input", "", "the lane format (both sides)")},
        {{"in0", "InWidth-bit words, C/in_lanes a pixel"}},
        {{"out0", "OutWidth-bit words, C/out_lanes a pixel, the same values in the same order"}},
        {},
        {{"channels", "int", "", "C"}, {"in_lanes", "int", "", "lanes a word in"}, {"out_lanes", "int", "", "lanes a word out"},
         {"bits", "int", "8", "lane width"}}},
        timing::make_dwc_latency(), resources::make_dwc_resources(), stages::dwc_defines,
        stages::dwc_calibration, stages::dwc_commands, stages::dwc_hls_stage);
    return d;
}
