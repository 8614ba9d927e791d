// fold's search (docs/fold.md; the phases in short in fold.hpp): FoldResult, fold(), and
// FoldSearch, one object a run holding the best foldings seen. The phases are in
// fold_search.cpp, the probe of a level and its repair in fold_probe.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dse/fold_candidates.hpp"
#include "dse/fold_options.hpp"
#include "dse/fold_problem.hpp"

namespace hls4pc::dse {

struct FoldResult {
    Folding folding;
    FoldEval eval;
    double target_sps = 0;
    std::uint64_t target_cycles = 0;  // clock / target: the cycles a frame the target allows
    bool target_met = false;
    bool nothing_fits = false;        // even the minimal folding exceeds the budget
    // Target not met: what stops a faster folding — a resource ("lut", "bram18", ...) or
    // "parallelism" (the bottleneck stage is as parallel as it can be, or is not foldable).
    std::string binding;
    std::string binding_detail;       // one sentence
    std::size_t evaluations = 0;
    std::vector<std::string> log;     // the search's steps, one line each
};

FoldResult fold(const FoldProblem& p, const FoldOptions& o);

class FoldSearch {
public:
    FoldSearch(const FoldProblem& p, const FoldOptions& o) : p_(p), o_(o), cands_(p, o) {}
    FoldResult run();

private:
    // ---- a level (fold_probe.cpp)
    struct Probe {
        Folding folding;
        FoldEval eval;
        bool fits = false, reachable = true;
        FoldEval first;  // the first round's evaluation (unit weights)
    };
    // Every layer at its cheapest configuration for `level`, the kNN PEs the fewest for it;
    // the narrowest-ReLU variant; the repair when over budget.
    Probe probe(std::uint64_t level);
    // Keeps the variant of `f` with the narrowest ReLU lanes within `level` when it is better.
    void try_narrowest_relu(std::uint64_t level, Folding& f, FoldEval& e);
    // Moves layers to other configurations within `level` (greedy knapsack on the layers' own
    // resources: the most reduction of the over-budget resources per use of the others) until
    // the full evaluation fits, or nothing helps. `f`/`e` are updated; true when it fits.
    bool repair(std::uint64_t level, Folding& f, FoldEval& e);
    struct Move {
        LayerFold fold;
        resources::Resources res;  // the layer's own
    };
    struct LayerMoves {
        std::vector<Move> options;
        std::size_t current = 0;  // the folding's configuration
    };
    std::vector<LayerMoves> repair_moves(std::uint64_t level, const Folding& f);
    int cheapest_relu_lanes(std::size_t li, int pe, std::uint64_t level);  // -1: none within the level
    using OverBudget = std::array<bool, resources::Resources::kCount>;
    // The move (layer, option) with the best score; layer = moves.size() when none helps.
    std::pair<std::size_t, std::size_t> best_move(const std::vector<LayerMoves>& moves, const resources::Resources& use,
                                                  const OverBudget& over) const;
    // Keeps the fastest fitting folding seen, and the over-budget one closest to fitting.
    void consider(const Folding& f, const FoldEval& e);

    // ---- the phases (fold_search.cpp)
    // 2. When the target does not fit: a level that does and the fastest folding there; false
    // when nothing fits (`r` then holds the closest folding).
    bool fitting_level(const Probe& at_target, FoldResult& r);
    std::uint64_t first_fitting_level_up(std::uint64_t& lo, std::uint64_t slowest);  // 0: none
    std::uint64_t bisect(std::uint64_t lo, std::uint64_t hi);  // the first level that fits
    void nothing_fits(const Probe& at_target, std::uint64_t slowest, FoldResult& r);
    // 3. Bottleneck steps while the design fits; a step that does not names what binds.
    void bottleneck_steps(FoldResult& r);
    bool bottleneck_step(FoldResult& r);
    bool speed_up(const std::vector<std::string>& owners, std::uint64_t level, Folding& f, FoldResult& r);
    void name_binding(const FoldEval& step, const std::vector<std::string>& slow, std::uint64_t cycles,
                      FoldResult& r) const;
    std::vector<std::string> owners(const std::string& stage) const;
    // 4. Clean-up: cheaper configurations within the final level.
    void clean_up();
    bool clean_up_layer(std::size_t li, std::uint64_t level);
    bool clean_up_knn(std::uint64_t level);
    std::vector<Folding> clean_up_candidates(std::size_t li, std::uint64_t level);
    void add_cheapest_splits(std::size_t li, std::uint64_t level, std::vector<Folding>& out);
    void add_matching_lanes(std::size_t li, std::uint64_t level, std::vector<Folding>& out);
    void add_variant(const std::string& layer, const LayerFold& c, std::vector<Folding>& out) const;
    // Raises the weights of the resources a full evaluation finds above the budget, lowers
    // those with slack (FoldOptions::weight_ratio_min/max, weight_floor).
    void raise_scarce(CostWeights& w, const FoldEval& e) const;

    FoldResult& finish(FoldResult& r);
    FoldResult& done(FoldResult& r) const;  // the log and the evaluations count
    void note(const std::string& s) { log_.push_back(s); }

    const FoldProblem& p_;
    const FoldOptions& o_;
    FoldCandidates cands_;
    std::uint64_t target_ = 0;  // the target's cycles a frame
    std::string budget_text_;   // "80% of zc706"
    Folding state_;             // the folding the phases improve, and its evaluation
    FoldEval state_eval_;
    bool met_ = false;
    std::vector<std::string> log_;
    bool have_best_ = false;
    Folding best_;
    FoldEval best_eval_;
    bool have_closest_ = false;  // the over-budget folding with the smallest worst use of the budget
    Folding closest_;
    FoldEval closest_eval_;
};

}  // namespace hls4pc::dse
