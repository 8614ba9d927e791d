// Random formats, raws and divisible folds for the arithmetic kernel tests.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "fixed/format.hpp"
#include "support/random_ints.hpp"

namespace arith_test {

using hls4pc::fx::Format;

using testsupport::uniform;

// A format of width in [wmin, wmax] with frac bits `frac`; random modes (WRAP_SM only when
// signed); `p_signed` chance of being signed.
inline Format format_with_frac(std::mt19937_64& rng, int wmin, int wmax, int frac, double p_signed = 1.0) {
    const bool is_signed = std::uniform_real_distribution<double>(0, 1)(rng) < p_signed;
    const int w = uniform(rng, wmin, wmax);
    const auto q = hls4pc::fx::kAllQuant[rng() % 7];
    auto o = hls4pc::fx::kAllOverflow[rng() % 5];
    // Favour WRAP (the library's mode) half of the time.
    if (rng() % 2) o = hls4pc::fx::Overflow::WRAP;
    if (!is_signed && o == hls4pc::fx::Overflow::WRAP_SM) o = hls4pc::fx::Overflow::WRAP;
    return Format::make(w, w - frac, is_signed, q, o);
}

inline Format random_format(std::mt19937_64& rng, int wmin, int wmax, double p_signed = 1.0) {
    const int w = uniform(rng, wmin, wmax);
    return format_with_frac(rng, w, w, uniform(rng, -2, w + 2), p_signed);
}

inline std::int64_t random_raw(std::mt19937_64& rng, const Format& f) {
    switch (rng() % 8) {
        case 0: return f.min_raw();
        case 1: return f.max_raw();
        case 2: return 0;
        default: {
            const std::uint64_t span = (std::uint64_t)f.max_raw() - (std::uint64_t)f.min_raw();
            return (std::int64_t)((std::uint64_t)f.min_raw() + rng() % (span + 1));
        }
    }
}

inline std::vector<std::int64_t> random_raws(std::mt19937_64& rng, const Format& f, std::size_t n) {
    std::vector<std::int64_t> v(n);
    for (auto& x : v) x = random_raw(rng, f);
    return v;
}

}  // namespace arith_test
