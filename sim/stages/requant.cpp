// Requant (the simulator's glue after an MVAU whose output modes the library cannot ask,
// issue 16): kernels/requant.hpp, timing/requant.cpp, resources/requant.cpp,
// docs/stages/requant.md.
#include "kernels/requant.hpp"
#include "stages/descriptor_support.hpp"

namespace hls4pc::stages {
namespace {

class RequantKernel final : public functional::StageKernel {
public:
    explicit RequantKernel(const graph::StageNode& n) : cfg_(std::get<kernels::RequantConfig>(n.config)) {}
    void run(const std::array<const kernels::Frame*, 2>& in, std::array<kernels::Frame, 2>& out,
             functional::StageCounters& c) override {
        kernels::RequantCounters r;
        kernels::requant(cfg_, *in[0], out[0], &r);
        c.add(r.overflows());
    }

private:
    kernels::RequantConfig cfg_;
};

void requant_defines(hls::Defines& d, const graph::StageNode& s) {
    const auto& c = std::get<kernels::RequantConfig>(s.config);
    pixel_defines(d, s, c.channels, c.simd);
    d.format("INPUT", c.input);
    d.format("OUTPUT", c.output);
}

// A report's requant: `in_bits` of ap_fixed<in_bits, in_bits/2> (an accumulator) into
// ap_fixed<out_bits, min(out_bits, 3), AP_RND_CONV, AP_SAT> (the trained formats' modes), so
// that it both rounds and saturates when out_bits < in_bits.
graph::StageNode requant_calibration(io::ConfigNode& p) {
    kernels::RequantConfig c;
    c.channels = calibration_int(p, "channels");
    c.simd = calibration_int(p, "simd");
    const int in_bits = (int)p.integer("in_bits", 32, 1, 64), out_bits = (int)p.integer("out_bits", 8, 1, 64);
    c.input = fx::Format::make(in_bits, std::max(1, in_bits / 2), true, kRndZero, kWrap);
    c.output = fx::Format::make(out_bits, std::min(out_bits, 3), true, fx::Quant::RND_CONV, fx::Overflow::SAT);
    validate_for_calibration(c, p);
    graph::StageNode n;
    n.config = c;
    return n;
}

StageOutputs run_requant(StageParams& p, const StagePaths& paths) {
    return run_lanewise<kernels::RequantConfig, kernels::RequantCounters>(
        p, paths, [](const kernels::RequantConfig& c, const Frame& f, kernels::RequantCounters* n) { return kernels::requant(c, f, n); });
}

const std::vector<StageCommandVariant> requant_commands = {
    {"default", "requantize SIMD lanes: out = Q_Out(x)", false, false, false, run_requant, true, {}},
};

// Glue: the conversion the library's MVAU cannot do (hls4pc_glue::requant).
void requant_hls_stage(hls::StageEmitter& e, const graph::StageNode& s) {
    const auto& c = std::get<kernels::RequantConfig>(s.config);
    const std::uint64_t words = s.pixels_in * (std::uint64_t)c.fold();
    e.line("hls4pc_glue::requant<" + std::to_string(words) + ", " + std::to_string(c.simd) + ", " + c.input.str() + ", " +
           std::to_string(c.input.width) + ", " + c.output.str() + ", " + std::to_string(c.output.width) +
           ">(in0, out0);");
}

}  // namespace
}  // namespace hls4pc::stages

template <>
const hls4pc::graph::StageKindDescriptor& hls4pc::graph::descriptor_of<hls4pc::kernels::RequantConfig>() {
    using namespace hls4pc;
    static const StageKindDescriptor d = stages::describe<stages::RequantKernel>(
        {
        "requant",
        "requantize with SIMD lanes: out = Q_Out(x), Output's own quantization and overflow modes",
        "none: the simulator's glue (the library's MVAUs convert into Output_t with AP_RND_ZERO/AP_WRAP only)",
        "docs/stages/requant.md",
        {},
        {{"IFMChannels", "int", "", "values a pixel (RequantConfig::channels)"},
         {"IFMDim", "int", "", "pixels a frame (the frame length; `stage` only)"},
         {"SIMDWidth", "int", "", "lanes a word (the MVAU's PE); divides IFMChannels"},
         stages::format_param("Input", "", "the input lanes (the MVAU's accumulator format)"),
         stages::format_param("Output", "", "the output lanes (the layer's wanted output format)")},
        {{"in0", "SIMD lanes of Input a word, C/SIMD words a pixel"}},
        {{"out0", "SIMD lanes of Output a word, same shape as in0"}},
        {{"output", "values", "Q_Out(x) overflowed"}},
        {{"channels", "int", "", "C"},
         {"simd", "int", "", "SIMD"},
         {"in_bits", "int", "32", "input lane width (ap_fixed<in_bits, in_bits/2>)"},
         {"out_bits", "int", "8", "output lane width (ap_fixed<out_bits, 3, AP_RND_CONV, AP_SAT>)"}}},
        timing::make_requant_latency(), resources::make_requant_resources(), stages::requant_defines,
        stages::requant_calibration, stages::requant_commands, stages::requant_hls_stage);
    return d;
}
