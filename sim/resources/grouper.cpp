// Grouper (URS/FPS sampling + kNN by selection + grouping, spec section 7). No FINN
// counterpart: a structural model from the library's buffers and loops (docs/resources.md,
// "Grouper" — the least certain model after the FF figures):
//   buffers   points N x 3*WL, distances N x W_d, indices N x index_bits — each in
//             ceil(X / bank_ports) banks, the X distance PEs reading X words a cycle; the
//             features N x D*W_f and the URS sample order N x index_bits (FPS: the running
//             distances, N x W_d in banks) in one bank; by grouper.ram_style;
//   X PEs     3 subtractors and 2 adders of W_d bits in LUTs, 3 squarers W_d x W_d in LUTs
//             or DSPs (grouper.pe_multiplier), pe_ff_stages registers of W_d bits;
//   selection X candidates of W_d + index bits compared a cycle, the running minimum;
//   output    the 2D-lane vector, the center's features and xyz in FFs; a control base.
#include <cmath>

#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {

namespace {

int distance_bits(const kernels::GrouperConfig& c) { return c.distance.use_double ? 64 : c.distance.format.width; }

class GrouperResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        using C = GrouperCoeffs;
        return SectionSchema<C>("grouper")
            .number("base_lut", &C::base_lut, "control and the LFSR, LUTs", FitTarget::Lut)
            .number("base_ff", &C::base_ff, "control and the LFSR, FFs", FitTarget::Ff)
            .choice("ram_style", &C::ram_style, {"block", "distributed", "auto"}, "memory kind of its buffers")
            .number("bank_ports", &C::bank_ports, "reads a buffer bank serves a cycle", FitTarget::None, 1, 64)
            .number("index_bits", &C::index_bits, "bits of a point index", FitTarget::None, 1, 64)
            .choice("pe_multiplier", &C::pe_multiplier, {"lut", "dsp"}, "the distance PEs' squarers in LUTs or DSPs")
            .number("sub_lut_per_bit", &C::sub_lut_per_bit, "LUTs a bit of the 3 subtractors of a PE", FitTarget::Lut)
            .number("adder_lut_per_bit", &C::adder_lut_per_bit, "LUTs a bit of the 2 adders of a PE", FitTarget::Lut)
            .number("pe_ff_stages", &C::pe_ff_stages, "registers a PE, in distance-format words", FitTarget::Ff)
            .number("select_lut_per_bit", &C::select_lut_per_bit, "LUTs a distance + index bit, per candidate",
                    FitTarget::Lut)
            .number("select_ff_per_bit", &C::select_ff_per_bit,
                    "FFs a distance + index bit of the running minimum and the candidates", FitTarget::Ff)
            .number("output_ff_per_bit", &C::output_ff_per_bit, "FFs a bit of the output vector and the center",
                    FitTarget::Ff);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<kernels::GrouperConfig>(n.config);
        const auto& k = m.stage<GrouperCoeffs>("grouper");
        const std::uint64_t N = (std::uint64_t)c.N, X = (std::uint64_t)c.PEs;
        const std::uint64_t banks = (std::uint64_t)std::ceil((double)X / k.bank_ports);
        const std::uint64_t bank_depth = (N + banks - 1) / banks;
        const std::uint64_t wd = (std::uint64_t)distance_bits(c), wi = (std::uint64_t)k.index_bits;
        StageResources out;
        Resources& r = out.res;
        auto mem = [&](const std::string& what, std::uint64_t width, std::uint64_t depth, std::uint64_t b) {
            std::string note;
            r += memory_resources(m.memory, k.ram_style, width, depth, b, &note);
            out.notes.push_back(what + " " + note);
        };
        mem("points", 3 * (std::uint64_t)c.WL, bank_depth, banks);
        mem("distances", wd, bank_depth, banks);
        mem("indices", wi, bank_depth, banks);
        mem("features", (std::uint64_t)c.D * (std::uint64_t)c.feature.width, N, 1);
        if (c.sampling == kernels::Sampling::URS) mem("URS order", wi, N, 1);
        else mem("FPS distances", wd, bank_depth, banks);

        const Resources pe = grouper_pe_cost(c, m);
        r += (double)X * pe;
        out.notes.push_back(std::to_string(X) + " distance PEs, squarers " + std::to_string(wd) + "x" +
                            std::to_string(wd) + " in " + (k.pe_multiplier == "dsp" ? "DSPs" : "LUTs") + " (" +
                            std::to_string((long long)std::llround(pe.lut)) + " LUT, " +
                            std::to_string((long long)std::llround(pe.dsp)) + " DSP a PE)");

        const double cand_bits = (double)(wd + wi);
        r.lut += k.select_lut_per_bit * (double)X * cand_bits;
        r.ff += k.select_ff_per_bit * (double)(X + 1) * cand_bits;
        const double d_bits = (double)c.D * c.output_format().width;
        r.ff += k.output_ff_per_bit * (2 * d_bits + (double)c.D * c.feature.width + 3.0 * c.WL);
        r.lut += k.base_lut;
        r.ff += k.base_ff;
        return out;
    }
};

}  // namespace

Resources grouper_pe_cost(const kernels::GrouperConfig& c, const ResourceModel& m) {
    const auto& k = m.stage<GrouperCoeffs>("grouper");
    const int wd = distance_bits(c);
    Resources pe;
    pe.lut = 3 * k.sub_lut_per_bit * wd + 2 * k.adder_lut_per_bit * wd;
    if (k.pe_multiplier == "dsp") pe.dsp = 3 * multiplier_dsps(m.multiplier, wd, wd);
    else pe.lut += 3 * multiplier_luts(m.multiplier, wd, wd);
    pe.ff = k.pe_ff_stages * wd;
    return pe;
}

std::unique_ptr<ResourceModelOf> make_grouper_resources() { return std::make_unique<GrouperResources>(); }

}  // namespace hls4pc::resources
