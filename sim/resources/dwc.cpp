// Data-width converter: FINN's StreamingDataWidthConverter LUT estimator's structure
// (streamingdatawidthconverter.py lut_estimation: the way up from the input width to
// lcm(in, out) and down to the output width, a LUT a bit of each step that changes width,
// plus the counters), and a buffer of lcm(in, out) lanes in FFs (FINN has no FF model).
#include <numeric>

#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {
namespace {
class DwcResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        return SectionSchema<DwcCoeffs>("dwc")
            .number("base_lut", &DwcCoeffs::base_lut, "control LUTs", FitTarget::Lut)
            .number("base_ff", &DwcCoeffs::base_ff, "control FFs", FitTarget::Ff)
            .number("mux_lut_per_bit", &DwcCoeffs::mux_lut_per_bit, "LUTs a bit of each width-changing step",
                    FitTarget::Lut)
            .number("ff_per_bit", &DwcCoeffs::ff_per_bit, "FFs a bit of the lcm(in, out)-lane buffer", FitTarget::Ff);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<kernels::DwcConfig>(n.config);
        const auto& k = m.stage<DwcCoeffs>("dwc");
        const std::uint64_t in = (std::uint64_t)c.in_word_bits(), o = (std::uint64_t)c.out_word_bits();
        const std::uint64_t lcm = (std::uint64_t)c.lcm_lanes() * (std::uint64_t)c.format.width;
        double mux_bits = 0, counters = 0;
        if (in != lcm) {
            mux_bits += (double)lcm;
            counters += ceil_log2(lcm / in);
        }
        if (lcm != o) {
            mux_bits += (double)o;
            counters += ceil_log2(lcm / o);
        }
        StageResources out;
        out.res.lut = k.base_lut + k.mux_lut_per_bit * mux_bits + counters;
        out.res.ff = k.base_ff + k.ff_per_bit * (double)lcm + counters;
        out.notes.push_back(std::to_string(in) + " b -> " + std::to_string(o) + " b words, buffer " +
                            std::to_string(lcm) + " b in FF");
        return out;
    }
};
}  // namespace
std::unique_ptr<ResourceModelOf> make_dwc_resources() { return std::make_unique<DwcResources>(); }
}  // namespace hls4pc::resources
