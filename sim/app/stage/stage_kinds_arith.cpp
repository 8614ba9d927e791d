// `stage` glue for the arithmetic kernels: mvau-conv, mvau-mac, mvau-fc, relu, maxpool,
// maxpool-window, add, dwc, label-select. Keys are the library's template parameters
// (docs/stage-command.md); each kind checks them, reads its dumps, runs its kernel frame by
// frame and returns the output words.
#include <functional>

#include "app/stage/stage_kind.hpp"
#include "fixed/hex_dump.hpp"
#include "kernels/add.hpp"
#include "kernels/dwc.hpp"
#include "kernels/label_select.hpp"
#include "kernels/maxpool.hpp"
#include "kernels/mvau.hpp"
#include "kernels/relu.hpp"
#include "util/error.hpp"

namespace hls4pc::app::stage {

namespace {

using kernels::Frame;
constexpr fx::Quant kRndZero = fx::Quant::RND_ZERO;
constexpr fx::Overflow kWrap = fx::Overflow::WRAP;

// Runs `per_frame` on consecutive slices of `in` (values_per_frame each) and concatenates.
Frame frame_by_frame(const Frame& in, std::size_t values_per_frame,
                     const std::function<Frame(const Frame&)>& per_frame) {
    Frame out, slice;
    for (std::size_t at = 0; at < in.size(); at += values_per_frame) {
        slice.assign(in.begin() + (std::ptrdiff_t)at, in.begin() + (std::ptrdiff_t)(at + values_per_frame));
        const Frame part = per_frame(slice);
        out.insert(out.end(), part.begin(), part.end());
    }
    return out;
}

// Reads a stream of `lanes` x `format` that must hold whole frames of `words_per_frame`.
Frame read_frames(const std::string& path, int lanes, const fx::Format& format, std::size_t words_per_frame,
                  const std::string& what_a_frame_is, std::size_t* frames) {
    const Frame values = read_stream(path, lanes, format);
    *frames = whole_frames(path, values.size() / (std::size_t)lanes, words_per_frame, what_a_frame_is);
    return values;
}

void require_value(const StageParams& p, const std::string& key, int value, int wanted, const std::string& why) {
    if (value != wanted) p.fail(key, std::to_string(value), std::to_string(wanted) + " (" + why + ")");
}

void require_positive(const StageParams& p, const std::string& key, int value) {
    if (value < 1) p.fail(key, std::to_string(value), "a positive integer");
}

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

// --- MVAU -------------------------------------------------------------------------------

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

enum class MvauPort { Conv, Mac, Fc };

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

// --- element-wise and pooling --------------------------------------------------------------

StageOutputs run_relu(StageParams& p, const StagePaths& paths) {
    const PixelStream shape = PixelStream::read(p);
    kernels::ReluConfig cfg;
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
        kernels::ReluCounters c;
        Frame o = kernels::relu(cfg, f, &c);
        accumulate(r.overflows, c.overflows());
        return o;
    });
    r.out = kernels::pack(out, cfg.simd, cfg.output);
    return r;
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

StageOutputs run_label_select(StageParams& p, const StagePaths& paths) {
    kernels::LabelSelectConfig cfg;
    cfg.num_classes = p.integer("NumClasses");
    cfg.pe = p.integer("PECount");
    cfg.num_top = p.integer("NumTop", 1);
    cfg.input = p.format("Input", kRndZero, kWrap);
    cfg.label_bits = p.integer("OutputPrecision", 8);
    p.reject_unknown_keys();
    require_positive(p, "PECount", cfg.pe);
    p.require_divides("PECount", cfg.pe, "NumClasses", cfg.num_classes);
    cfg.validate();
    StageOutputs r;
    const Frame in = read_frames(paths.in, cfg.pe, cfg.input, (std::size_t)cfg.words_in(), "NumClasses/PECount words",
                                 &r.frames);
    r.out = kernels::pack(kernels::label_select(cfg, in), 1, cfg.output_format());
    return r;
}

}  // namespace

void add_arith_stage_kinds(std::vector<StageKind>& kinds) {
    kinds.push_back({"mvau-conv", "pointwise conv: input buffer + MAC (SF words a pixel in, NF out)", false, true, false,
                     [](StageParams& p, const StagePaths& s) { return run_mvau(p, s, MvauPort::Conv); }});
    kinds.push_back({"mvau-mac", "pointwise-conv MAC on its replicated input (NF*SF words a pixel in)", false, true,
                     false, [](StageParams& p, const StagePaths& s) { return run_mvau(p, s, MvauPort::Mac); }});
    kinds.push_back({"mvau-fc", "fully connected layer (FCMac: accumulator starts at the bias)", false, true, false,
                     [](StageParams& p, const StagePaths& s) { return run_mvau(p, s, MvauPort::Fc); }});
    kinds.push_back({"relu", "ReLU with SIMD lanes", false, false, false, run_relu});
    kinds.push_back({"maxpool", "the library's pairwise MaxPool1D (kernel 2, stride 2)", false, false, false,
                     [](StageParams& p, const StagePaths& s) { return run_maxpool(p, s, false); }});
    kinds.push_back({"maxpool-window", "max over KernelDim consecutive pixels (neighbour / global max)", false, false,
                     false, [](StageParams& p, const StagePaths& s) { return run_maxpool(p, s, true); }});
    kinds.push_back({"add", "residual add of --in and --in2", true, false, false, run_add});
    kinds.push_back({"dwc", "data-width converter between InWidth and OutWidth bit words", false, false, false, run_dwc});
    kinds.push_back({"label-select", "top-NumTop labels of each score vector (FINN LabelSelect)", false, false, false,
                     run_label_select});
}

}  // namespace hls4pc::app::stage
