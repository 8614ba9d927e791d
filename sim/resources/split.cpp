// Split (DuplicateStreams): one word in, the same word to both outputs. A control base and
// one register of the word (FINN's DuplicateStreams has no LUT estimator; ours is a base).
#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {
namespace {
class SplitResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        return SectionSchema<LaneCoeffs>("split")
            .number("base_lut", &LaneCoeffs::base_lut, "control LUTs", FitTarget::Lut)
            .number("base_ff", &LaneCoeffs::base_ff, "control FFs", FitTarget::Ff)
            .number("ff_per_bit", &LaneCoeffs::ff_per_bit, "FFs a bit of the word register", FitTarget::Ff);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<graph::SplitConfig>(n.config);
        const auto& k = m.stage<LaneCoeffs>("split");
        const double word = (double)c.lanes * c.format.width;
        StageResources out;
        out.res.lut = k.base_lut;
        out.res.ff = k.base_ff + k.ff_per_bit * word;
        return out;
    }
};
}  // namespace
std::unique_ptr<ResourceModelOf> make_split_resources() { return std::make_unique<SplitResources>(); }
}  // namespace hls4pc::resources
