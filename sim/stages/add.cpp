// Residual add (AddStreams): kernels/add.hpp, timing/add.cpp, resources/add.cpp, docs/stages/add.md.
#include "kernels/add.hpp"
#include "stages/descriptor_support.hpp"

namespace hls4pc::stages {
namespace {

class AddKernel final : public functional::StageKernel {
public:
    explicit AddKernel(const graph::StageNode& n) : cfg_(std::get<kernels::AddConfig>(n.config)) {}
    void run(const std::array<const kernels::Frame*, 2>& in, std::array<kernels::Frame, 2>& out,
             functional::StageCounters& c) override {
        kernels::AddCounters a;
        out[0] = kernels::residual_add(cfg_, *in[0], *in[1], &a);
        c.add(a.overflows());
    }

private:
    kernels::AddConfig cfg_;
};

void add_defines(hls::Defines& d, const graph::StageNode& s) {
    const auto& c = std::get<kernels::AddConfig>(s.config);
    pixel_defines(d, s, c.channels, c.simd);
    d.format("INPUT_A", c.input_a);
    d.format("INPUT_B", c.input_b);
    d.format("OUTPUT", c.output);
}

graph::StageNode add_calibration(io::ConfigNode& p) {
    kernels::AddConfig c;
    c.channels = calibration_int(p, "channels");
    c.simd = calibration_int(p, "simd");
    const int b = calibration_int(p, "bits", 8);
    c.input_a = calibration_format(calibration_int(p, "input_a_bits", b));
    c.input_b = calibration_format(calibration_int(p, "input_b_bits", b));
    c.output = calibration_format(calibration_int(p, "output_bits", b));
    c.validate(p.file());
    graph::StageNode n;
    n.config = c;
    return n;
}

StageOutputs run_add(StageParams& p, const StagePaths& paths) {
    const PixelStream shape = PixelStream::read(p);
    kernels::AddConfig cfg;
    cfg.channels = shape.channels;
    cfg.simd = shape.simd;
    cfg.input_a = p.format("In1", kRndZero, kWrap);
    cfg.input_b = p.format("In2", kRndZero, kWrap);
    cfg.output = p.format("Output", kRndZero, kWrap);
    p.reject_unknown_keys();
    shape.check(p);
    cfg.validate();
    StageOutputs r;
    std::size_t frames_b = 0;
    const Frame a = read_frames(paths.in, cfg.simd, cfg.input_a, shape.words_per_frame(), PixelStream::kFrame, &r.frames);
    const Frame b = read_frames(paths.in2, cfg.simd, cfg.input_b, shape.words_per_frame(), PixelStream::kFrame, &frames_b);
    if (frames_b != r.frames)
        throw InputError(paths.in2 + ": " + std::to_string(frames_b) + " frames, but " + paths.in + " has " +
                         std::to_string(r.frames) + " (the two inputs of add go in lock step)");
    kernels::AddCounters c;
    const Frame out = kernels::residual_add(cfg, a, b, &c);  // element-wise: frames need no splitting
    r.overflows = c.overflows();
    r.out = kernels::pack(out, cfg.simd, cfg.output);
    return r;
}

const std::vector<StageCommandVariant> add_commands = {
    {"default", "residual add of --in and --in2", true, false, false, run_add, true, {}},
};

// Glue: the residual add (hls4pc_glue::residual_add), out = Q_Out(a + b).
void add_hls_stage(hls::StageEmitter& e, const graph::StageNode& s) {
    const auto& c = std::get<kernels::AddConfig>(s.config);
    const std::uint64_t words = s.pixels_in * (std::uint64_t)c.fold();
    e.line("hls4pc_glue::residual_add<" + std::to_string(words) + ", " + std::to_string(c.simd) + ", " +
           c.input_a.str() + ", " + std::to_string(c.input_a.width) + ", " + c.input_b.str() + ", " +
           std::to_string(c.input_b.width) + ", " + c.output.str() + ", " + std::to_string(c.output.width) +
           ">(in0, in1, out0);");
}

}  // namespace
}  // namespace hls4pc::stages

template <>
const hls4pc::graph::StageKindDescriptor& hls4pc::graph::descriptor_of<hls4pc::kernels::AddConfig>() {
    using namespace hls4pc;
    static const StageKindDescriptor d = stages::describe<stages::AddKernel>(
        {
        "add",
        "residual add of two streams in lock step: out = Q_Out(a + b)",
        "AddStreams (FINN)",
        "docs/stages/add.md",
        {"addstreams"},
        {{"IFMChannels", "int", "", "values a pixel (AddConfig::channels)"},
         {"IFMDim", "int", "", "pixels a frame (`stage` only)"},
         {"SIMDWidth", "int", "", "lanes a word; divides IFMChannels"},
         stages::format_param("In1", "", "operand a (the main path)"),
         stages::format_param("In2", "", "operand b (the bypass)"),
         stages::format_param("Output", "", "the sum")},
        {{"in0", "operand a: SIMD lanes of In1 a word"}, {"in1", "operand b: SIMD lanes of In2 a word"}},
        {{"out0", "SIMD lanes of Output a word"}},
        {{"output", "values", "Q_Out(a + b) overflowed"}},
        {{"channels", "int", "", "C"}, {"simd", "int", "", "SIMD"}, {"bits", "int", "8", "lane width"},
         {"input_a_bits", "int", "bits", "operand a width"}, {"input_b_bits", "int", "bits", "operand b width"},
         {"output_bits", "int", "bits", "sum width"}}},
        timing::make_add_latency(), resources::make_add_resources(), stages::add_defines,
        stages::add_calibration, stages::add_commands, stages::add_hls_stage);
    return d;
}
