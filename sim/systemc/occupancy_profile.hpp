// A FIFO's occupancy over time in a bounded number of bins: every change lands in the bin of
// its cycle (its maximum kept), and when a change falls past the last bin the bins merge
// pairwise (the maximum of each pair) and their span doubles. A run of any length costs
// kBins words a FIFO and O(1) amortised a change, so it can stay on in every SystemC run
// (a VCD keeps every change and is asked for).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "systemc/sim_result.hpp"

namespace hls4pc::systemc {

class OccupancyProfile {
public:
    static constexpr std::size_t kBins = 128;

    OccupancyProfile() : max_(kBins, 0) {}

    // The FIFO holds `words` from cycle `t` on; times never decrease.
    void change(std::uint64_t t, std::uint64_t words) {
        while (t / bin_ >= kBins) merge();
        hold_until(t / bin_);
        max_[t / bin_] = std::max(max_[t / bin_], words);
        level_ = words;
    }

    // The profile up to cycle `end` (the level held since the last change fills the bins to it).
    OccupancyTrace finish(std::uint64_t end) {
        if (end > 0) {
            while ((end - 1) / bin_ >= kBins) merge();
            hold_until((end - 1) / bin_);
        }
        OccupancyTrace t;
        t.bin_cycles = bin_;
        t.max_words.assign(max_.begin(), max_.begin() + (std::ptrdiff_t)std::min(kBins, end ? (end - 1) / bin_ + 1 : 1));
        return t;
    }

private:
    // The level held since the last change covers every bin after its bin up to `b`.
    void hold_until(std::uint64_t b) {
        for (std::uint64_t i = last_ + 1; i <= b; ++i) max_[i] = std::max(max_[i], level_);
        last_ = std::max(last_, b);
    }
    void merge() {
        for (std::size_t i = 0; i < kBins / 2; ++i) max_[i] = std::max(max_[2 * i], max_[2 * i + 1]);
        std::fill(max_.begin() + kBins / 2, max_.end(), 0);
        bin_ *= 2;
        last_ /= 2;
    }

    std::vector<std::uint64_t> max_;
    std::uint64_t bin_ = 1, last_ = 0, level_ = 0;
};

}  // namespace hls4pc::systemc
