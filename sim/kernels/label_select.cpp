#include "kernels/label_select.hpp"

#include <vector>

namespace hls4pc::kernels {

fx::Format LabelSelectConfig::output_format() const {
    fx::Format f = fx::Format::make(label_bits, label_bits, false);
    f.is_integer_type = true;
    return f;
}

void LabelSelectConfig::validate(const std::string& layer) const {
    check_divides(layer, "PECount", pe, "NumClasses", num_classes);
    if (num_top < 1 || num_top > num_classes)
        throw InputError(layer_prefix(layer) + "NumTop " + std::to_string(num_top) + " must be in 1..NumClasses " +
                         std::to_string(num_classes));
    if (label_bits < 1 || label_bits > 32 || ((long long)num_classes - 1) >> label_bits != 0)
        throw InputError(layer_prefix(layer) + "label_bits " + std::to_string(label_bits) +
                         " cannot hold the label NumClasses-1 = " + std::to_string(num_classes - 1));
}

Frame label_select(const LabelSelectConfig& cfg, const Frame& in) {
    cfg.validate();
    const std::size_t N = (std::size_t)cfg.num_classes, K = (std::size_t)cfg.num_top;
    const std::size_t vectors = items_of(in.size(), N, "label_select input", "vector");
    check_raws(in, cfg.input, "label_select input");
    Frame out;
    out.reserve(vectors * K);
    // topval[0..K-1] ascending (topval[K-1] the best), as in FINN.
    std::vector<std::int64_t> topval(K), toplabel(K);
    for (std::size_t v = 0; v < vectors; ++v) {
        std::fill(topval.begin(), topval.end(), cfg.input.min_raw());
        std::fill(toplabel.begin(), toplabel.end(), 0);
        for (std::size_t idx = 0; idx < N; ++idx) {
            const std::int64_t val = in[v * N + idx];
            // Insert at the highest position whose value is strictly smaller, shifting the
            // smaller entries down (the lowest one drops out).
            for (std::size_t i = 0; i < K; ++i) {
                if (!(val > topval[i])) continue;
                if (i + 1 < K && val > topval[i + 1]) {
                    topval[i] = topval[i + 1];
                    toplabel[i] = toplabel[i + 1];
                } else {
                    topval[i] = val;
                    toplabel[i] = (std::int64_t)idx;
                }
            }
        }
        for (std::size_t t = 0; t < K; ++t) out.push_back(toplabel[K - 1 - t]);
    }
    return out;
}

}  // namespace hls4pc::kernels
