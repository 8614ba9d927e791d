// fold's search, phase by phase (fold_search.hpp; docs/fold.md).
#include "dse/fold_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dse/fold_text.hpp"
#include "util/error.hpp"

namespace hls4pc::dse {

using resources::Resources;

namespace {
// A cost lower by less than this is rounding, not an improvement.
constexpr double kCostSlack = 1e-9;
}  // namespace

FoldResult fold(const FoldProblem& p, const FoldOptions& o) {
    if (!(o.target_sps > 0) || !std::isfinite(o.target_sps))
        throw InputError(describe_bad_value("--target-sps", std::to_string(o.target_sps), "a positive number"));
    FoldSearch s(p, o);
    return s.run();
}

FoldResult FoldSearch::run() {
    FoldResult r;
    r.target_sps = o_.target_sps;
    const double clock_hz = p_.clock_mhz() * 1e6;
    target_ = (std::uint64_t)std::floor(clock_hz / o_.target_sps);
    r.target_cycles = target_;
    budget_text_ = std::to_string((int)std::lround(p_.budget().max_util * 100)) + "% of " + p_.device().name;
    note("target " + rate_text(o_.target_sps) + " samples/s = at most " + std::to_string(target_) +
         " cycles a frame at " + rate_text(p_.clock_mhz()) + " MHz; budget " + budget_text_);

    // 1. The target level.
    const Probe pt = probe(target_);
    met_ = pt.fits && pt.eval.cycles_per_frame <= target_;
    if (met_) {
        state_ = pt.folding;
        state_eval_ = pt.eval;
    } else {
        if (!fitting_level(pt, r)) return done(r);
        bottleneck_steps(r);
    }
    clean_up();
    return finish(r);
}

// ---- 2. a level that fits ------------------------------------------------------------------

// Up from the target by FoldOptions::level_growth (the cost is not monotone in the level at
// the slow end: a slow consumer makes the estimate's FIFOs hold whole frames), then a
// bisection between the last level over budget and the first that fits. The minimal folding
// and the input config are candidates too.
bool FoldSearch::fitting_level(const Probe& at_target, FoldResult& r) {
    if (!at_target.reachable)
        note("level " + std::to_string(target_) + " is out of reach of any parallelism (" +
             at_target.first.bottleneck + " at " + std::to_string(at_target.first.cycles_per_frame) +
             " cycles at its fastest)");
    const Folding minimal = p_.minimal_folding();
    const FoldEval me = p_.evaluate(minimal);
    if (!me.valid) throw InputError("fold: the minimal folding does not build: " + me.error);
    consider(minimal, me);
    const Folding given = p_.base_folding();
    consider(given, p_.evaluate(given));
    const std::uint64_t slowest = std::max<std::uint64_t>(target_ + 1, me.cycles_per_frame);
    std::uint64_t lo = target_;
    std::uint64_t hi = first_fitting_level_up(lo, slowest);
    if (hi == 0 && !have_best_) {
        nothing_fits(at_target, slowest, r);
        return false;
    }
    if (hi == 0) hi = std::max(lo + 1, best_eval_.cycles_per_frame);
    hi = bisect(lo, hi);
    state_ = best_;
    state_eval_ = best_eval_;
    note("bisection: the fastest fitting level is about " + std::to_string(hi) + " cycles; best so far " +
         eval_text(state_eval_));
    return true;
}

// `lo` ends at the last level probed over budget.
std::uint64_t FoldSearch::first_fitting_level_up(std::uint64_t& lo, std::uint64_t slowest) {
    for (std::uint64_t C = lo; C < slowest;) {
        C = std::min(slowest, std::max(C + 1, (std::uint64_t)((double)C * o_.level_growth)));
        if (probe(C).fits) return C;
        lo = C;
    }
    return 0;
}

std::uint64_t FoldSearch::bisect(std::uint64_t lo, std::uint64_t hi) {
    for (int it = 0; it < o_.max_bisection_steps && hi > lo + 1 && (double)hi > (double)lo * o_.bisection_ratio;
         ++it) {
        const std::uint64_t mid = (std::uint64_t)std::sqrt((double)lo * (double)hi);
        const std::uint64_t m = std::min(hi - 1, std::max(lo + 1, mid));
        if (probe(m).fits) hi = m;
        else lo = m;
    }
    return hi;
}

void FoldSearch::nothing_fits(const Probe& at_target, std::uint64_t slowest, FoldResult& r) {
    r.folding = have_closest_ ? closest_ : at_target.folding;
    r.eval = have_closest_ ? closest_eval_ : at_target.eval;
    r.nothing_fits = true;
    r.binding = r.eval.worst_resource;
    r.binding_detail = "no folding found that fits: every level from " + std::to_string(target_) + " to " +
                       std::to_string(slowest) + " cycles exceeds the budget (" + budget_text_ +
                       "); the closest folding found uses " +
                       std::to_string((int)std::lround(r.eval.worst_util * 100)) + "% of the budget in " +
                       r.eval.worst_resource + " (" + eval_text(r.eval) + ")";
    note(r.binding_detail);
}

// ---- 3. bottleneck steps -------------------------------------------------------------------

void FoldSearch::bottleneck_steps(FoldResult& r) {
    for (int step = 0; step < o_.max_steps; ++step) {
        if (state_eval_.cycles_per_frame <= target_) {
            met_ = true;
            return;
        }
        if (!bottleneck_step(r)) return;
    }
}

// The stage(s) at the frame's cycles, each to its cheapest configuration below them (and the
// repair); true when that fits and is faster, else `r` says what binds.
bool FoldSearch::bottleneck_step(FoldResult& r) {
    const std::uint64_t C0 = state_eval_.cycles_per_frame;
    std::vector<std::string> own, slow;
    for (const auto& [name, c] : state_eval_.stage_cycles)
        if (c >= C0) {
            slow.push_back(name);
            const auto o = owners(name);
            if (o.empty()) {
                r.binding = "parallelism";
                r.binding_detail = "stage " + name + " (" + std::to_string(c) +
                                   " cycles a frame) has no folding parameter to speed it up";
            }
            for (const auto& x : o)
                if (std::find(own.begin(), own.end(), x) == own.end()) own.push_back(x);
        }
    if (state_eval_.bottleneck == "source") {
        r.binding = "parallelism";
        r.binding_detail = "the input source (one point word a cycle) takes " + std::to_string(C0) + " cycles";
    }
    if (!r.binding.empty()) return false;
    const std::uint64_t level = C0 - 1;
    Folding f = state_;
    FoldEval first;  // the step's estimate before the repair
    if (speed_up(own, level, f, r)) {
        FoldEval e = p_.evaluate(f);
        first = e;
        if (e.valid && !e.fits) repair(level, f, e);
        if (e.valid && e.fits && e.cycles_per_frame < C0) {
            state_ = f;
            state_eval_ = e;
            consider(f, e);
            note("step: " + names_text(own, 4) + " below " + std::to_string(C0) + " cycles -> " +
                 eval_text(state_eval_));
            return true;
        }
    }
    if (r.binding.empty()) name_binding(first, slow, C0, r);
    note("stop: " + r.binding_detail);
    return false;
}

// Each owner of the slow stages to its cheapest configuration within `level`; false (and
// `r.binding` "parallelism") when one is already at its fastest.
bool FoldSearch::speed_up(const std::vector<std::string>& owners, std::uint64_t level, Folding& f, FoldResult& r) {
    bool stuck = false;
    for (const auto& x : owners) {
        if (x == "knn") {
            f.knn_pes = cands_.knn_pes_for(level);
            if (cands_.knn_cycles(f.knn_pes) > level) {
                stuck = true;
                r.binding = "parallelism";
                r.binding_detail = "the groupers are at their fastest (" + std::to_string(f.knn_pes) + " kNN PEs, " +
                                   std::to_string(cands_.knn_cycles(f.knn_pes)) + " cycles a frame)";
            }
        } else {
            const FoldCandidates::Choice c = cands_.cheapest(x, level, CostWeights{});
            if (!c.reachable) {
                stuck = true;
                r.binding = "parallelism";
                r.binding_detail = "layer " + x + " is at its fastest (PE = C_out, SIMD = C_in)";
            }
            f.layers[x] = c.fold;
        }
    }
    return !stuck;
}

// A step that does not fit: the most over-used resource of its estimate binds.
void FoldSearch::name_binding(const FoldEval& step, const std::vector<std::string>& slow, std::uint64_t cycles,
                              FoldResult& r) const {
    if (!step.valid || step.over.empty()) {
        r.binding = "parallelism";
        r.binding_detail = "no configuration speeds up " + names_text(slow, 4);
        return;
    }
    const auto& limit = p_.budget().limit;
    const Resources& use = step.resources.total;
    std::size_t worst = 0;
    double wu = -1;
    for (std::size_t i = 0; i < Resources::kCount; ++i) {
        const double u = limit[i] > 0 ? use[i] / limit[i] : 0;
        if (u > wu) {
            wu = u;
            worst = i;
        }
    }
    r.binding = Resources::kNames[worst];
    r.binding_detail = "speeding up " + names_text(slow, 4) + " below " + std::to_string(cycles) + " cycles needs " +
                       amount_text(use[worst]) + " " + r.binding + ", over the budget of " +
                       amount_text(limit[worst]) + " (" + budget_text_ + ")";
}

// The knobs that decide a stage's cycles: MVAU layer names and/or "knn".
std::vector<std::string> FoldSearch::owners(const std::string& stage) const {
    std::vector<std::string> o;
    auto add = [&](const std::string& s) {
        if (std::find(o.begin(), o.end(), s) == o.end()) o.push_back(s);
    };
    std::string name = stage;
    const bool dwc = name.size() > 4 && name.compare(name.size() - 4, 4, ".dwc") == 0;
    if (dwc) name = name.substr(0, name.size() - 4);
    for (const auto& l : p_.layers()) {
        if (l.mvau.name == name || (l.relu && l.relu->name == name) || (l.pool && l.pool->name == name)) {
            add(l.name);
            // A converter in front of an MVAU: the lanes of the layer feeding it count too.
            if (dwc && l.mvau.name == name && !l.input_layer.empty()) add(l.input_layer);
        }
    }
    for (const auto& g : p_.groupers())
        if (g.name == name) add("knn");
    return o;
}

// ---- 4. clean-up ---------------------------------------------------------------------------

// At the final level (the target, or the cycles reached) every layer and the kNN PEs try
// cheaper configurations; a change stays when the design fits, keeps the level and costs less.
void FoldSearch::clean_up() {
    const std::uint64_t level = met_ ? target_ : state_eval_.cycles_per_frame;
    for (int pass = 0; pass < o_.clean_up_passes; ++pass) {
        bool improved = false;
        for (std::size_t li = 0; li < p_.layers().size(); ++li) improved = clean_up_layer(li, level) || improved;
        improved = clean_up_knn(level) || improved;
        if (!improved) break;
        note("clean-up pass " + std::to_string(pass + 1) + ": " + eval_text(state_eval_));
    }
}

bool FoldSearch::clean_up_layer(std::size_t li, std::uint64_t level) {
    Folding bestf = state_;
    FoldEval beste = state_eval_;
    for (const auto& f : clean_up_candidates(li, level)) {
        bool within = true;
        for (const auto& [n, c] : f.layers)
            if (c != state_.layers.at(n) && cands_.layer_cycles(cands_.index(n), c) > level) within = false;
        if (!within || f.key() == state_.key()) continue;
        const FoldEval e = p_.evaluate(f);
        if (e.valid && e.fits && e.cycles_per_frame <= level && e.cost < beste.cost - kCostSlack) {
            bestf = f;
            beste = e;
        }
    }
    if (bestf.key() == state_.key()) return false;
    state_ = bestf;
    state_eval_ = beste;
    return true;
}

bool FoldSearch::clean_up_knn(std::uint64_t level) {
    bool improved = false;
    for (int pes : {cands_.knn_pes_for(level), state_.knn_pes - 1}) {
        if (pes < 1 || pes == state_.knn_pes) continue;
        Folding f = state_;
        f.knn_pes = pes;
        const FoldEval e = p_.evaluate(f);
        if (e.valid && e.fits && e.cycles_per_frame <= level && e.cost < state_eval_.cost - kCostSlack) {
            state_ = f;
            state_eval_ = e;
            improved = true;
        }
    }
    return improved;
}

// The current folding with layer `li` (or the layer feeding it) changed: its cheapest
// configurations within the level, at unit and at raised weights; other PE/SIMD splits; the
// narrowest and the default ReLU lanes; lanes matching the layer that feeds it.
std::vector<Folding> FoldSearch::clean_up_candidates(std::size_t li, std::uint64_t level) {
    const auto& l = p_.layers()[li];
    std::vector<Folding> out;
    CostWeights w;
    for (const auto& c : cands_.within(li, level, w, o_.clean_up_choices)) add_variant(l.name, c.fold, out);
    raise_scarce(w, state_eval_);
    for (const auto& c : cands_.within(li, level, w, o_.clean_up_weighted_choices)) add_variant(l.name, c.fold, out);
    add_cheapest_splits(li, level, out);
    if (l.relu) {
        LayerFold c = state_.layers.at(l.name);
        const int v = cands_.narrowest_relu(li, level);
        c.relu_simd = v == c.pe ? 0 : v;
        add_variant(l.name, c, out);
        c.relu_simd = 0;
        add_variant(l.name, c, out);
    }
    add_matching_lanes(li, level, out);
    return out;
}

// Each PE with its cheapest SIMD (and weight memory) within the level.
void FoldSearch::add_cheapest_splits(std::size_t li, std::uint64_t level, std::vector<Folding>& out) {
    const auto& l = p_.layers()[li];
    const LayerFold cur = state_.layers.at(l.name);
    for (int pe : l.pe_options) {
        LayerFold best = cur;
        double bc = std::numeric_limits<double>::infinity();
        for (int simd : l.simd_options)
            for (const auto& ram : cands_.ram_styles(li)) {
                LayerFold c = cur;
                c.pe = pe;
                c.simd = simd;
                c.ram_style = ram;
                if (cands_.layer_cycles(li, c) > level) continue;
                const double cost = p_.budget().cost(p_.layer_resources(l, c));
                if (cost < bc) {
                    bc = cost;
                    best = c;
                }
            }
        if (bc < std::numeric_limits<double>::infinity()) add_variant(l.name, best, out);
    }
}

// Lanes matching the layer feeding this one, on either side: no width converter between them.
void FoldSearch::add_matching_lanes(std::size_t li, std::uint64_t level, std::vector<Folding>& out) {
    const auto& l = p_.layers()[li];
    if (l.input_layer.empty()) return;
    const LayerFold cur = state_.layers.at(l.name);
    const LayerFold& ic = state_.layers.at(l.input_layer);
    const int ilanes = ic.relu_lanes();
    if (ilanes != cur.simd && l.in_channels % ilanes == 0) {
        LayerFold c = cur;
        c.simd = ilanes;
        add_variant(l.name, c, out);
    }
    const std::size_t ii = cands_.index(l.input_layer);
    if (ilanes != cur.simd && p_.layers()[ii].out_channels % cur.simd == 0) {
        LayerFold c = ic;
        c.relu_simd = cur.simd == c.pe ? 0 : cur.simd;
        if (cands_.relu_cycles(ii, c.relu_lanes()) <= level) add_variant(l.input_layer, c, out);
    }
}

void FoldSearch::add_variant(const std::string& layer, const LayerFold& c, std::vector<Folding>& out) const {
    Folding f = state_;
    f.layers[layer] = c;
    out.push_back(std::move(f));
}

void FoldSearch::raise_scarce(CostWeights& w, const FoldEval& e) const {
    for (std::size_t i = 0; i < Resources::kCount; ++i) {
        const double b = p_.budget().limit[i];
        if (b <= 0) continue;
        const double f = std::clamp(e.resources.total[i] / b, o_.weight_ratio_min, o_.weight_ratio_max);
        w.w[i] = std::max(o_.weight_floor, w.w[i] * f * f);
    }
}

// ---- the result ----------------------------------------------------------------------------

FoldResult& FoldSearch::finish(FoldResult& r) {
    // Normalise: an explicit ReLU lane count equal to the PE is the default.
    for (auto& [n, c] : state_.layers)
        if (c.relu_simd == c.pe) c.relu_simd = 0;
    state_eval_ = p_.evaluate(state_);
    r.folding = state_;
    r.eval = state_eval_;
    r.target_met = state_eval_.cycles_per_frame <= target_ && state_eval_.fits;
    if (r.target_met) {
        r.binding.clear();
        r.binding_detail.clear();
    }
    note(std::string(r.target_met ? "target met: " : "target not met: ") + rate_text(state_eval_.samples_per_second) +
         " samples/s, " + eval_text(state_eval_) + ", bottleneck " + state_eval_.bottleneck);
    return done(r);
}

FoldResult& FoldSearch::done(FoldResult& r) const {
    r.log = log_;
    r.evaluations = p_.evaluations();
    return r;
}

}  // namespace hls4pc::dse
