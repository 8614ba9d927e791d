#include "kernels/urs.hpp"

#include "util/error.hpp"

namespace hls4pc::kernels {

void UrsConfig::validate() const {
    if (MAX_N < 1 || MAX_N > (1 << 24))
        throw InputError("MAX_N " + std::to_string(MAX_N) + " is out of range, expected 1..16777216 points");
    if (MAX_NPOINT < 0 || MAX_NPOINT > MAX_N)
        throw InputError("MAX_NPOINT " + std::to_string(MAX_NPOINT) + " is out of range, expected 0..MAX_N (" +
                         std::to_string(MAX_N) + ")");
    if (INDEX_WIDTH < 1 || INDEX_WIDTH > 62)
        throw InputError("INDEX_WIDTH " + std::to_string(INDEX_WIDTH) + " is out of range, expected 1..62");
    lfsr.validate();
}

fx::Format UrsConfig::index_format() const {
    fx::Format f = fx::Format::make(INDEX_WIDTH, INDEX_WIDTH, false);
    f.is_integer_type = true;
    return f;
}

std::vector<std::int64_t> urs_sample(const UrsConfig& config, Lfsr& lfsr, UrsCounters* counters) {
    const std::uint64_t mask = (std::uint64_t(1) << config.INDEX_WIDTH) - 1;
    std::uint64_t index_ovf = 0;
    const int n = config.MAX_N;
    std::vector<std::uint64_t> idx((std::size_t)n);
    for (int i = 0; i < n; ++i) {
        idx[(std::size_t)i] = (std::uint64_t)i & mask;
        if ((std::uint64_t)i > mask) ++index_ovf;
    }
    const int steps = config.step_count();
    for (int i = 0; i < steps; ++i) {
        const std::uint64_t s = lfsr.step();
        std::uint64_t r = s % (std::uint64_t)(n - i);
        if (r > mask) {  // ap_uint<INDEX_WIDTH> rand_offset = seed % (MAX_N - i)
            ++index_ovf;
            r &= mask;
        }
        std::swap(idx[(std::size_t)i], idx[(std::size_t)i + r]);
    }
    std::vector<std::int64_t> out;
    out.reserve((std::size_t)config.MAX_NPOINT);
    for (int i = 0; i < config.MAX_NPOINT; ++i) out.push_back((std::int64_t)idx[(std::size_t)i]);
    if (counters) counters->index += index_ovf;
    return out;
}

UrsKernel::UrsKernel(const UrsConfig& config) : config_(config), lfsr_((config.validate(), config.lfsr)) {}

Frame UrsKernel::run_frame(UrsCounters* counters) {
    lfsr_.start_frame();
    return urs_sample(config_, lfsr_, counters);
}

}  // namespace hls4pc::kernels
