// ReLU (Relu1D): per lane a zero mux on the sign bit and the output conversion, in LUTs,
// and the lane's output register: base + SIMD * W_out * per-bit coefficients.
#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {
namespace {
class ReluResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        return SectionSchema<LaneCoeffs>("relu")
            .number("base_lut", &LaneCoeffs::base_lut, "control LUTs", FitTarget::Lut)
            .number("base_ff", &LaneCoeffs::base_ff, "control FFs", FitTarget::Ff)
            .number("lut_per_bit", &LaneCoeffs::lut_per_bit, "LUTs a bit of a lane: zero mux + output conversion",
                    FitTarget::Lut)
            .number("ff_per_bit", &LaneCoeffs::ff_per_bit, "FFs a bit of a lane's output register", FitTarget::Ff);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<kernels::ReluConfig>(n.config);
        const auto& k = m.stage<LaneCoeffs>("relu");
        const double bits = (double)c.simd * c.output.width;
        StageResources out;
        out.res.lut = k.base_lut + k.lut_per_bit * bits;
        out.res.ff = k.base_ff + k.ff_per_bit * bits;
        return out;
    }
};
}  // namespace
std::unique_ptr<ResourceModelOf> make_relu_resources() { return std::make_unique<ReluResources>(); }
}  // namespace hls4pc::resources
