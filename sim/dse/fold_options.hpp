// What `fold` is asked for and the knobs of its search (docs/fold.md). The defaults are the
// values the search was tuned with; the CLI sets only the first four.
#pragma once

#include <cstddef>

namespace hls4pc::dse {

struct FoldOptions {
    double target_sps = 0;
    bool allow_dsp = false;         // a layer's multipliers may move to DSPs (res_type dsp); else the config's
    bool choose_ram_style = true;   // a layer's weight memory style (auto / block / distributed); else the config's
    int max_steps = 400;            // bottleneck steps at most

    // Finding a level that fits when the target does not: levels up from the target by this
    // factor (the cost is not monotone at the slow end, so a coarse walk first) ...
    double level_growth = 1.25;
    // ... then a bisection between the last level over budget and the first that fits, of at
    // most this many steps, until the two are within this ratio (or adjacent).
    int max_bisection_steps = 40;
    double bisection_ratio = 1.0005;

    // The repair (a greedy knapsack on the layers' own figures): moves at most, and a full
    // estimate every this many moves (the layers' figures miss the FIFOs and converters).
    int max_repair_moves = 400;
    int repair_check_every = 8;
    // A move's extra use of a resource that is, or would go, over the budget counts this many
    // times more than the same use of one with room.
    double repair_overuse_penalty = 25.0;

    // The clean-up: passes at most; per layer, the cheapest configurations within the final
    // level tried at unit weights and at weights raised for the scarce resources.
    int clean_up_passes = 4;
    std::size_t clean_up_choices = 4;
    std::size_t clean_up_weighted_choices = 2;
    // Those raised weights: w_r *= clamp(use_r / budget_r, min, max)^2, at least `floor`.
    double weight_ratio_min = 0.5;
    double weight_ratio_max = 3.0;
    double weight_floor = 0.05;
};

}  // namespace hls4pc::dse
