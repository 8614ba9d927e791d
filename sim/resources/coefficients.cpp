#include "resources/coefficients.hpp"

namespace hls4pc::resources {

const char* to_string(FitTarget t) {
    switch (t) {
        case FitTarget::Lut: return "lut";
        case FitTarget::Ff: return "ff";
        case FitTarget::None: break;
    }
    return "none";
}

const CoefficientField* CoefficientSection::find(const std::string& key) const {
    for (const auto& f : fields)
        if (f.key == key) return &f;
    return nullptr;
}

}  // namespace hls4pc::resources
