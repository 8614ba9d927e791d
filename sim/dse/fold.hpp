// `fold`: a folding (PE/SIMD per MVAU layer, the ReLU lanes, the kNN distance PEs) that
// reaches a target throughput at the least resource cost within a fraction of a device, or
// the fastest folding that fits when the target is out of reach, and what binds it.
// docs/fold.md describes the search; everything here is analytic (timing::estimate and the
// resource models on a graph built without weights), the same figures `estimate` prints.
// This header is the whole of fold: what is asked (fold_options.hpp), what is folded and
// priced (fold_problem.hpp, per-layer configurations in fold_candidates.hpp), the search
// (fold_search.hpp) and the folded config it writes (fold_yaml.hpp).
//
// The search, in short (cycles below are the estimate's cycles a frame; "level" C = every
// stage at most C cycles):
//   1. a level: every layer at its cheapest configuration whose MVAU, ReLU and max-pool are
//      within C (PE, SIMD dividing C_out, C_in; ReLU lanes dividing C_out; the weight
//      memory's ram_style unless kept; res_type only with allow_dsp), "cheapest" as the sum
//      of the layer's own resources over the budget; the fewest kNN PEs giving every grouper
//      <= C. Also the same with the narrowest ReLU lanes (the FIFOs behind them change
//      shape). If the full estimate is over budget, a repair: layers move, one at a time, to
//      other configurations within C that cut the over-budget resources most per use of the
//      others (a greedy knapsack on the layers' own figures, checked by full estimates);
//   2. the target level C = clock / S first; if it does not fit, levels up from it by x1.25
//      (FoldOptions::level_growth; the search's other knobs are FoldOptions too)
//      until one fits, then a bisection between the last over budget and the first that
//      fits (the fastest fitting folding seen is kept; the input config and the minimal
//      folding are candidates too);
//   3. bottleneck steps: the stage(s) at the frame's cycles get their cheapest
//      configuration below them (and the repair), as long as the design fits; the step that
//      does not fit names the binding resource ("parallelism" when a stage cannot go faster);
//   4. clean-up: every layer (and the kNN PEs) tries cheaper configurations that keep the
//      frame within the final level (the target, or the cycles reached) — other PE/SIMD
//      splits, the narrowest ReLU lanes, lanes matching the layer that feeds it — keeping a
//      change when the whole design's cost (sum of resources over budget) falls and it fits.
#pragma once

#include "dse/fold_options.hpp"
#include "dse/fold_problem.hpp"
#include "dse/fold_search.hpp"
#include "dse/fold_yaml.hpp"
