// Requant (the simulator's glue): per lane, a rounding adder on the kept bits where the
// conversion rounds (not AP_TRN), a saturating select of the output bits where it overflows
// under a saturating mode (not AP_WRAP), and the lane's output register:
// base + SIMD x (round x kept + saturate x W_out) LUTs, base + SIMD x W_out FFs.
#include <algorithm>

#include "fixed/library_modes.hpp"
#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {
namespace {
class RequantResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        return SectionSchema<RequantCoeffs>("requant")
            .number("base_lut", &RequantCoeffs::base_lut, "control LUTs", FitTarget::Lut)
            .number("base_ff", &RequantCoeffs::base_ff, "control FFs", FitTarget::Ff)
            .number("round_lut_per_bit", &RequantCoeffs::round_lut_per_bit,
                    "LUTs a kept bit of a lane: the rounding adder (where the conversion rounds, not AP_TRN)",
                    FitTarget::Lut)
            .number("saturate_lut_per_bit", &RequantCoeffs::saturate_lut_per_bit,
                    "LUTs an output bit of a lane: the saturating select (where it overflows, not AP_WRAP)",
                    FitTarget::Lut)
            .number("ff_per_bit", &RequantCoeffs::ff_per_bit, "FFs an output bit of a lane's output register",
                    FitTarget::Ff);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<kernels::RequantConfig>(n.config);
        const auto& k = m.stage<RequantCoeffs>("requant");
        const int dropped = std::max(0, c.input.frac_bits() - c.output.frac_bits());
        const double kept = std::max(1, c.input.width - dropped);
        const bool rounds = fx::conversion_rounds(c.input, c.output) && c.output.quant != fx::Quant::TRN;
        const bool saturates = fx::conversion_overflows(c.input, c.output) && c.output.overflow != fx::Overflow::WRAP;
        const double lane_luts = (rounds ? k.round_lut_per_bit * kept : 0.0) +
                                 (saturates ? k.saturate_lut_per_bit * c.output.width : 0.0);
        StageResources out;
        out.res.lut = k.base_lut + c.simd * lane_luts;
        out.res.ff = k.base_ff + k.ff_per_bit * c.simd * c.output.width;
        return out;
    }
};
}  // namespace
std::unique_ptr<ResourceModelOf> make_requant_resources() { return std::make_unique<RequantResources>(); }
}  // namespace hls4pc::resources
