#include "kernels/lfsr.hpp"

#include "util/error.hpp"

namespace hls4pc::kernels {

std::string_view to_string(LfsrReset r) {
    return r == LfsrReset::PerFrame ? "per_frame" : "free_running";
}

LfsrReset parse_lfsr_reset(std::string_view text) {
    if (text == "per_frame" || text == "per-frame" || text == "frame") return LfsrReset::PerFrame;
    if (text == "free_running" || text == "free-running" || text == "free") return LfsrReset::FreeRunning;
    throw InputError("LFSR reset policy '" + std::string(text) +
                     "' is unknown, expected per_frame or free_running");
}

void LfsrConfig::validate() const {
    if (SEED_WIDTH < 1 || SEED_WIDTH > 64)
        throw InputError("SEED_WIDTH " + std::to_string(SEED_WIDTH) + " is out of range, expected 1..64");
    if (taps.empty()) throw InputError("LFSR taps: the list is empty, expected at least one bit index");
    for (int t : taps)
        if (t < 0 || t >= SEED_WIDTH)
            throw InputError("LFSR tap " + std::to_string(t) + " is outside the state, expected 0.." +
                             std::to_string(SEED_WIDTH - 1) + " for SEED_WIDTH " + std::to_string(SEED_WIDTH));
    if (SEED_WIDTH < 64 && (seed >> SEED_WIDTH) != 0)
        throw InputError("LFSR seed " + std::to_string(seed) + " does not fit in SEED_WIDTH " +
                         std::to_string(SEED_WIDTH) + " bits");
}

Lfsr::Lfsr(const LfsrConfig& config) {
    config.validate();
    taps_ = config.taps;
    seed_ = config.seed;
    state_ = config.seed;
    width_ = config.SEED_WIDTH;
    reset_ = config.reset;
}

std::vector<std::uint64_t> lfsr_sequence(const LfsrConfig& config, std::size_t count) {
    Lfsr l(config);
    std::vector<std::uint64_t> out;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i) out.push_back(l.step());
    return out;
}

}  // namespace hls4pc::kernels
