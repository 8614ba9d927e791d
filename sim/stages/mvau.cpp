// MVAU (Conv1D_pointwise_buffer + Conv1D_pointwise_mac, FCMac): kernels/mvau.hpp and
// mvau_engine.hpp, timing/mvau.cpp, resources/mvau.cpp, docs/stages/mvau.md.
#include "kernels/mvau.hpp"
#include "kernels/mvau_engine.hpp"
#include "stages/descriptor_support.hpp"

namespace hls4pc::stages {
namespace {

class MvauKernel final : public functional::StageKernel {
public:
    explicit MvauKernel(const graph::StageNode& n) : engine_(std::get<kernels::MvauConfig>(n.config), *n.weights) {}
    void run(const std::array<const kernels::Frame*, 2>& in, std::array<kernels::Frame, 2>& out,
             functional::StageCounters& c) override {
        kernels::MvauCounters m;
        engine_.run(*in[0], out[0], &m);
        c.add(m.overflows());
    }

private:
    kernels::MvauEngine engine_;
};

void mvau_defines(hls::Defines& d, const graph::StageNode& s) {
    const auto& c = std::get<kernels::MvauConfig>(s.config);
    d.add("IFM_CH", c.in_channels, "C_in (IFMChannels * KernelDim, or Inputs)");
    d.add("OFM_CH", c.out_channels, "C_out (OFMChannels, or Neurons)");
    d.add("PIXELS", s.pixels_in, "pixels (points, point x neighbour) a frame");
    d.add("PE", c.pe);
    d.add("SIMD", c.simd);
    d.add("NF", c.neuron_fold(), "OFM_CH / PE");
    d.add("SF", c.synapse_fold(), "IFM_CH / SIMD");
    d.add("WMEM", c.weight_tiles(), "weight memory depth: NF * SF tiles");
    d.add("TMEM", c.neuron_fold(), "bias memory depth: NF");
    d.format("INPUT", c.input);
    d.format("WEIGHT", c.weight);
    d.format("BIAS", c.bias);
    d.format("MUL", c.mul);
    d.format("ACC", c.acc);
    d.format("OUTPUT", c.output);
}

graph::StageNode mvau_calibration(io::ConfigNode& p) {
    const int cin = calibration_int(p, "in_channels"), cout = calibration_int(p, "out_channels");
    const int pe = calibration_int(p, "pe"), simd = calibration_int(p, "simd");
    const std::string variant = p.choice("variant", "conv", {"conv", "fc"});
    auto c = variant == "fc" ? kernels::MvauConfig::fc(cin, cout, pe, simd) : kernels::MvauConfig::conv(cin, cout, pe, simd);
    const int wi = calibration_int(p, "input_bits", 8), ww = calibration_int(p, "weight_bits", 8);
    c.input = calibration_format(wi);
    c.weight = calibration_format(ww);
    c.bias = calibration_format(calibration_int(p, "bias_bits", 8));
    c.mul = calibration_format(calibration_int(p, "mul_bits", wi + ww));
    c.acc = calibration_format(calibration_int(p, "acc_bits", 32));
    c.output = calibration_format(calibration_int(p, "output_bits", 8));
    c.validate(p.file());
    graph::StageNode n;
    n.config = c;
    n.res_type = p.choice("res_type", "lut", {"lut", "dsp"});
    n.ram_style = p.choice("ram_style", "auto", {"auto", "block", "distributed"});
    return n;
}

enum class MvauPort { Conv, Mac, Fc };

struct MvauStageConfig {
    kernels::MvauConfig cfg;
    int pixels = 1;  // OFMDim (conv) or 1 (fc: one input vector a frame)
};

void read_mvau_formats(StageParams& p, kernels::MvauConfig& cfg) {
    cfg.input = p.format("Input", kRndZero, kWrap);
    cfg.weight = p.format("Weights", kRndZero, kWrap);
    cfg.bias = p.format("Bias", kRndZero, kWrap);
    cfg.mul = p.format("Mul", kRndZero, kWrap);
    cfg.acc = p.format("Acc", kRndZero, kWrap);
    cfg.output = p.format("Output", kRndZero, kWrap);
}

MvauStageConfig read_mvau_conv(StageParams& p) {
    const int k = p.integer("KernelDim");
    const int ifm_ch = p.integer("IFMChannels"), ifm_dim = p.integer("IFMDim");
    const int stride = p.integer("Stride"), padding = p.integer("Padding");
    const int ofm_ch = p.integer("OFMChannels"), ofm_dim = p.integer("OFMDim");
    const int pe = p.integer("PECount"), simd = p.integer("SIMDWidth");
    require_value(p, "KernelDim", k, 1,
                  "the library's Conv1D_pointwise_buffer only convolves pointwise (spec section 10)");
    require_value(p, "Stride", stride, 1, "pointwise convolution");
    require_value(p, "Padding", padding, 0, "pointwise convolution");
    require_positive(p, "IFMDim", ifm_dim);
    require_value(p, "OFMDim", ofm_dim, ifm_dim, "pointwise convolution keeps IFMDim");
    for (auto [key, v] : {std::pair{"IFMChannels", ifm_ch}, {"OFMChannels", ofm_ch}, {"PECount", pe}, {"SIMDWidth", simd}})
        require_positive(p, key, v);
    p.require_divides("PECount", pe, "OFMChannels", ofm_ch);
    p.require_divides("SIMDWidth", simd, "IFMChannels*KernelDim", ifm_ch * k);
    MvauStageConfig s{kernels::MvauConfig::conv(ifm_ch, ofm_ch, pe, simd, k), ofm_dim};
    read_mvau_formats(p, s.cfg);
    return s;
}

MvauStageConfig read_mvau_fc(StageParams& p) {
    const int inputs = p.integer("Inputs"), neurons = p.integer("Neurons");
    const int pe = p.integer("PECount"), simd = p.integer("SIMDWidth");
    for (auto [key, v] : {std::pair{"Inputs", inputs}, {"Neurons", neurons}, {"PECount", pe}, {"SIMDWidth", simd}})
        require_positive(p, key, v);
    p.require_divides("PECount", pe, "Neurons", neurons);
    p.require_divides("SIMDWidth", simd, "Inputs", inputs);
    MvauStageConfig s{kernels::MvauConfig::fc(inputs, neurons, pe, simd), 1};
    read_mvau_formats(p, s.cfg);
    return s;
}

kernels::MvauWeights read_mvau_memories(const kernels::MvauConfig& cfg, const StagePaths& paths) {
    kernels::MvauWeights w;
    w.weight_mem = read_stream(paths.weights, 1, cfg.weight);
    w.bias_mem = read_stream(paths.bias, 1, cfg.bias);
    if (w.weight_mem.size() != cfg.weight_mem_size())
        throw InputError(paths.weights + ": " + std::to_string(w.weight_mem.size()) + " weights, expected " +
                         std::to_string(cfg.weight_mem_size()) + " (PECount x SIMDWidth x NF*SF, one a line)");
    if (w.bias_mem.size() != cfg.bias_mem_size())
        throw InputError(paths.bias + ": " + std::to_string(w.bias_mem.size()) + " biases, expected " +
                         std::to_string(cfg.bias_mem_size()) + " (PECount x NF, one a line)");
    return w;
}

StageOutputs run_mvau(StageParams& p, const StagePaths& paths, MvauPort port) {
    const MvauStageConfig s = port == MvauPort::Fc ? read_mvau_fc(p) : read_mvau_conv(p);
    p.reject_unknown_keys();
    const kernels::MvauConfig& cfg = s.cfg;
    cfg.validate();
    const kernels::MvauWeights w = read_mvau_memories(cfg, paths);
    const std::size_t sf = (std::size_t)cfg.synapse_fold(), nf = (std::size_t)cfg.neuron_fold();
    const std::size_t words_per_pixel = port == MvauPort::Mac ? nf * sf : sf;
    StageOutputs r;
    const Frame in = read_frames(paths.in, cfg.simd, cfg.input, words_per_pixel * (std::size_t)s.pixels,
                                 port == MvauPort::Fc ? "Inputs/SIMDWidth words a vector"
                                 : port == MvauPort::Mac ? "OFMDim pixels of NF*SF words"
                                                         : "IFMDim pixels of IFMChannels/SIMDWidth words",
                                 &r.frames);
    const Frame out = frame_by_frame(in, in.size() / r.frames, [&](const Frame& f) {
        kernels::MvauCounters c;
        Frame o = port == MvauPort::Conv ? kernels::mvau_conv(cfg, w, f, &c)
                  : port == MvauPort::Mac ? kernels::mvau_mac(cfg, w, f, &c)
                                          : kernels::mvau_fc(cfg, w, f, &c);
        accumulate(r.overflows, c.overflows());
        return o;
    });
    r.out = kernels::pack(out, cfg.pe, cfg.output);
    return r;
}

StageRun mvau_port(MvauPort port) {
    return [port](StageParams& p, const StagePaths& s) { return run_mvau(p, s, port); };
}

const std::vector<StageCommandVariant> mvau_commands = {
    {"conv", "pointwise conv: input buffer + MAC (SF words a pixel in, NF out)", false, true, false,
     mvau_port(MvauPort::Conv), true, {"mvau-conv"}},
    {"mac", "pointwise-conv MAC on its replicated input (NF*SF words a pixel in)", false, true, false,
     mvau_port(MvauPort::Mac), true, {"mvau-mac"}},
    {"fc", "fully connected layer (FCMac: accumulator starts at the bias)", false, true, false,
     mvau_port(MvauPort::Fc), true, {"mvau-fc"}},
};

// The library's Conv1D_pointwise_buffer + Conv1D_pointwise_mac (1x1 conv), or FCMac once a
// pixel (FC); weights and biases from weights/<ident>.h.
void mvau_hls_stage(hls::StageEmitter& e, const graph::StageNode& s) {
    const auto& c = std::get<kernels::MvauConfig>(s.config);
    using hls::StageEmitter;
    const std::string id = e.ident();
    e.uses_weights("weights/" + id + ".h");
    // Bias, Weights, Input, Mul, Acc, Output: (Precision, IntPrecision) each.
    const std::string formats = width_int(StageEmitter::storage(c.bias)) + ", " + width_int(StageEmitter::storage(c.weight)) +
                                ", " + width_int(c.input) + ", " + width_int(c.mul) + ", " + width_int(c.acc) + ", " +
                                width_int(c.output);
    const std::string cin = std::to_string(c.in_channels), cout = std::to_string(c.out_channels),
                      pe = std::to_string(c.pe), simd = std::to_string(c.simd), px = std::to_string(s.pixels_in);
    if (c.variant == kernels::MvauVariant::Conv) {
        e.line("#pragma HLS DATAFLOW");
        e.line(StageEmitter::word_stream(c.simd * c.input.width) + " replicated(\"" + s.name + ".replicated\");");
        e.line("#pragma HLS STREAM variable=replicated depth=2");
        e.line("Conv1D_pointwise_buffer<1, " + cin + ", " + px + ", 1, " + cout + ", " + px + ", " + pe + ", " + simd +
               ", " + width_int(c.input) + ">(in0, replicated);");
        e.line("Conv1D_pointwise_mac<1, " + cin + ", " + px + ", 1, 0, " + cout + ", " + px + ", " + pe + ", " + simd +
               ", " + formats + ">(replicated, out0, " + id + "_weights, " + id + "_bias);");
    } else {
        e.line("for (unsigned p = 0; p < " + px + "; p++)");
        e.line("    FCMac<" + cin + ", " + cout + ", " + pe + ", " + simd + ", " + formats + ">(in0, out0, " + id +
               "_weights, " + id + "_bias);");
    }
}

}  // namespace
}  // namespace hls4pc::stages

template <>
const hls4pc::graph::StageKindDescriptor& hls4pc::graph::descriptor_of<hls4pc::kernels::MvauConfig>() {
    using namespace hls4pc;
    static const StageKindDescriptor d = stages::describe<stages::MvauKernel>(
        {
        "mvau",
        "matrix-vector-activation unit: a 1x1 conv or FC layer folded over PE x SIMD lanes",
        "Conv1D_pointwise_buffer + Conv1D_pointwise_mac, FCMac",
        "docs/stages/mvau.md",
        {"conv1d", "fcmac", "matrixvector"},
        {{"KernelDim", "int", "", "conv, mac: 1 (pointwise)"},
         {"IFMChannels", "int", "", "conv, mac: C_in (MvauConfig::in_channels)"},
         {"IFMDim", "int", "", "conv, mac: pixels a frame"},
         {"Stride", "int", "", "conv, mac: 1"},
         {"Padding", "int", "", "conv, mac: 0"},
         {"OFMChannels", "int", "", "conv, mac: C_out (MvauConfig::out_channels)"},
         {"OFMDim", "int", "", "conv, mac: = IFMDim"},
         {"Inputs", "int", "", "fc: C_in"},
         {"Neurons", "int", "", "fc: C_out"},
         {"PECount", "int", "", "output lanes: divides C_out; NF = C_out/PE"},
         {"SIMDWidth", "int", "", "input lanes: divides C_in; SF = C_in/SIMD"},
         stages::format_param("Input", "", "the input lanes"),
         stages::format_param("Weights", "", "the weights"),
         stages::format_param("Bias", "", "the biases"),
         stages::format_param("Mul", "", "each product"),
         stages::format_param("Acc", "", "the accumulator"),
         stages::format_param("Output", "", "the output lanes")},
        {{"in0", "SIMD lanes of Input a word, SF words a pixel (variant mac: NF*SF)"}},
        {{"out0", "PE lanes of Output a word, NF words a pixel"}},
        {{"mul", "values", "a product overflowed Mul"},
         {"acc", "values", "a partial sum overflowed Acc"},
         {"bias", "values", "the bias overflowed Acc"},
         {"output", "values", "Q_Out(acc) overflowed Output"}},
        {{"in_channels", "int", "", "C_in"}, {"out_channels", "int", "", "C_out"}, {"pe", "int", "", "PE"},
         {"simd", "int", "", "SIMD"}, {"variant", "choice (conv|fc)", "conv", "the layer's kind"},
         {"input_bits", "int", "8", "input width"}, {"weight_bits", "int", "8", "weight width"},
         {"bias_bits", "int", "8", "bias width"}, {"mul_bits", "int", "input + weight bits", "product width"},
         {"acc_bits", "int", "32", "accumulator width"}, {"output_bits", "int", "8", "output width"},
         {"res_type", "choice (lut|dsp)", "lut", "multipliers in LUTs or DSPs"},
         {"ram_style", "choice (auto|block|distributed)", "auto", "the weight memory's kind"}}},
        timing::make_mvau_latency(), resources::make_mvau_resources(), stages::mvau_defines,
        stages::mvau_calibration, stages::mvau_commands, stages::mvau_hls_stage);
    return d;
}
