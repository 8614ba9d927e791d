#include "accuracy/precision.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fixed/quantize.hpp"
#include "reference/float_model.hpp"
#include "util/error.hpp"

namespace hls4pc::accuracy {

Precision parse_precision(const std::string& text, const std::string& where) {
    const auto slash = text.find('/');
    Precision p;
    try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        std::size_t a = 0, b = 0;
        p.weight_bits = std::stoi(text.substr(0, slash), &a);
        p.act_bits = std::stoi(text.substr(slash + 1), &b);
        if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing");
    } catch (const std::logic_error&) {
        throw_bad_value(where, text, "W/A, the weight and activation bits, e.g. 8/8");
    }
    if (p.weight_bits < 2 || p.weight_bits > 32 || p.act_bits < 2 || p.act_bits > 32)
        throw_bad_value(where, text, "weight and activation bits in 2..32");
    return p;
}

std::vector<Precision> parse_precision_list(const std::string& text, const std::string& where) {
    std::vector<Precision> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(parse_precision(item, where));
    if (out.empty()) throw_bad_value(where, text, "a comma-separated list of W/A");
    return out;
}

int pow2_int_bits(double max_abs, int width) {
    // ap_fixed<W, I> holds [-2^(I-1), 2^(I-1) - 2^(I-W)].
    int I = -60;  // from a tiny range up
    while (std::ldexp(1.0, I - 1) - std::ldexp(1.0, I - width) < max_abs && I < 64) ++I;
    return I;
}

Calibration calibrate(const graph::ModelSpec& model, const io::WeightsFile& floats,
                      const std::vector<std::vector<float>>& clouds, const kernels::LfsrConfig& lfsr) {
    reference::FloatOptions fo;
    fo.lfsr = lfsr;
    const reference::FloatModel fm(model, floats, fo);
    const auto names = graph::mvau_layer_names(model);
    Calibration c;
    c.max_input = 0;
    for (const auto& cloud : clouds) {
        for (float v : cloud) c.max_input = std::max(c.max_input, (double)std::abs(v));
        const auto r = fm.run(cloud, nullptr, true);
        for (const auto& [name, values] : r.layers) {
            const bool last = name == names.back();
            double& m = c.max_output[name];
            for (float v : values) m = std::max(m, last ? (double)std::abs(v) : (double)v);
        }
    }
    return c;
}

namespace {
fx::Format fmt(int w, int i) { return fx::Format::make(w, i, true, fx::Quant::RND_CONV, fx::Overflow::SAT); }
}  // namespace

io::WeightsFile requantize(const graph::ModelSpec& model, const io::WeightsFile& floats, const Precision& p,
                           const Calibration& cal) {
    io::WeightsFile w;
    w.model = floats.model;
    w.source = "requantized to " + p.label() + " from " + (floats.file.empty() ? floats.source : floats.file);
    w.geo = floats.geo;
    w.point_format = fmt(p.act_bits, pow2_int_bits(std::max(cal.max_input, 1e-6), p.act_bits));
    fx::Format in = *w.point_format;
    for (const auto& name : graph::mvau_layer_names(model)) {
        auto it = floats.layers.find(name);
        if (it == floats.layers.end() || it->second.weight_float.empty())
            throw InputError((floats.file.empty() ? std::string("weights") : floats.file) + ": layer '" + name +
                             "' has no float weights (weight_float): cannot re-quantize");
        const io::LayerWeights& src = it->second;
        io::LayerWeights l;
        l.out_channels = src.out_channels;
        l.in_channels = src.in_channels;
        l.weight_float = src.weight_float;
        l.bias_float = src.bias_float.empty() ? std::vector<float>((std::size_t)src.out_channels, 0.f) : src.bias_float;
        double wmax = 1e-12, bmax = 1e-12;
        for (float v : l.weight_float) wmax = std::max(wmax, (double)std::abs(v));
        for (float v : l.bias_float) bmax = std::max(bmax, (double)std::abs(v));
        l.weight_format = fmt(p.weight_bits, pow2_int_bits(wmax, p.weight_bits));
        l.input_format = in;
        l.mul_format = fmt(in.width + l.weight_format.width, in.int_bits + l.weight_format.int_bits);
        const int fan_in_bits = (int)std::ceil(std::log2((double)src.in_channels + 1.0)) + 1;
        const int acc_width = std::min(64, l.mul_format->width + fan_in_bits);
        l.acc_format = fmt(acc_width, acc_width - l.mul_format->frac_bits());
        // The bias: 2A bits (>= 16), no finer than the accumulator's fraction bits.
        const int bw = std::max(16, 2 * p.act_bits);
        int bi = pow2_int_bits(bmax, bw);
        bi = std::max(bi, bw - l.acc_format->frac_bits());
        l.bias_format = fmt(bw, bi);
        const auto mo = cal.max_output.find(name);
        const double omax = mo == cal.max_output.end() ? 1.0 : std::max(mo->second, 1e-6);
        l.output_format = fmt(p.act_bits, pow2_int_bits(omax, p.act_bits));
        for (float v : l.weight_float) l.weight.push_back(fx::from_double(v, l.weight_format, nullptr, name.c_str()));
        for (float v : l.bias_float) l.bias.push_back(fx::from_double(v, l.bias_format, nullptr, name.c_str()));
        in = *l.output_format;
        w.layers[name] = std::move(l);
    }
    return w;
}

double model_bits(const io::WeightsFile& w) {
    double bits = 0;
    for (const auto& [name, l] : w.layers)
        bits += (double)l.weight.size() * l.weight_format.width + (double)l.bias.size() * l.bias_format.width;
    return bits;
}

}  // namespace hls4pc::accuracy
