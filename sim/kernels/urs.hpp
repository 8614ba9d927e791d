// Uniform random sampling (spec section 5): a Fisher–Yates shuffle of the indices 0..N-1
// driven by the LFSR (kernels/lfsr.hpp); the first NPOINT entries are the samples.
//
//   idx[i] = i                                   (i = 0..MAX_N-1, ap_uint<INDEX_WIDTH>)
//   for i = 0 .. steps-1:  s = lfsr.step();  r = s % (MAX_N - i)  (kept in INDEX_WIDTH bits)
//                          swap(idx[i], idx[i + r])
//   emit idx[0 .. MAX_NPOINT-1]
//
// steps = MAX_N for the stand-alone `urs` (the last step swaps with itself) and MAX_N-1 in
// the grouper and urs+kNN kinds. Output: MAX_NPOINT words of ap_uint<INDEX_WIDTH>.
#pragma once

#include <cstdint>
#include <vector>

#include "kernels/kernel_common.hpp"
#include "kernels/lfsr.hpp"

namespace hls4pc::kernels {

enum class UrsSteps : std::uint8_t {
    Full,         // i = 0..N-1: the stand-alone urs / urs_indexed
    AllButLast,   // i = 0..N-2: grouper_urs and urs_knn_* (N-1 steps)
};

struct UrsConfig {
    int MAX_N = 512;        // points to sample from (N)
    int MAX_NPOINT = 256;   // samples emitted (NPOINT / G), <= MAX_N
    int INDEX_WIDTH = 16;   // bits of the index words (and of the offset r), 1..62
    LfsrConfig lfsr;        // SEED_WIDTH (16), taps, seed 42, reset policy
    UrsSteps steps = UrsSteps::Full;

    void validate() const;  // throws InputError naming the field
    int step_count() const { return steps == UrsSteps::Full ? MAX_N : MAX_N - 1; }
    fx::Format index_format() const;  // ap_uint<INDEX_WIDTH>
    // Loop model of spec section 8: N (index init) + steps (shuffle) + NPOINT (emit).
};

struct UrsCounters {
    // Indices or offsets that did not fit INDEX_WIDTH bits and were wrapped (only when
    // MAX_N > 2^INDEX_WIDTH, as ap_uint<INDEX_WIDTH> assignments do in the library).
    std::uint64_t index = 0;
    OverflowCounts overflows() const { return {{"index", index}}; }
};

// Runs the shuffle with an LFSR that the caller owns (the caller calls start_frame()).
// Returns the MAX_NPOINT sampled indices (< 2^INDEX_WIDTH).
std::vector<std::int64_t> urs_sample(const UrsConfig& config, Lfsr& lfsr, UrsCounters* counters = nullptr);

// The stand-alone stage: one frame = MAX_NPOINT index words; the LFSR persists across
// frames under LfsrReset::FreeRunning.
class UrsKernel {
public:
    explicit UrsKernel(const UrsConfig& config);  // validates
    Frame run_frame(UrsCounters* counters = nullptr);
    const UrsConfig& config() const { return config_; }

private:
    UrsConfig config_;
    Lfsr lfsr_;
};

}  // namespace hls4pc::kernels
