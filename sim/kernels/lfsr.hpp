// The linear-feedback shift register of uniform random sampling (spec section 5).
//
// State s of SEED_WIDTH bits, initial value `seed` (42). One step:
//   b = XOR of s[t] over the taps (library: bits 0, 2, 3, 5)
//   s = (s >> 1) | (b << (SEED_WIDTH - 1))
// The library keeps the state in a local variable, so it restarts from the seed at every
// frame (LfsrReset::PerFrame); LfsrReset::FreeRunning keeps it across frames instead.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hls4pc::kernels {

enum class LfsrReset : std::uint8_t {
    PerFrame,     // restart from `seed` at the start of every frame (the library)
    FreeRunning,  // keep the state from one frame to the next
};
std::string_view to_string(LfsrReset r);
// "per_frame" / "per-frame" / "frame", "free_running" / "free-running" / "free"; throws InputError.
LfsrReset parse_lfsr_reset(std::string_view text);

struct LfsrConfig {
    int SEED_WIDTH = 16;                // bits of the state, 1..64 (library: 16; 32 also used)
    std::vector<int> taps{0, 2, 3, 5};  // state bits XORed into the feedback, each < SEED_WIDTH
    std::uint64_t seed = 42;            // initial state; must fit in SEED_WIDTH bits
    LfsrReset reset = LfsrReset::PerFrame;

    void validate() const;  // throws InputError naming the field
};

class Lfsr {
public:
    explicit Lfsr(const LfsrConfig& config);  // validates

    // Advances one step and returns the new state.
    std::uint64_t step() {
        std::uint64_t b = 0;
        for (int t : taps_) b ^= (state_ >> t) & 1u;
        state_ = (state_ >> 1) | (b << (width_ - 1));
        return state_;
    }
    std::uint64_t state() const { return state_; }
    // Call at the start of every frame: restarts from the seed under LfsrReset::PerFrame,
    // does nothing under FreeRunning.
    void start_frame() {
        if (reset_ == LfsrReset::PerFrame) state_ = seed_;
    }
    void reset() { state_ = seed_; }
    int width() const { return width_; }

private:
    std::vector<int> taps_;
    std::uint64_t seed_ = 0;
    std::uint64_t state_ = 0;
    int width_ = 16;
    LfsrReset reset_ = LfsrReset::PerFrame;
};

// The first `count` states after the seed (state after step 1, 2, ...), for dumps and tests.
std::vector<std::uint64_t> lfsr_sequence(const LfsrConfig& config, std::size_t count);

}  // namespace hls4pc::kernels
