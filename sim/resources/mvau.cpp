// MVAU (Conv1D_pointwise_buffer + _mac, FCMac): FINN's MVAU estimators' structure
// (finn/custom_op/fpgadataflow/matrixvectoractivation.py bram_estimation,
// hls/matrixvectoractivation_hls.py lut_estimation / dsp_estimation) with the library's
// arithmetic (docs/resources.md, "MVAU"):
//   weights   PE*SIMD*W_w bits x NF*SF words, bias PE*W_b x NF, conv buffer SIMD*W_in x SF
//             (Conv only): BRAM (bram18_for) or LUTRAM by ram_style;
//   LUT       base + lut_scale * PE * (SIMD * (mult(W_in, W_w) + adder * W_acc)
//                                      + acc * W_acc + out * W_out) + memory LUTs;
//   DSP       res_type dsp: PE*SIMD * DSP tiles of W_in x W_w (mult LUTs 0, adders scaled);
//   FF        base + SIMD*W_in + PE*SIMD*(W_w + stages * W_mul) + PE*(W_acc + W_out)
//             (coefficients per term; FINN has no FF model — the least certain figure).
#include <cmath>

#include "kernels/arith_common.hpp"
#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {

namespace {

std::string fmt(double v) { return std::to_string((long long)std::llround(v)); }

class MvauResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        using C = MvauCoeffs;
        return SectionSchema<C>("mvau")
            .number("base_lut", &C::base_lut, "control LUTs, once a layer", FitTarget::Lut)
            .number("base_ff", &C::base_ff, "loop counters, FSM, handshakes: FFs once a layer", FitTarget::Ff)
            .number("lut_scale", &C::lut_scale, "scale on the per-PE datapath LUTs (FINN's c1)", FitTarget::Lut, 0, 100)
            .number("adder_lut_per_bit", &C::adder_lut_per_bit, "LUTs an accumulator bit of each SIMD adder")
            .number("acc_lut_per_bit", &C::acc_lut_per_bit, "LUTs an accumulator bit of a PE's bias add")
            .number("output_lut_per_bit", &C::output_lut_per_bit, "LUTs an output bit of a PE's Q_Out conversion")
            .number("dsp_adder_lut_scale", &C::dsp_adder_lut_scale,
                    "res_type dsp: share of the adder LUTs left in fabric", FitTarget::None, 0, 100)
            .number("input_ff_per_bit", &C::input_ff_per_bit, "FFs a bit of the input word (SIMD lanes)", FitTarget::Ff)
            .number("weight_ff_per_bit", &C::weight_ff_per_bit, "FFs a bit of the weight word (PE*SIMD lanes)",
                    FitTarget::Ff)
            .number("product_ff_stages", &C::product_ff_stages, "registered product stages, LUT multipliers",
                    FitTarget::Ff)
            .number("dsp_product_ff_stages", &C::dsp_product_ff_stages, "registered product stages, DSP multipliers",
                    FitTarget::Ff)
            .number("acc_ff_per_bit", &C::acc_ff_per_bit, "FFs a bit of a PE's accumulator", FitTarget::Ff)
            .number("output_ff_per_bit", &C::output_ff_per_bit, "FFs a bit of a PE's output", FitTarget::Ff);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<kernels::MvauConfig>(n.config);
        const auto& k = m.stage<MvauCoeffs>("mvau");
        const bool dsp = n.res_type == "dsp";
        const double pe = c.pe, simd = c.simd;
        const int wi = c.input.width, ww = c.weight.width, wb = c.bias.width, wm = c.mul.width, wa = c.acc.width,
                  wo = c.output.width;
        const std::uint64_t nf = (std::uint64_t)c.neuron_fold(), sf = (std::uint64_t)c.synapse_fold();
        StageResources out;
        Resources& r = out.res;

        // Memories.
        std::string note;
        r += memory_resources(m.memory, n.ram_style, (std::uint64_t)(c.pe * c.simd * ww), nf * sf, 1, &note);
        out.notes.push_back("weights " + note);
        r += memory_resources(m.memory, n.ram_style, (std::uint64_t)(c.pe * wb), nf, 1, &note);
        out.notes.push_back("bias " + note);
        if (c.variant == kernels::MvauVariant::Conv) {  // the library's buffer holds a pixel
            r += memory_resources(m.memory, "auto", (std::uint64_t)(c.simd * wi), sf, 1, &note);
            out.notes.push_back("pixel buffer " + note);
        }

        // Datapath.
        const double mult_luts = dsp ? 0.0 : multiplier_luts(m.multiplier, wi, ww);
        const double adders = (dsp ? k.dsp_adder_lut_scale : 1.0) * k.adder_lut_per_bit * wa;
        // Q_Out's rounding and saturation; none where it is the identity (an MVAU whose
        // requant stage converts: its output is the accumulator, resources/requant.cpp).
        const bool converts = !kernels::holds_exactly(c.output, c.acc);
        const double per_pe =
            simd * (mult_luts + adders) + k.acc_lut_per_bit * wa + (converts ? k.output_lut_per_bit * wo : 0.0);
        r.lut += k.base_lut + k.lut_scale * pe * per_pe;
        if (dsp) {
            const double d = multiplier_dsps(m.multiplier, wi, ww);
            r.dsp += pe * simd * d;
            out.notes.push_back(fmt(pe * simd) + " MAC lanes, " + std::to_string(wi) + "x" + std::to_string(ww) +
                                " multipliers in DSPs (" + fmt(d) + " each)");
        } else {
            out.notes.push_back(fmt(pe * simd) + " MAC lanes, " + std::to_string(wi) + "x" + std::to_string(ww) +
                                " multipliers in LUTs (" + fmt(mult_luts) + " LUT each)");
        }
        const double stages = dsp ? k.dsp_product_ff_stages : k.product_ff_stages;
        r.ff += k.base_ff + k.input_ff_per_bit * simd * wi + pe * simd * (k.weight_ff_per_bit * ww + stages * wm) +
                pe * (k.acc_ff_per_bit * wa + k.output_ff_per_bit * wo);
        return out;
    }
};

}  // namespace

MacLaneCost mvau_lane_cost(const kernels::MvauConfig& c, const ResourceModel& m) {
    const auto& k = m.stage<MvauCoeffs>("mvau");
    const int wi = c.input.width, ww = c.weight.width, wa = c.acc.width;
    MacLaneCost l;
    l.lut_lane_luts = k.lut_scale * (multiplier_luts(m.multiplier, wi, ww) + k.adder_lut_per_bit * wa);
    l.dsp_lane_luts = k.lut_scale * (k.dsp_adder_lut_scale * k.adder_lut_per_bit * wa);
    l.dsp_lane_dsps = multiplier_dsps(m.multiplier, wi, ww);
    return l;
}

std::unique_ptr<ResourceModelOf> make_mvau_resources() { return std::make_unique<MvauResources>(); }

}  // namespace hls4pc::resources
