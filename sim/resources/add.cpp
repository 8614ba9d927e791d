// Residual add: per lane an exact adder of max(W_a, W_b) + 1 bits and the output
// conversion in LUTs, the lane's output register in FFs.
#include <algorithm>

#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {
namespace {
class AddResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        return SectionSchema<LaneCoeffs>("add")
            .number("base_lut", &LaneCoeffs::base_lut, "control LUTs", FitTarget::Lut)
            .number("base_ff", &LaneCoeffs::base_ff, "control FFs", FitTarget::Ff)
            .number("adder_lut_per_bit", &LaneCoeffs::adder_lut_per_bit,
                    "LUTs a bit of a lane's exact adder (max(Wa, Wb) + 1 bits)", FitTarget::Lut)
            .number("lut_per_bit", &LaneCoeffs::lut_per_bit, "LUTs a bit of a lane's output conversion", FitTarget::Lut)
            .number("ff_per_bit", &LaneCoeffs::ff_per_bit, "FFs a bit of a lane's output register", FitTarget::Ff);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<kernels::AddConfig>(n.config);
        const auto& k = m.stage<LaneCoeffs>("add");
        const double lanes = c.simd;
        const double sum_bits = std::max(c.input_a.width, c.input_b.width) + 1;
        StageResources out;
        out.res.lut = k.base_lut + lanes * (k.adder_lut_per_bit * sum_bits + k.lut_per_bit * c.output.width);
        out.res.ff = k.base_ff + lanes * k.ff_per_bit * c.output.width;
        return out;
    }
};
}  // namespace
std::unique_ptr<ResourceModelOf> make_add_resources() { return std::make_unique<AddResources>(); }
}  // namespace hls4pc::resources
