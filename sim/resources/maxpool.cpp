// Max-pool (neighbour max, global max): per lane a comparator and a 2:1 mux of the input
// width in LUTs; the running maximum of one pixel (SF words of SIMD lanes) in FFs when it
// is at most buffer_ff_max_depth words, else a memory by the "auto" rule; the output
// register.
#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {
namespace {
class MaxPoolResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        return SectionSchema<LaneCoeffs>("maxpool")
            .number("base_lut", &LaneCoeffs::base_lut, "control LUTs", FitTarget::Lut)
            .number("base_ff", &LaneCoeffs::base_ff, "control FFs", FitTarget::Ff)
            .number("lut_per_bit", &LaneCoeffs::lut_per_bit, "LUTs a bit of a lane: comparator + 2:1 mux",
                    FitTarget::Lut)
            .number("ff_per_bit", &LaneCoeffs::ff_per_bit, "FFs a bit of a lane's output register", FitTarget::Ff)
            .number("buffer_ff_max_depth", &LaneCoeffs::buffer_ff_max_depth,
                    "words of the running-max pixel kept in FFs; deeper ones by the memory auto rule",
                    FitTarget::None, 0, 1 << 20);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<kernels::MaxPoolConfig>(n.config);
        const auto& k = m.stage<LaneCoeffs>("maxpool");
        const double lanes = c.simd;
        const std::uint64_t words = (std::uint64_t)c.fold();
        const std::uint64_t word_bits = (std::uint64_t)c.simd * c.input.width;
        StageResources out;
        out.res.lut = k.base_lut + lanes * k.lut_per_bit * c.input.width;
        out.res.ff = k.base_ff + lanes * k.ff_per_bit * c.output.width;
        if ((double)words <= k.buffer_ff_max_depth) {
            out.res.ff += (double)(words * word_bits);
            out.notes.push_back("pixel buffer " + std::to_string(word_bits) + " b x " + std::to_string(words) +
                                " in FF");
        } else {
            std::string note;
            out.res += memory_resources(m.memory, "auto", word_bits, words, 1, &note);
            out.notes.push_back("pixel buffer " + note);
        }
        return out;
    }
};
}  // namespace
std::unique_ptr<ResourceModelOf> make_maxpool_resources() { return std::make_unique<MaxPoolResources>(); }
}  // namespace hls4pc::resources
