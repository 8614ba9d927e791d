// fold's search at one level: the cheapest folding for it (probe) and, over budget, the
// repair; the best foldings seen (fold_search.hpp).
#include <algorithm>
#include <limits>

#include "dse/fold_search.hpp"
#include "dse/fold_text.hpp"

namespace hls4pc::dse {

using resources::Resources;

namespace {
// Added to a move's penalty so that one using nothing else scores by its benefit alone.
constexpr double kPenaltyFloor = 1e-6;
}  // namespace

FoldSearch::Probe FoldSearch::probe(std::uint64_t level) {
    Probe pr;
    Folding f;
    bool reachable = true;
    for (std::size_t i = 0; i < p_.layers().size(); ++i) {
        const FoldCandidates::Choice c = cands_.within(i, level, CostWeights{}, 1).front();
        reachable = reachable && c.reachable;
        f.layers[p_.layers()[i].name] = c.fold;
    }
    f.knn_pes = cands_.knn_pes_for(level);
    if (cands_.knn_cycles(f.knn_pes) > level) reachable = false;
    FoldEval e = p_.evaluate(f);
    consider(f, e);
    try_narrowest_relu(level, f, e);
    pr.first = e;
    pr.reachable = reachable;
    std::string line = "  level " + std::to_string(level) + ": " + eval_text(e);
    if (e.valid && !e.fits) {
        repair(level, f, e);
        line += "; repaired: " + eval_text(e);
    }
    note(line);
    pr.folding = f;
    pr.eval = e;
    pr.fits = e.valid && e.fits;
    return pr;
}

// Narrow streams make the FIFOs after them deep and narrow (BRAM past the SRL depth) instead
// of wide SRLs — a trade the layers' own figures cannot see, so a full estimate judges it.
void FoldSearch::try_narrowest_relu(std::uint64_t level, Folding& f, FoldEval& e) {
    Folding g = f;
    for (std::size_t i = 0; i < p_.layers().size(); ++i) {
        auto& c = g.layers[p_.layers()[i].name];
        const int v = cands_.narrowest_relu(i, level);
        if (v > 0) c.relu_simd = v == c.pe ? 0 : v;
    }
    if (g.key() == f.key()) return;
    const FoldEval ge = p_.evaluate(g);
    consider(g, ge);
    if (ge.valid && ((ge.fits && !e.fits) || (ge.fits == e.fits && ge.cost < e.cost))) {
        f = g;
        e = ge;
    }
}

int FoldSearch::cheapest_relu_lanes(std::size_t li, int pe, std::uint64_t level) {
    const auto& l = p_.layers()[li];
    if (!l.relu) return 0;
    int lanes = -1;
    double best = std::numeric_limits<double>::infinity();
    if (cands_.relu_cycles(li, pe) <= level) {
        lanes = 0;
        best = p_.budget().cost(cands_.relu_resources(li, pe, pe));
    }
    for (int v : l.relu_options)
        if (v != pe && cands_.relu_cycles(li, v) <= level) {
            const double c = p_.budget().cost(cands_.relu_resources(li, pe, v));
            if (c < best) {
                best = c;
                lanes = v;
            }
        }
    return lanes;
}

// Every layer's configurations within `level`, each PE with its cheapest ReLU lanes (they
// cost little), and the folding's own configuration.
std::vector<FoldSearch::LayerMoves> FoldSearch::repair_moves(std::uint64_t level, const Folding& f) {
    std::vector<LayerMoves> moves(p_.layers().size());
    for (std::size_t li = 0; li < moves.size(); ++li) {
        const auto& l = p_.layers()[li];
        auto& options = moves[li].options;
        for (int pe : l.pe_options) {
            const int lanes = cheapest_relu_lanes(li, pe, level);
            if (lanes < 0) continue;
            const Resources rr = l.relu ? cands_.relu_resources(li, pe, lanes ? lanes : pe) : Resources{};
            for (int simd : l.simd_options) {
                if (cands_.mvau_cycles(li, pe, simd) > level) continue;
                for (const auto& res : cands_.res_types(li))
                    for (const auto& ram : cands_.ram_styles(li)) {
                        LayerFold c{pe, simd, lanes, res, ram};
                        options.push_back(Move{c, cands_.mvau_resources(li, c) + rr});
                    }
            }
        }
        const LayerFold& now = f.layers.at(l.name);
        auto it = std::find_if(options.begin(), options.end(), [&](const Move& m) { return m.fold == now; });
        if (it == options.end()) {
            options.push_back(Move{now, p_.layer_resources(l, now)});
            moves[li].current = options.size() - 1;
        } else {
            moves[li].current = (std::size_t)(it - options.begin());
        }
    }
    return moves;
}

// Score: the cut of the over-budget resources (as far as they are over), per use of the
// others, each as a fraction of its budget; use that is or would go over costs more.
std::pair<std::size_t, std::size_t> FoldSearch::best_move(const std::vector<LayerMoves>& moves, const Resources& use,
                                                          const OverBudget& over) const {
    const auto& limit = p_.budget().limit;
    double best_score = 0;
    std::size_t bl = moves.size(), bk = 0;
    for (std::size_t li = 0; li < moves.size(); ++li) {
        const Resources& base = moves[li].options[moves[li].current].res;
        for (std::size_t k = 0; k < moves[li].options.size(); ++k) {
            if (k == moves[li].current) continue;
            const Resources& x = moves[li].options[k].res;
            double benefit = 0, penalty = 0;
            for (std::size_t r = 0; r < Resources::kCount; ++r) {
                const double lim = limit[r];
                if (lim <= 0) continue;
                const double d = x[r] - base[r];
                if (over[r] && d < 0) benefit += std::min(-d, use[r] - lim) / lim;
                if (d > 0) penalty += d / lim * (over[r] || use[r] + d > lim ? o_.repair_overuse_penalty : 1.0);
            }
            if (benefit <= 0) continue;
            const double score = benefit / (penalty + kPenaltyFloor);
            if (score > best_score) {
                best_score = score;
                bl = li;
                bk = k;
            }
        }
    }
    return {bl, bk};
}

bool FoldSearch::repair(std::uint64_t level, Folding& f, FoldEval& e) {
    std::vector<LayerMoves> moves = repair_moves(level, f);
    auto over_budget = [&](const Resources& use, OverBudget& over) {
        bool any = false;
        for (std::size_t r = 0; r < Resources::kCount; ++r) {
            over[r] = p_.budget().exceeds(use, r);
            any = any || over[r];
        }
        return any;
    };
    Resources A = e.resources.total;  // the design's use as the moves change it
    for (int it = 0; it < o_.max_repair_moves; ++it) {
        OverBudget over{};
        if (!over_budget(A, over)) {
            // The layers' figures say it fits: the full estimate decides.
            e = p_.evaluate(f);
            consider(f, e);
            if (e.fits) return true;
            A = e.resources.total;
            if (!over_budget(A, over)) return false;
        }
        const auto [bl, bk] = best_move(moves, A, over);
        if (bl == moves.size()) break;
        LayerMoves& m = moves[bl];
        const Resources d = m.options[bk].res + (-1.0) * m.options[m.current].res;
        A += d;
        m.current = bk;
        f.layers[p_.layers()[bl].name] = m.options[bk].fold;
        if ((it + 1) % o_.repair_check_every == 0) {
            e = p_.evaluate(f);
            consider(f, e);
            if (e.fits) return true;
            A = e.resources.total;
        }
    }
    e = p_.evaluate(f);
    consider(f, e);
    return e.valid && e.fits;
}

void FoldSearch::consider(const Folding& f, const FoldEval& e) {
    if (e.valid && !e.fits && (!have_closest_ || e.worst_util < closest_eval_.worst_util)) {
        have_closest_ = true;
        closest_ = f;
        closest_eval_ = e;
    }
    if (!e.valid || !e.fits) return;
    if (!have_best_ || e.cycles_per_frame < best_eval_.cycles_per_frame ||
        (e.cycles_per_frame == best_eval_.cycles_per_frame && e.cost < best_eval_.cost)) {
        have_best_ = true;
        best_ = f;
        best_eval_ = e;
    }
}

}  // namespace hls4pc::dse
