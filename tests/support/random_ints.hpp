// A uniform integer draw for the randomised tests (kernels, sampling, arithmetic).
#pragma once

#include <cstdint>
#include <random>

namespace testsupport {

// An integer in [lo, hi], both inclusive.
inline int uniform(std::mt19937_64& rng, int lo, int hi) {
    return lo + (int)(rng() % (std::uint64_t)(hi - lo + 1));
}

}  // namespace testsupport
