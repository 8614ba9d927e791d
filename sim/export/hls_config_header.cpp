#include "export/hls_config_header.hpp"

#include <sstream>
#include <type_traits>
#include <variant>

#include "export/hls_export.hpp"

namespace hls4pc::hls {

namespace {

// One block of #defines under a prefix, names padded into a column.
class Defines {
public:
    explicit Defines(std::ostringstream& out) : out_(out) {}
    void prefix(const std::string& p) { prefix_ = p.empty() ? "" : p + "_"; }
    template <typename T>
    void add(const std::string& name, const T& value, const std::string& comment = "") {
        std::ostringstream v;
        v << value;
        std::string line = "#define " + prefix_ + name;
        line.resize(std::max<std::size_t>(line.size() + 1, 44), ' ');
        line += v.str();
        if (!comment.empty()) {
            line.resize(std::max<std::size_t>(line.size() + 1, 60), ' ');
            line += "// " + comment;
        }
        out_ << line << "\n";
    }
    // NAME_BITS, NAME_INT, NAME_SIGNED, NAME_Q, NAME_O: ap_fixed<NAME_BITS, NAME_INT, NAME_Q, NAME_O>.
    void format(const std::string& name, const fx::Format& f) {
        add(name + "_BITS", f.width, f.str());
        add(name + "_INT", f.int_bits);
        add(name + "_SIGNED", f.is_signed ? 1 : 0);
        add(name + "_Q", fx::to_string(f.quant));
        add(name + "_O", fx::to_string(f.overflow));
    }

private:
    std::ostringstream& out_;
    std::string prefix_;
};

void stage_defines(Defines& d, const graph::StageNode& s) {
    std::visit(
        [&](const auto& c) {
            using C = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<C, kernels::MvauConfig>) {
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
            } else if constexpr (std::is_same_v<C, kernels::ReluConfig>) {
                d.add("CH", c.channels);
                d.add("SIMD", c.simd);
                d.add("PIXELS", s.pixels_in);
                d.format("INPUT", c.input);
                d.format("OUTPUT", c.output);
            } else if constexpr (std::is_same_v<C, kernels::MaxPoolConfig>) {
                d.add("CH", c.channels);
                d.add("SIMD", c.simd);
                d.add("WINDOW", c.window, "pixels reduced into one");
                d.add("PIXELS", s.pixels_in, "input pixels a frame");
                d.format("INPUT", c.input);
                d.format("OUTPUT", c.output);
            } else if constexpr (std::is_same_v<C, kernels::AddConfig>) {
                d.add("CH", c.channels);
                d.add("SIMD", c.simd);
                d.add("PIXELS", s.pixels_in);
                d.format("INPUT_A", c.input_a);
                d.format("INPUT_B", c.input_b);
                d.format("OUTPUT", c.output);
            } else if constexpr (std::is_same_v<C, kernels::DwcConfig>) {
                d.add("CH", c.channels);
                d.add("IN_WIDTH", c.in_word_bits(), "bits a word in");
                d.add("OUT_WIDTH", c.out_word_bits(), "bits a word out");
                d.add("PIXELS", s.pixels_in);
                d.format("FORMAT", c.format);
            } else if constexpr (std::is_same_v<C, kernels::GrouperConfig>) {
                d.add("N", c.N, "points in");
                d.add("NPOINT", c.G, "groups (sampled centers)");
                d.add("K", c.S, "neighbours a group");
                d.add("D", c.D, "feature channels in; 2*D out");
                d.add("DIST_PE", c.PEs, "distance PEs X");
                d.add("WL", c.WL, "point coordinate bits");
                d.add("IWL", c.IWL);
                d.add("SAMPLING", c.sampling == kernels::Sampling::URS ? 0 : 1, "0 URS, 1 FPS");
                d.add("SORT", c.sort == kernels::KnnSort::Selection ? 0 : 1, "0 selection, 1 insertion");
                d.add("SEED_WIDTH", c.lfsr.SEED_WIDTH);
                d.add("LFSR_SEED", c.lfsr.seed);
                std::uint64_t mask = 0;
                std::string taps;
                for (int t : c.lfsr.taps) {
                    mask |= std::uint64_t(1) << t;
                    taps += (taps.empty() ? "bits " : ", ") + std::to_string(t);
                }
                std::ostringstream m;
                m << "0x" << std::hex << mask << "ull";
                d.add("LFSR_TAPS", m.str(), taps);
                d.add("INIT_FARTHEST", c.init_farthest);
                d.format("FEATURE", c.feature);
                d.format("OUTPUT", c.output_format());
                d.format("DIST", c.distance.format);
            } else if constexpr (std::is_same_v<C, kernels::LabelSelectConfig>) {
                d.add("NUM_CLASSES", c.num_classes);
                d.add("PE", c.pe);
                d.add("NUM_TOP", c.num_top);
                d.add("LABEL_BITS", c.label_bits);
                d.format("INPUT", c.input);
            } else if constexpr (std::is_same_v<C, graph::SplitConfig>) {
                d.add("CH", c.channels);
                d.add("LANES", c.lanes);
                d.add("PIXELS", s.pixels_in);
                d.format("FORMAT", c.format);
            }
        },
        s.config);
}

}  // namespace

std::string config_header(const graph::Graph& g, const timing::Estimate& e) {
    std::ostringstream out;
    out << "// Generated by hls4pc-sim export-hls: " << g.model_name << " on " << g.hw_name << ", weights "
        << g.weights_source << ".\n"
        << "// Formats: X_BITS, X_INT, X_Q, X_O spell ap_fixed<X_BITS, X_INT, X_Q, X_O> (ap_ufixed when "
           "X_SIGNED is 0).\n"
        << "// Cycles: the simulator's latency models (docs/estimate.md), to compare with C/RTL co-simulation.\n"
        << "#pragma once\n\n";
    Defines d(out);
    d.prefix("HLS4PC");
    d.add("CLOCK_MHZ", g.clock_mhz);
    d.add("POINTS", g.points, "points a cloud");
    d.add("CLASSES", g.classes);
    d.format("POINT", g.point_format);
    d.add("EXPECTED_CYCLES_PER_FRAME", e.cycles_per_frame, "bottleneck " + e.bottleneck);
    d.add("EXPECTED_LATENCY_CYCLES", e.latency_cycles, "first point in to label out, one frame");
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const auto& s = g.stages[i];
        out << "\n// " << s.name << " (" << s.kind() << (s.layer.empty() ? "" : ", layer " + s.layer) << ")\n";
        d.prefix(macro_prefix(s.name));
        stage_defines(d, s);
        d.add("CYCLES", e.stages[i].cycles_per_frame, "a frame, never stalled");
        d.add("LAST_OUT_CYCLE", e.stages[i].last_out, "its last output, one frame alone");
    }
    return out.str();
}

}  // namespace hls4pc::hls
