// Label select (LabelSelect_Batch): per input lane and top entry a comparator of the score
// width, per top entry a mux of score + label bits, registers for the top list and the
// input word.
#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {
namespace {
class LabelSelectResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        using C = LabelSelectCoeffs;
        return SectionSchema<C>("label_select")
            .number("base_lut", &C::base_lut, "control LUTs", FitTarget::Lut)
            .number("base_ff", &C::base_ff, "control FFs", FitTarget::Ff)
            .number("compare_lut_per_bit", &C::compare_lut_per_bit, "LUTs a score bit, per lane per top entry",
                    FitTarget::Lut)
            .number("mux_lut_per_bit", &C::mux_lut_per_bit, "LUTs a score + label bit, per top entry", FitTarget::Lut)
            .number("ff_per_bit", &C::ff_per_bit, "FFs a bit of the top list and the input word", FitTarget::Ff);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<kernels::LabelSelectConfig>(n.config);
        const auto& k = m.stage<LabelSelectCoeffs>("label_select");
        const double w = c.input.width, l = c.label_bits, pe = c.pe, top = c.num_top;
        StageResources out;
        out.res.lut = k.base_lut + pe * top * k.compare_lut_per_bit * w + top * k.mux_lut_per_bit * (w + l);
        out.res.ff = k.base_ff + k.ff_per_bit * (top * (w + l) + pe * w);
        return out;
    }
};
}  // namespace
std::unique_ptr<ResourceModelOf> make_label_select_resources() { return std::make_unique<LabelSelectResources>(); }
}  // namespace hls4pc::resources
