// ReLU (the library's Relu1D): kernels/relu.hpp, timing/relu.cpp, resources/relu.cpp,
// docs/stages/relu.md.
#include "kernels/relu.hpp"
#include "stages/descriptor_support.hpp"

namespace hls4pc::stages {
namespace {

class ReluKernel final : public functional::StageKernel {
public:
    explicit ReluKernel(const graph::StageNode& n) : cfg_(std::get<kernels::ReluConfig>(n.config)) {}
    void run(const std::array<const kernels::Frame*, 2>& in, std::array<kernels::Frame, 2>& out,
             functional::StageCounters& c) override {
        kernels::ReluCounters r;
        kernels::relu(cfg_, *in[0], out[0], &r);
        c.add(r.overflows());
    }

private:
    kernels::ReluConfig cfg_;
};

void relu_defines(hls::Defines& d, const graph::StageNode& s) {
    const auto& c = std::get<kernels::ReluConfig>(s.config);
    pixel_defines(d, s, c.channels, c.simd);
    d.format("INPUT", c.input);
    d.format("OUTPUT", c.output);
}

graph::StageNode relu_calibration(io::ConfigNode& p) {
    kernels::ReluConfig c;
    c.channels = calibration_int(p, "channels");
    c.simd = calibration_int(p, "simd");
    c.input = c.output = calibration_format(calibration_int(p, "bits", 8));
    c.validate(p.file());
    graph::StageNode n;
    n.config = c;
    return n;
}

StageOutputs run_relu(StageParams& p, const StagePaths& paths) {
    return run_lanewise<kernels::ReluConfig, kernels::ReluCounters>(
        p, paths, [](const kernels::ReluConfig& c, const Frame& f, kernels::ReluCounters* n) { return kernels::relu(c, f, n); });
}

const std::vector<StageCommandVariant> relu_commands = {
    {"default", "ReLU with SIMD lanes", false, false, false, run_relu, true, {}},
};

// The library's Relu1D.
void relu_hls_stage(hls::StageEmitter& e, const graph::StageNode& s) {
    const auto& c = std::get<kernels::ReluConfig>(s.config);
    e.line("Relu1D<" + std::to_string(c.channels) + ", " + std::to_string(s.pixels_in) + ", " + std::to_string(c.simd) +
           ", " + width_int(c.input) + ", " + width_int(c.output) + ">(in0, out0);");
}

}  // namespace
}  // namespace hls4pc::stages

template <>
const hls4pc::graph::StageKindDescriptor& hls4pc::graph::descriptor_of<hls4pc::kernels::ReluConfig>() {
    using namespace hls4pc;
    static const StageKindDescriptor d = stages::describe<stages::ReluKernel>(
        {
        "relu",
        "ReLU with SIMD lanes: out = x < 0 ? 0 : Q_Out(x)",
        "Relu1D",
        "docs/stages/relu.md",
        {"relu1d"},
        {{"IFMChannels", "int", "", "values a pixel (ReluConfig::channels)"},
         {"IFMDim", "int", "", "pixels a frame (the frame length; `stage` only)"},
         {"SIMDWidth", "int", "", "lanes a word; divides IFMChannels"},
         stages::format_param("Input", "", "the input lanes"),
         stages::format_param("Output", "", "the output lanes")},
        {{"in0", "SIMD lanes of Input a word, C/SIMD words a pixel"}},
        {{"out0", "SIMD lanes of Output a word, same shape as in0"}},
        {{"output", "values", "Q_Out(x) overflowed (x >= 0)"}},
        {{"channels", "int", "", "C"}, {"simd", "int", "", "SIMD"}, {"bits", "int", "8", "lane width in and out"}}},
        timing::make_relu_latency(), resources::make_relu_resources(), stages::relu_defines,
        stages::relu_calibration, stages::relu_commands, stages::relu_hls_stage);
    return d;
}
