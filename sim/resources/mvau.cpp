// MVAU (Conv1D_pointwise_buffer + _mac, FCMac): FINN's MVAU estimators' structure
// (finn/custom_op/fpgadataflow/matrixvectoractivation.py bram_estimation,
// hls/matrixvectoractivation_hls.py lut_estimation / dsp_estimation) with the library's
// arithmetic (docs/resources.md, "MVAU"). The memories and lanes follow the stage's schedule:
//   ideal       FINN's MVAU: weights PE*SIMD*W_w bits x NF*SF words, bias PE*W_b x NF;
//               PE*SIMD MAC lanes;
//   as written  Conv1D_pointwise_mac: weightMem[PE][SIMD][TMEM] and biasMem[PE][NF] carry no
//               partition pragma, one memory each of W_w x C_in*C_out and W_b x C_out;
//               PE*SIMD lanes (the pipelined loop unrolls them). FCMac: weightMem and biasMem
//               complete dim=2 (SIMD banks of W_w x PE*TMEM, NF banks of W_b x PE),
//               macRegisters complete dim=1 (PE banks of W_acc x NF); loop_pe / loop_simd
//               have no pragma, so one MAC lane and one accumulator;
//   conv buffer SIMD*W_in x SF (Conv only), by the auto rule; the others by ram_style.
//   LUT       base + lut_scale * (lanes * (mult(W_in, W_w) + adder * W_acc)
//                                 + accumulators * acc * W_acc + PE * out * W_out) + memory LUTs;
//   DSP       res_type dsp: lanes * DSP tiles of W_in x W_w (mult LUTs 0, adders scaled);
//   FF        base + SIMD*W_in + lanes*(W_w + stages * W_mul) + accumulators*W_acc + PE*W_out
//             + PE * the adder tree's pipeline registers (unrolled lanes only): every
//             tree_levels_per_stage-th level of the SIMD-input tree registered,
//             ceil(SIMD/2^l) sums of min(W_acc, W_mul + l) bits at level l (coefficients per
//             term; FINN has no FF model — the least certain figure).
#include <cmath>

#include "graph/schedule.hpp"
#include "kernels/arith_common.hpp"
#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {

namespace {

std::string fmt(double v) { return std::to_string((long long)std::llround(v)); }

// The registers HLS puts into the balanced tree that sums a PE's SIMD products (the
// operator table's add delay lets a few levels share a clock cycle): at every
// `levels_per_stage`-th level below the root, the level's ceil(simd / 2^l) partial sums of
// min(acc, mul + l) bits. The root's sum is the accumulator, counted apart.
double adder_tree_registers(int simd, int mul_bits, int acc_bits, double levels_per_stage) {
    if (levels_per_stage < 1 || simd < 2) return 0;
    const int depth = ceil_log2((std::uint64_t)simd);
    const int step = (int)levels_per_stage;
    double bits = 0;
    for (int l = step; l < depth; l += step)
        bits += std::ceil((double)simd / (double)(1u << l)) * std::min(acc_bits, mul_bits + l);
    return bits;
}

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
            .number("tree_levels_per_stage", &C::tree_levels_per_stage,
                    "adder-tree levels between pipeline registers (0: none registered)", FitTarget::None, 0, 64)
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
        const std::uint64_t P = (std::uint64_t)c.pe, S = (std::uint64_t)c.simd;
        const bool conv = c.variant == kernels::MvauVariant::Conv;
        // The ideal schedule is FINN's MVAU (weights a PE*SIMD-wide word, II 1); the others
        // build the library's kernels as written, like the latency model (timing/mvau.cpp).
        const bool as_written = n.latency.schedule != graph::ScheduleSource::Ideal;
        // FCMac's loop_pe / loop_simd carry no pragma: one multiplier and one adder, rolled.
        const bool rolled = as_written && !conv;
        StageResources out;
        Resources& r = out.res;

        // Memories.
        std::string note;
        auto mem = [&](const std::string& what, const std::string& style, std::uint64_t width, std::uint64_t depth,
                       std::uint64_t banks) {
            r += memory_resources(m.memory, style, width, depth, banks, &note);
            out.notes.push_back(what + " " + note);
        };
        if (!as_written) {
            mem("weights", n.ram_style, P * S * (std::uint64_t)ww, nf * sf, 1);
            mem("bias", n.ram_style, P * (std::uint64_t)wb, nf, 1);
        } else if (conv) {  // weightMem[PE][SIMD][TMEM], biasMem[PE][NF]: no partition pragma
            mem("weightMem[PE][SIMD][TMEM] (unpartitioned)", n.ram_style, (std::uint64_t)ww, P * S * nf * sf, 1);
            mem("biasMem[PE][NF] (unpartitioned)", n.ram_style, (std::uint64_t)wb, P * nf, 1);
        } else {  // FCMac: weightMem and biasMem complete dim=2, macRegisters complete dim=1
            mem("weightMem (complete dim=2: a bank a SIMD lane)", n.ram_style, (std::uint64_t)ww, P * nf * sf, S);
            mem("biasMem (complete dim=2: a bank a neuron fold)", n.ram_style, (std::uint64_t)wb, P, nf);
            mem("macRegisters (complete dim=1: a bank a PE)", "auto", (std::uint64_t)wa, nf, P);
        }
        if (conv) mem("pixel buffer", "auto", S * (std::uint64_t)wi, sf, 1);  // the library's buffer holds a pixel

        // Datapath: MAC lanes (multiplier + adder into the accumulator), accumulators' bias
        // adds, output conversions.
        const double lanes = rolled ? 1.0 : pe * simd, accs = rolled ? 1.0 : pe;
        const double mult_luts = dsp ? 0.0 : multiplier_luts(m.multiplier, wi, ww);
        const double adders = (dsp ? k.dsp_adder_lut_scale : 1.0) * k.adder_lut_per_bit * wa;
        // Q_Out's rounding and saturation; none where it is the identity (an MVAU whose
        // requant stage converts: its output is the accumulator, resources/requant.cpp).
        const bool converts = !kernels::holds_exactly(c.output, c.acc);
        r.lut += k.base_lut + k.lut_scale * (lanes * (mult_luts + adders) + accs * k.acc_lut_per_bit * wa +
                                             pe * (converts ? k.output_lut_per_bit * wo : 0.0));
        const std::string lanes_text =
            fmt(lanes) + " MAC lane" + (lanes == 1 ? "" : "s") + (rolled ? " (FCMac's loops rolled)" : "") + ", ";
        if (dsp) {
            const double d = multiplier_dsps(m.multiplier, wi, ww);
            r.dsp += lanes * d;
            out.notes.push_back(lanes_text + std::to_string(wi) + "x" + std::to_string(ww) +
                                " multipliers in DSPs (" + fmt(d) + " each)");
        } else {
            out.notes.push_back(lanes_text + std::to_string(wi) + "x" + std::to_string(ww) +
                                " multipliers in LUTs (" + fmt(mult_luts) + " LUT each)");
        }
        const double stages = dsp ? k.dsp_product_ff_stages : k.product_ff_stages;
        r.ff += k.base_ff + k.input_ff_per_bit * simd * wi + lanes * (k.weight_ff_per_bit * ww + stages * wm) +
                accs * k.acc_ff_per_bit * wa + pe * k.output_ff_per_bit * wo;
        const double tree = rolled ? 0.0 : adder_tree_registers(c.simd, wm, wa, k.tree_levels_per_stage);
        if (tree > 0) {
            r.ff += pe * tree;
            out.notes.push_back("adder tree of " + std::to_string(c.simd) + " products: " + fmt(tree) +
                                " pipeline FFs a PE (a register every " + fmt(k.tree_levels_per_stage) + " levels)");
        }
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
