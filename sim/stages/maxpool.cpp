// Max-pool (MaxPool1D; neighbour and global max): kernels/maxpool.hpp, timing/maxpool.cpp, resources/maxpool.cpp, docs/stages/maxpool.md.
#include "kernels/maxpool.hpp"
#include "stages/descriptor_support.hpp"

namespace hls4pc::stages {
namespace {

class MaxPoolKernel final : public functional::StageKernel {
public:
    explicit MaxPoolKernel(const graph::StageNode& n) : cfg_(std::get<kernels::MaxPoolConfig>(n.config)) {}
    void run(const std::array<const kernels::Frame*, 2>& in, std::array<kernels::Frame, 2>& out,
             functional::StageCounters& c) override {
        kernels::MaxPoolCounters m;
        kernels::maxpool_windowed(cfg_, *in[0], out[0], &m);
        c.add(m.overflows());
    }

private:
    kernels::MaxPoolConfig cfg_;
};

void maxpool_defines(hls::Defines& d, const graph::StageNode& s) {
    const auto& c = std::get<kernels::MaxPoolConfig>(s.config);
    d.add("CH", c.channels);
    d.add("SIMD", c.simd);
    d.add("WINDOW", c.window, "pixels reduced into one");
    d.add("PIXELS", s.pixels_in, "input pixels a frame");
    d.format("INPUT", c.input);
    d.format("OUTPUT", c.output);
}

graph::StageNode maxpool_calibration(io::ConfigNode& p) {
    kernels::MaxPoolConfig c;
    c.channels = calibration_int(p, "channels");
    c.simd = calibration_int(p, "simd");
    c.window = calibration_int(p, "window", 2);
    c.input = c.output = calibration_format(calibration_int(p, "bits", 8));
    c.validate(p.file());
    graph::StageNode n;
    n.config = c;
    return n;
}

StageOutputs run_maxpool(StageParams& p, const StagePaths& paths, bool windowed) {
    const int k = p.integer("KernelDim");
    const PixelStream shape = PixelStream::read(p);
    const int stride = p.integer("Stride"), padding = p.integer("Padding");
    const int ofm_ch = p.integer("OFMChannels"), ofm_dim = p.integer("OFMDim");
    kernels::MaxPoolConfig cfg;
    cfg.channels = shape.channels;
    cfg.simd = shape.simd;
    cfg.input = p.format("Input", kRndZero, kWrap);
    cfg.output = p.format("Output", kRndZero, kWrap);
    p.reject_unknown_keys();
    if (!windowed) require_value(p, "KernelDim", k, 2, "the library's MaxPool1D pools pairs");
    require_positive(p, "KernelDim", k);
    shape.check(p);
    require_value(p, "Stride", stride, k, "non-overlapping windows: Stride = KernelDim");
    require_value(p, "Padding", padding, 0, "no padding");
    require_value(p, "OFMChannels", ofm_ch, cfg.channels, "pooling keeps the channels");
    require_value(p, "OFMDim", ofm_dim, shape.dim / k, "IFMDim / KernelDim");
    if (windowed && shape.dim % k != 0)
        p.fail("IFMDim", std::to_string(shape.dim), "a multiple of KernelDim (" + std::to_string(k) + ")");
    cfg.window = k;
    cfg.validate();
    StageOutputs r;
    const Frame in = read_frames(paths.in, cfg.simd, cfg.input, shape.words_per_frame(), PixelStream::kFrame, &r.frames);
    const Frame out = frame_by_frame(in, in.size() / r.frames, [&](const Frame& f) {
        kernels::MaxPoolCounters c;
        Frame o = windowed ? kernels::maxpool_windowed(cfg, f, &c) : kernels::maxpool_pairwise(cfg, f, &c);
        accumulate(r.overflows, c.overflows());
        return o;
    });
    r.out = kernels::pack(out, cfg.simd, cfg.output);
    return r;
}

const std::vector<StageCommandVariant> maxpool_commands = {
    {"pairwise", "the library's pairwise MaxPool1D (kernel 2, stride 2)", false, false, false,
     [](StageParams& p, const StagePaths& s) { return run_maxpool(p, s, false); }, true, {}},
    {"window", "max over KernelDim consecutive pixels (neighbour / global max)", false, false, false,
     [](StageParams& p, const StagePaths& s) { return run_maxpool(p, s, true); }, true, {"maxpool-window"}},
};

// A chain of the library's pairwise MaxPool1D: log2(window) of them, each halving the pixels.
void maxpool_hls_stage(hls::StageEmitter& e, const graph::StageNode& s) {
    const auto& c = std::get<kernels::MaxPoolConfig>(s.config);
    if (c.window < 2 || (c.window & (c.window - 1)) != 0)
        throw InputError("export-hls --project: stage '" + s.name + "': window " + std::to_string(c.window) +
                         " is not a power of two >= 2; the library's MaxPool1D only pools pairs");
    int steps = 0;
    while ((1 << steps) < c.window) ++steps;
    e.line("#pragma HLS DATAFLOW");
    const std::string word = hls::StageEmitter::word_stream(c.simd * c.input.width);
    for (int j = 1; j < steps; ++j) {
        e.line(word + " halved" + std::to_string(j) + "(\"" + s.name + ".halved" + std::to_string(j) + "\");");
        e.line("#pragma HLS STREAM variable=halved" + std::to_string(j) + " depth=2");
    }
    std::uint64_t pixels = s.pixels_in;
    for (int j = 0; j < steps; ++j, pixels /= 2) {
        const std::string in = j == 0 ? "in0" : "halved" + std::to_string(j);
        const std::string out = j + 1 == steps ? "out0" : "halved" + std::to_string(j + 1);
        const fx::Format& of = j + 1 == steps ? c.output : c.input;
        e.line("MaxPool1D<2, " + std::to_string(c.channels) + ", " + std::to_string(pixels) + ", 2, 0, " +
               std::to_string(c.channels) + ", " + std::to_string(pixels / 2) + ", " + std::to_string(c.simd) + ", " +
               width_int(c.input) + ", " + width_int(of) + ">(" + in + ", " + out + ");");
    }
}

}  // namespace
}  // namespace hls4pc::stages

template <>
const hls4pc::graph::StageKindDescriptor& hls4pc::graph::descriptor_of<hls4pc::kernels::MaxPoolConfig>() {
    using namespace hls4pc;
    static const StageKindDescriptor d = stages::describe<stages::MaxPoolKernel>(
        {
        "maxpool",
        "max over windows of consecutive pixels (the neighbour max, window K; the global max, window G)",
        "MaxPool1D (chained for windows of 2^m)",
        "docs/stages/maxpool.md",
        {"maxpool1d"},
        {{"KernelDim", "int", "", "pixels a window: 2 (pairwise), the window k (window)"},
         {"IFMChannels", "int", "", "values a pixel (MaxPoolConfig::channels)"},
         {"IFMDim", "int", "", "pixels a frame (window: a multiple of KernelDim)"},
         {"Stride", "int", "", "= KernelDim (non-overlapping windows)"},
         {"Padding", "int", "", "0 (no padding)"},
         {"OFMChannels", "int", "", "= IFMChannels"},
         {"OFMDim", "int", "", "= IFMDim / KernelDim"},
         {"SIMDWidth", "int", "", "lanes a word; divides IFMChannels"},
         stages::format_param("Input", "", "the input lanes"),
         stages::format_param("Output", "", "the output lanes")},
        {{"in0", "SIMD lanes of Input a word, C/SIMD words a pixel"}},
        {{"out0", "SIMD lanes of Output a word, one pixel a window"}},
        {{"output", "values", "Q_Out(max) overflowed"}},
        {{"channels", "int", "", "C"}, {"simd", "int", "", "SIMD"}, {"window", "int", "2", "pixels a window"},
         {"bits", "int", "8", "lane width in and out"}}},
        timing::make_maxpool_latency(), resources::make_maxpool_resources(), stages::maxpool_defines,
        stages::maxpool_calibration, stages::maxpool_commands, stages::maxpool_hls_stage);
    return d;
}
