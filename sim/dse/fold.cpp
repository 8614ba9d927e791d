// fold: the resource-aware folding search (fold.hpp; docs/fold.md).
#include "dse/fold.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "graph/builder.hpp"
#include "resources/resource_model_of.hpp"
#include "timing/estimate.hpp"
#include "timing/latency_model.hpp"
#include "util/error.hpp"

namespace hls4pc::dse {

namespace {

using resources::Resources;

constexpr const char* kResourceNames[] = {"lut", "ff", "bram18", "lutram", "dsp"};

double field(const Resources& r, int i) {
    switch (i) {
        case 0: return r.lut;
        case 1: return r.ff;
        case 2: return r.bram18;
        case 3: return r.lutram;
        default: return r.dsp;
    }
}

std::vector<int> divisors(int n) {
    std::vector<int> d;
    for (int i = 1; i <= n; ++i)
        if (n % i == 0) d.push_back(i);
    return d;
}

// Per-resource weights of the comparison cost: sum_r w_r * x_r / budget_r.
struct Weights {
    double w[5] = {1, 1, 1, 1, 1};
    bool operator==(const Weights& o) const { return std::equal(w, w + 5, o.w); }
};

double weighted(const Resources& r, const resources::Resources& limit, const Weights& w) {
    double c = 0;
    for (int i = 0; i < 5; ++i) {
        const double x = field(r, i), b = field(limit, i);
        if (x <= 0) continue;
        c += w.w[i] * (b > 0 ? x / b : 1e9);
    }
    return c;
}

std::string fmt_k(double v) {
    char b[32];
    if (std::fabs(v) >= 10000) std::snprintf(b, sizeof b, "%.1fk", v / 1000);
    else std::snprintf(b, sizeof b, "%.0f", v);
    return b;
}

std::string fmt_sps(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
}

}  // namespace

std::string Folding::key() const {
    std::string k = "knn=" + std::to_string(knn_pes);
    for (const auto& [n, l] : layers)
        k += ";" + n + ":" + std::to_string(l.pe) + "," + std::to_string(l.simd) + "," + std::to_string(l.relu_simd) +
             "," + l.res_type + "," + l.ram_style;
    return k;
}

// ---- the problem ---------------------------------------------------------------------------

FoldProblem::FoldProblem(graph::ModelSpec model, graph::HwSpec base, resources::ResourceModel resource_model,
                         resources::Device device, double max_util)
    : model_(std::move(model)), base_(std::move(base)), rm_(std::move(resource_model)), device_(std::move(device)) {
    if (!(max_util > 0 && max_util <= 1.0))
        throw InputError(describe_bad_value("--max-util", std::to_string(max_util), "a fraction in (0, 1]"));
    budget_.max_util = max_util;
    budget_.limit = max_util * device_.capacity();
    for (const auto& name : graph::mvau_layer_names(model_)) {
        Layer l;
        l.name = name;
        layers_.push_back(std::move(l));
    }
    // The template graph: the minimal folding (every layer present, lanes 1).
    graph::BuildOptions b;
    b.with_weights = false;
    const graph::Graph g = graph::build_graph(model_, hw_for(minimal_folding()), b);
    auto find_layer = [&](const std::string& n) -> Layer* {
        for (auto& l : layers_)
            if (l.name == n) return &l;
        return nullptr;
    };
    for (const auto& s : g.stages) {
        const std::string kind = s.kind();
        if (kind == "mvau") {
            Layer* l = find_layer(s.layer);
            if (!l) throw std::logic_error("fold: MVAU stage '" + s.name + "' of an unknown layer '" + s.layer + "'");
            const auto& c = std::get<kernels::MvauConfig>(s.config);
            l->mvau = s;
            l->in_channels = c.in_channels;
            l->out_channels = c.out_channels;
            l->weight_bits = c.weight.width;
            l->pe_options = divisors(c.out_channels);
            l->simd_options = divisors(c.in_channels);
            l->relu_options = divisors(c.out_channels);
        } else if (kind == "relu") {
            if (Layer* l = find_layer(s.layer)) l->relu = s;
        } else if (kind == "maxpool") {
            const int ch = s.inputs.empty() ? -1 : s.inputs[0];
            const int prod = ch >= 0 ? g.channels[ch].producer : -1;
            if (prod >= 0 && g.stages[prod].kind() == "relu")
                if (Layer* l = find_layer(g.stages[prod].layer)) l->pool = s;
        } else if (kind == "grouper") {
            groupers_.push_back(s);
            max_knn_pes_ = std::max(max_knn_pes_, std::get<kernels::GrouperConfig>(s.config).N);
        }
    }
    for (auto& l : layers_) {
        if (l.in_channels == 0) throw std::logic_error("fold: layer '" + l.name + "' has no MVAU stage in the graph");
        // Up the stream to the ReLU whose lanes reach this MVAU (through DWCs, pools, splits, adds).
        int ch = l.mvau.inputs.empty() ? -1 : l.mvau.inputs[0];
        for (int guard = 0; ch >= 0 && guard < 64; ++guard) {
            const int prod = g.channels[ch].producer;
            if (prod < 0) break;
            const auto& s = g.stages[prod];
            const std::string kind = s.kind();
            if (kind == "relu") {
                l.input_layer = s.layer;
                break;
            }
            if (kind == "dwc" || kind == "maxpool" || kind == "split" || kind == "add") {
                ch = s.inputs.empty() ? -1 : s.inputs[0];
                continue;
            }
            break;  // a grouper (full-width words) or anything else
        }
    }
}

const FoldProblem::Layer& FoldProblem::layer(const std::string& name) const {
    for (const auto& l : layers_)
        if (l.name == name) return l;
    throw std::logic_error("fold: no layer '" + name + "'");
}

Folding FoldProblem::base_folding() const {
    Folding f;
    f.knn_pes = base_.knn_pes;
    for (const auto& l : layers_) {
        const graph::LayerFolding& b = base_.folding(l.name);
        f.layers[l.name] = LayerFold{b.pe, b.simd, b.relu_simd, b.res_type, b.ram_style};
    }
    return f;
}

Folding FoldProblem::minimal_folding() const {
    Folding f;
    f.knn_pes = 1;
    for (const auto& l : layers_) {
        LayerFold c;
        if (base_.has_layer(l.name) || base_.has_layer("default")) {
            const graph::LayerFolding& b = base_.folding(l.name);
            c.res_type = b.res_type;
            c.ram_style = b.ram_style;
        }
        f.layers[l.name] = c;
    }
    return f;
}

graph::HwSpec FoldProblem::hw_for(const Folding& f) const {
    graph::HwSpec hw = base_;
    hw.knn_pes = f.knn_pes;
    for (const auto& [name, c] : f.layers) {
        graph::LayerFolding x;
        if (base_.has_layer(name) || base_.has_layer("default")) x = base_.folding(name);
        x.pe = c.pe;
        x.simd = c.simd;
        x.relu_simd = c.relu_simd;
        x.res_type = c.res_type;
        x.ram_style = c.ram_style;
        hw.layers[name] = x;
    }
    return hw;
}

FoldEval FoldProblem::evaluate(const Folding& f) const {
    const std::string key = f.key();
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    ++evaluations_;
    FoldEval e;
    try {
        graph::BuildOptions b;
        b.with_weights = false;
        const graph::Graph g = graph::build_graph(model_, hw_for(f), b);
        const timing::Estimate t = timing::estimate(g);
        e.cycles_per_frame = t.cycles_per_frame;
        e.samples_per_second = t.samples_per_second();
        e.bottleneck = t.bottleneck;
        for (const auto& s : t.stages) e.stage_cycles.emplace_back(s.name, s.cycles_per_frame);
        e.resources = resources::estimate_resources(g, t.fifo_depths, rm_, device_);
        e.valid = true;
    } catch (const InputError& x) {
        e.valid = false;
        e.error = x.what();
        cache_[key] = e;
        return e;
    }
    e.fits = true;
    e.worst_util = 0;
    for (int i = 0; i < 5; ++i) {
        const double x = field(e.resources.total, i), b = field(budget_.limit, i);
        const double u = b > 0 ? x / b : (x > 0 ? std::numeric_limits<double>::infinity() : 0.0);
        if (x > b + 1e-9) {
            e.fits = false;
            e.over.push_back(kResourceNames[i]);
        }
        if (x > 0) e.cost += b > 0 ? u : 1e9;
        if (u > e.worst_util) {
            e.worst_util = u;
            e.worst_resource = kResourceNames[i];
        }
    }
    cache_[key] = e;
    return e;
}

std::uint64_t FoldProblem::mvau_cycles(const Layer& l, const LayerFold& c) const {
    graph::StageNode n = l.mvau;
    auto& cfg = std::get<kernels::MvauConfig>(n.config);
    cfg.pe = c.pe;
    cfg.simd = c.simd;
    return timing::latency_model("mvau").schedule(n).busy_cycles();
}

namespace {
int relu_lanes(const LayerFold& c) { return c.relu_simd > 0 ? c.relu_simd : c.pe; }
}  // namespace

std::uint64_t FoldProblem::relu_cycles(const Layer& l, const LayerFold& c) const {
    if (!l.relu) return 0;
    const int lanes = relu_lanes(c);
    graph::StageNode r = *l.relu;
    std::get<kernels::ReluConfig>(r.config).simd = lanes;
    std::uint64_t cyc = timing::latency_model("relu").schedule(r).busy_cycles();
    if (l.pool) {
        graph::StageNode p = *l.pool;
        std::get<kernels::MaxPoolConfig>(p.config).simd = lanes;
        cyc = std::max(cyc, timing::latency_model("maxpool").schedule(p).busy_cycles());
    }
    return cyc;
}

std::uint64_t FoldProblem::grouper_cycles(int pes) const {
    std::uint64_t c = 0;
    for (auto n : groupers_) {
        std::get<kernels::GrouperConfig>(n.config).PEs = pes;
        c = std::max(c, timing::latency_model("grouper").schedule(n).busy_cycles());
    }
    return c;
}

namespace {

Resources mvau_part(const FoldProblem::Layer& l, const LayerFold& c, const resources::ResourceModel& m) {
    graph::StageNode n = l.mvau;
    auto& cfg = std::get<kernels::MvauConfig>(n.config);
    cfg.pe = c.pe;
    cfg.simd = c.simd;
    n.res_type = c.res_type;
    n.ram_style = c.ram_style;
    return resources::resource_model_of("mvau").estimate(n, m);
}

// The ReLU, its max-pool, and the DWC between the MVAU and the ReLU when their lanes differ.
Resources relu_part(const FoldProblem::Layer& l, int pe, int lanes, const resources::ResourceModel& m) {
    Resources r;
    if (!l.relu) return r;
    graph::StageNode n = *l.relu;
    std::get<kernels::ReluConfig>(n.config).simd = lanes;
    r += resources::resource_model_of("relu").estimate(n, m);
    if (l.pool) {
        graph::StageNode p = *l.pool;
        std::get<kernels::MaxPoolConfig>(p.config).simd = lanes;
        r += resources::resource_model_of("maxpool").estimate(p, m);
    }
    if (lanes != pe) {
        graph::StageNode d = *l.relu;
        kernels::DwcConfig dc;
        dc.channels = l.out_channels;
        dc.in_lanes = pe;
        dc.out_lanes = lanes;
        dc.format = std::get<kernels::ReluConfig>(l.relu->config).input;
        d.config = dc;
        r += resources::resource_model_of("dwc").estimate(d, m);
    }
    return r;
}

}  // namespace

Resources FoldProblem::layer_resources(const Layer& l, const LayerFold& c) const {
    return mvau_part(l, c, rm_) + relu_part(l, c.pe, relu_lanes(c), rm_);
}

Resources FoldProblem::knn_resources(int pes) const {
    Resources r;
    for (auto n : groupers_) {
        std::get<kernels::GrouperConfig>(n.config).PEs = pes;
        r += resources::resource_model_of("grouper").estimate(n, rm_);
    }
    return r;
}

// ---- the search ----------------------------------------------------------------------------

namespace {

struct Choice {
    LayerFold fold;
    bool reachable = true;  // every stage of the layer within the level
    double cost = 0;        // weighted local cost
};

std::string join(const std::vector<std::string>& v, std::size_t at_most = 1000) {
    std::string s;
    for (std::size_t i = 0; i < v.size() && i < at_most; ++i) s += (s.empty() ? "" : ", ") + v[i];
    if (v.size() > at_most) s += " and " + std::to_string(v.size() - at_most) + " more";
    return s;
}

class Search {
public:
    Search(const FoldProblem& p, const FoldOptions& o) : p_(p), o_(o) {
        const Folding base = p.minimal_folding();
        for (std::size_t i = 0; i < p.layers().size(); ++i) {
            const auto& l = p.layers()[i];
            index_[l.name] = i;
            const LayerFold& b = base.layers.at(l.name);
            res_options_.push_back(o.allow_dsp ? std::vector<std::string>{"lut", "dsp"}
                                               : std::vector<std::string>{b.res_type});
            ram_options_.push_back(o.choose_ram_style ? std::vector<std::string>{"auto", "block", "distributed"}
                                                      : std::vector<std::string>{b.ram_style});
        }
    }

    FoldResult run();

private:
    // ---- cached local figures of one layer
    std::uint64_t mvau_cyc(std::size_t li, int pe, int simd) {
        const auto key = std::make_tuple(li, pe, simd);
        auto it = mvau_cyc_.find(key);
        if (it != mvau_cyc_.end()) return it->second;
        LayerFold c;
        c.pe = pe;
        c.simd = simd;
        return mvau_cyc_[key] = p_.mvau_cycles(p_.layers()[li], c);
    }
    std::uint64_t relu_cyc(std::size_t li, int lanes) {
        const auto key = std::make_pair(li, lanes);
        auto it = relu_cyc_.find(key);
        if (it != relu_cyc_.end()) return it->second;
        LayerFold c;
        c.pe = lanes;
        return relu_cyc_[key] = p_.relu_cycles(p_.layers()[li], c);
    }
    const Resources& mvau_res(std::size_t li, const LayerFold& c) {
        const auto key = std::make_tuple(li, c.pe, c.simd, c.res_type, c.ram_style);
        auto it = mvau_res_.find(key);
        if (it != mvau_res_.end()) return it->second;
        return mvau_res_[key] = mvau_part(p_.layers()[li], c, p_.resource_model());
    }
    const Resources& relu_res(std::size_t li, int pe, int lanes) {
        const auto key = std::make_tuple(li, pe, lanes);
        auto it = relu_res_.find(key);
        if (it != relu_res_.end()) return it->second;
        return relu_res_[key] = relu_part(p_.layers()[li], pe, lanes, p_.resource_model());
    }
    std::uint64_t knn_cyc(int x) {
        auto it = knn_cyc_.find(x);
        if (it != knn_cyc_.end()) return it->second;
        return knn_cyc_[x] = p_.grouper_cycles(x);
    }
    std::uint64_t layer_cyc(std::size_t li, const LayerFold& c) {
        return std::max(mvau_cyc(li, c.pe, c.simd), relu_cyc(li, relu_lanes(c)));
    }

    // Every configuration of a layer whose stages are within `level`, by weighted local cost
    // (at most `keep`, cheapest first); when none is, the fastest one (reachable = false).
    std::vector<Choice> choices(std::size_t li, std::uint64_t level, const Weights& w, std::size_t keep);
    Choice best_choice(const std::string& layer, std::uint64_t level, const Weights& w) {
        return choices(index_.at(layer), level, w, 1).front();
    }
    // The fewest kNN PEs giving every grouper at most `level` cycles (the most if none does).
    int knn_for(std::uint64_t level);
    // The fewest ReLU lanes keeping the ReLU (and its max-pool) within `level`; 0 if the
    // layer has no ReLU.
    int narrowest_relu(std::size_t li, std::uint64_t level) {
        const auto& l = p_.layers()[li];
        if (!l.relu) return 0;
        for (int v : l.relu_options)
            if (relu_cyc(li, v) <= level) return v;
        return l.out_channels;
    }

    // Raise the weights of the resources a full evaluation finds above the budget, lower
    // those with slack: w_r *= clamp(use_r / budget_r, 0.5, 3)^2, at least 0.05.
    void update(Weights& w, const FoldEval& e) const {
        for (int i = 0; i < 5; ++i) {
            const double b = field(p_.budget().limit, i);
            if (b <= 0) continue;
            const double f = std::clamp(field(e.resources.total, i) / b, 0.5, 3.0);
            w.w[i] = std::max(0.05, w.w[i] * f * f);
        }
    }

    // Moves layers to other configurations within `level` (greedy knapsack on the layers' own
    // resources: the most reduction of the over-budget resources per use of the others) until
    // the full evaluation fits, or nothing helps. `f`/`e` are updated; true when it fits.
    bool repair(std::uint64_t level, Folding& f, FoldEval& e);

    struct Probe {
        Folding folding;
        FoldEval eval;
        bool fits = false, reachable = true;
        FoldEval first;  // the first round's evaluation (unit weights)
    };
    // Every layer at its cheapest configuration for `level`, the kNN PEs the fewest for it;
    // the narrowest-ReLU variant; the repair when over budget.
    Probe probe(std::uint64_t level);
    void consider(const Folding& f, const FoldEval& e);
    std::vector<std::string> owners(const std::string& stage) const;
    void note(const std::string& s) { log_.push_back(s); }
    std::string describe(const FoldEval& e) const {
        return std::to_string(e.cycles_per_frame) + " cycles, " + fmt_k(e.resources.total.lut) + " LUT, " +
               fmt_k(e.resources.total.bram18) + " BRAM18, " + fmt_k(e.resources.total.ff) + " FF, " +
               fmt_k(e.resources.total.lutram) + " LUTRAM, " + fmt_k(e.resources.total.dsp) + " DSP" +
               (e.fits ? " (fits)" : " (over: " + join(e.over) + ")");
    }

    const FoldProblem& p_;
    const FoldOptions& o_;
    std::map<std::string, std::size_t> index_;
    std::vector<std::vector<std::string>> res_options_, ram_options_;
    std::map<std::tuple<std::size_t, int, int>, std::uint64_t> mvau_cyc_;
    std::map<std::pair<std::size_t, int>, std::uint64_t> relu_cyc_;
    std::map<std::tuple<std::size_t, int, int, std::string, std::string>, Resources> mvau_res_;
    std::map<std::tuple<std::size_t, int, int>, Resources> relu_res_;
    std::map<int, std::uint64_t> knn_cyc_;
    std::vector<std::string> log_;
    bool have_best_ = false;
    Folding best_;
    FoldEval best_eval_;
    bool have_closest_ = false;  // the over-budget folding with the smallest worst use of the budget
    Folding closest_;
    FoldEval closest_eval_;
};

std::vector<Choice> Search::choices(std::size_t li, std::uint64_t level, const Weights& w, std::size_t keep) {
    const auto& l = p_.layers()[li];
    const auto& limit = p_.budget().limit;
    std::vector<Choice> out;
    struct Part {
        int relu_simd = 0;
        double cost = 0;
    };
    for (int pe : l.pe_options) {
        // The ReLU part for this PE: lanes within the level, "0" (= PE) first.
        std::vector<Part> rparts;
        if (!l.relu) {
            rparts.push_back(Part{0, 0});
        } else {
            if (relu_cyc(li, pe) <= level) rparts.push_back(Part{0, weighted(relu_res(li, pe, pe), limit, w)});
            for (int v : l.relu_options)
                if (v != pe && relu_cyc(li, v) <= level)
                    rparts.push_back(Part{v, weighted(relu_res(li, pe, v), limit, w)});
            std::stable_sort(rparts.begin(), rparts.end(), [](const Part& a, const Part& b) { return a.cost < b.cost; });
            if (rparts.size() > keep) rparts.resize(keep);
        }
        if (rparts.empty()) continue;
        for (int simd : l.simd_options) {
            if (mvau_cyc(li, pe, simd) > level) continue;
            for (const auto& res : res_options_[li])
                for (const auto& ram : ram_options_[li]) {
                    LayerFold c{pe, simd, 0, res, ram};
                    const double mc = weighted(mvau_res(li, c), limit, w);
                    for (const auto& r : rparts) {
                        c.relu_simd = r.relu_simd;
                        out.push_back(Choice{c, true, mc + r.cost});
                    }
                }
        }
    }
    if (out.empty()) {
        // Nothing reaches the level: the fastest MVAU (full parallelism), the cheapest
        // memories and multipliers, the fewest ReLU lanes within the level (else all).
        Choice best;
        best.reachable = false;
        best.cost = std::numeric_limits<double>::infinity();
        for (const auto& res : res_options_[li])
            for (const auto& ram : ram_options_[li]) {
                LayerFold c{l.out_channels, l.in_channels, 0, res, ram};
                const double cost = weighted(mvau_res(li, c), limit, w);
                if (cost < best.cost) best = Choice{c, false, cost};
            }
        for (int v : l.relu_options)
            if (relu_cyc(li, v) <= level || v == l.out_channels) {
                best.fold.relu_simd = v == best.fold.pe ? 0 : v;
                break;
            }
        return {best};
    }
    std::stable_sort(out.begin(), out.end(), [](const Choice& a, const Choice& b) { return a.cost < b.cost; });
    if (out.size() > keep) out.resize(keep);
    return out;
}

int Search::knn_for(std::uint64_t level) {
    if (p_.groupers().empty()) return 1;
    int lo = 1, hi = p_.max_knn_pes();
    if (knn_cyc(hi) > level) return hi;
    while (lo < hi) {
        const int mid = lo + (hi - lo) / 2;
        if (knn_cyc(mid) <= level) hi = mid;
        else lo = mid + 1;
    }
    return lo;
}

void Search::consider(const Folding& f, const FoldEval& e) {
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

Search::Probe Search::probe(std::uint64_t level) {
    Probe pr;
    Folding f;
    bool reachable = true;
    for (std::size_t i = 0; i < p_.layers().size(); ++i) {
        const Choice c = choices(i, level, Weights{}, 1).front();
        reachable = reachable && c.reachable;
        f.layers[p_.layers()[i].name] = c.fold;
    }
    f.knn_pes = knn_for(level);
    if (knn_cyc(f.knn_pes) > level) reachable = false;
    FoldEval e = p_.evaluate(f);
    consider(f, e);
    {
        // The same with the narrowest ReLU lanes within the level: narrow streams make the
        // FIFOs after them deep and narrow (BRAM past the SRL depth) instead of wide SRLs —
        // a trade the layers' own figures cannot see.
        Folding g = f;
        for (std::size_t i = 0; i < p_.layers().size(); ++i) {
            auto& c = g.layers[p_.layers()[i].name];
            const int v = narrowest_relu(i, level);
            if (v > 0) c.relu_simd = v == c.pe ? 0 : v;
        }
        if (g.key() != f.key()) {
            const FoldEval ge = p_.evaluate(g);
            consider(g, ge);
            if (ge.valid && ((ge.fits && !e.fits) || (ge.fits == e.fits && ge.cost < e.cost))) {
                f = g;
                e = ge;
            }
        }
    }
    pr.first = e;
    pr.reachable = reachable;
    std::string line = "  level " + std::to_string(level) + ": " + describe(e);
    if (e.valid && !e.fits) {
        repair(level, f, e);
        line += "; repaired: " + describe(e);
    }
    note(line);
    pr.folding = f;
    pr.eval = e;
    pr.fits = e.valid && e.fits;
    return pr;
}

bool Search::repair(std::uint64_t level, Folding& f, FoldEval& e) {
    struct Cand {
        LayerFold fold;
        Resources res;
    };
    const auto& limit = p_.budget().limit;
    const std::size_t n = p_.layers().size();
    std::vector<std::vector<Cand>> cands(n);
    std::vector<std::size_t> cur(n, 0);
    for (std::size_t li = 0; li < n; ++li) {
        const auto& l = p_.layers()[li];
        for (int pe : l.pe_options) {
            // The ReLU lanes: the cheapest within the level for this PE (they cost little).
            int lanes = -1;
            double best = std::numeric_limits<double>::infinity();
            if (!l.relu) {
                lanes = 0;
            } else {
                if (relu_cyc(li, pe) <= level) {
                    lanes = 0;
                    best = weighted(relu_res(li, pe, pe), limit, Weights{});
                }
                for (int v : l.relu_options)
                    if (v != pe && relu_cyc(li, v) <= level) {
                        const double c = weighted(relu_res(li, pe, v), limit, Weights{});
                        if (c < best) {
                            best = c;
                            lanes = v;
                        }
                    }
            }
            if (lanes < 0) continue;
            const Resources rr = l.relu ? relu_res(li, pe, lanes ? lanes : pe) : Resources{};
            for (int simd : l.simd_options) {
                if (mvau_cyc(li, pe, simd) > level) continue;
                for (const auto& res : res_options_[li])
                    for (const auto& ram : ram_options_[li]) {
                        LayerFold c{pe, simd, lanes, res, ram};
                        cands[li].push_back(Cand{c, mvau_res(li, c) + rr});
                    }
            }
        }
        const LayerFold& now = f.layers.at(l.name);
        auto it = std::find_if(cands[li].begin(), cands[li].end(), [&](const Cand& c) { return c.fold == now; });
        if (it == cands[li].end()) {
            cands[li].push_back(Cand{now, p_.layer_resources(l, now)});
            cur[li] = cands[li].size() - 1;
        } else {
            cur[li] = (std::size_t)(it - cands[li].begin());
        }
    }
    Resources A = e.resources.total;
    for (int it = 0; it < 400; ++it) {
        bool over[5], any = false;
        for (int r = 0; r < 5; ++r) {
            over[r] = field(A, r) > field(limit, r) + 1e-9;
            any = any || over[r];
        }
        if (!any) {
            e = p_.evaluate(f);
            consider(f, e);
            if (e.fits) return true;
            A = e.resources.total;
            for (int r = 0; r < 5; ++r) {
                over[r] = field(A, r) > field(limit, r) + 1e-9;
                any = any || over[r];
            }
            if (!any) return false;
        }
        double best_score = 0;
        std::size_t bl = n, bk = 0;
        for (std::size_t li = 0; li < n; ++li) {
            const Resources& base = cands[li][cur[li]].res;
            for (std::size_t k = 0; k < cands[li].size(); ++k) {
                if (k == cur[li]) continue;
                const Resources& x = cands[li][k].res;
                double benefit = 0, penalty = 0;
                for (int r = 0; r < 5; ++r) {
                    const double lim = field(limit, r);
                    if (lim <= 0) continue;
                    const double d = field(x, r) - field(base, r);
                    if (over[r] && d < 0) benefit += std::min(-d, field(A, r) - lim) / lim;
                    if (d > 0) penalty += d / lim * (over[r] || field(A, r) + d > lim ? 25.0 : 1.0);
                }
                if (benefit <= 0) continue;
                const double score = benefit / (penalty + 1e-6);
                if (score > best_score) {
                    best_score = score;
                    bl = li;
                    bk = k;
                }
            }
        }
        if (bl == n) break;
        const Resources d = cands[bl][bk].res + (-1.0) * cands[bl][cur[bl]].res;
        A += d;
        cur[bl] = bk;
        f.layers[p_.layers()[bl].name] = cands[bl][bk].fold;
        if (it % 8 == 7) {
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

// The knobs that decide a stage's cycles: MVAU layer names and/or "knn".
std::vector<std::string> Search::owners(const std::string& stage) const {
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

FoldResult Search::run() {
    FoldResult r;
    r.target_sps = o_.target_sps;
    const double clock_hz = p_.clock_mhz() * 1e6;
    const std::uint64_t T = (std::uint64_t)std::floor(clock_hz / o_.target_sps);
    r.target_cycles = T;
    const std::string budget_text =
        std::to_string((int)std::lround(p_.budget().max_util * 100)) + "% of " + p_.device().name;
    note("target " + fmt_sps(o_.target_sps) + " samples/s = at most " + std::to_string(T) + " cycles a frame at " +
         fmt_sps(p_.clock_mhz()) + " MHz; budget " + budget_text);

    // 1. The target level.
    const Probe pt = probe(T);
    Folding state;
    FoldEval se;
    bool met = pt.fits && pt.eval.cycles_per_frame <= T;
    if (met) {
        state = pt.folding;
        se = pt.eval;
    } else {
        if (!pt.reachable)
            note("level " + std::to_string(T) + " is out of reach of any parallelism (" + pt.first.bottleneck + " at " +
                 std::to_string(pt.first.cycles_per_frame) + " cycles at its fastest)");
        // 2. A level that fits: up from T by factors of 1.25 (the cost is not monotone in the
        // level at the slow end: a slow consumer makes the estimate's FIFOs hold whole frames),
        // then a bisection between the last level over budget and the first that fits. The
        // minimal folding and the input config are candidates too.
        const Folding minimal = p_.minimal_folding();
        const FoldEval me = p_.evaluate(minimal);
        if (!me.valid) throw InputError("fold: the minimal folding does not build: " + me.error);
        consider(minimal, me);
        const Folding given = p_.base_folding();
        consider(given, p_.evaluate(given));
        const std::uint64_t slowest = std::max<std::uint64_t>(T + 1, me.cycles_per_frame);
        std::uint64_t lo = T, hi = 0;
        for (std::uint64_t C = T; C < slowest;) {
            C = std::min(slowest, std::max(C + 1, (std::uint64_t)((double)C * 1.25)));
            const Probe q = probe(C);
            if (q.fits) {
                hi = C;
                break;
            }
            lo = C;
        }
        if (hi == 0 && !have_best_) {
            r.folding = have_closest_ ? closest_ : pt.folding;
            r.eval = have_closest_ ? closest_eval_ : pt.eval;
            r.nothing_fits = true;
            r.binding = r.eval.worst_resource;
            r.binding_detail = "no folding found that fits: every level from " + std::to_string(T) + " to " +
                               std::to_string(slowest) + " cycles exceeds the budget (" + budget_text +
                               "); the closest folding found uses " +
                               std::to_string((int)std::lround(r.eval.worst_util * 100)) + "% of the budget in " +
                               r.eval.worst_resource + " (" + describe(r.eval) + ")";
            note(r.binding_detail);
            r.log = log_;
            r.evaluations = p_.evaluations();
            return r;
        }
        if (hi == 0) hi = std::max(lo + 1, best_eval_.cycles_per_frame);
        for (int it = 0; it < 40 && hi > lo + 1 && (double)hi > (double)lo * 1.0005; ++it) {
            const std::uint64_t mid = (std::uint64_t)std::sqrt((double)lo * (double)hi);
            const std::uint64_t m = std::min(hi - 1, std::max(lo + 1, mid));
            if (probe(m).fits) hi = m;
            else lo = m;
        }
        state = best_;
        se = best_eval_;
        note("bisection: the fastest fitting level is about " + std::to_string(hi) + " cycles; best so far " +
             describe(se));

        // 3. Bottleneck steps: the stage(s) at the frame's cycles, each to its cheapest
        // configuration below them, while the design fits.
        for (int step = 0; step < o_.max_steps; ++step) {
            const std::uint64_t C0 = se.cycles_per_frame;
            if (C0 <= T) {
                met = true;
                break;
            }
            std::vector<std::string> own, slow;
            for (const auto& [name, c] : se.stage_cycles)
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
            if (se.bottleneck == "source") {
                r.binding = "parallelism";
                r.binding_detail = "the input source (one point word a cycle) takes " + std::to_string(C0) + " cycles";
            }
            if (!r.binding.empty()) break;
            const std::uint64_t level = C0 - 1;
            bool accepted = false, stuck = false;
            Folding f = state;
            for (const auto& x : own) {
                if (x == "knn") {
                    f.knn_pes = knn_for(level);
                    if (knn_cyc(f.knn_pes) > level) {
                        stuck = true;
                        r.binding = "parallelism";
                        r.binding_detail = "the groupers are at their fastest (" + std::to_string(f.knn_pes) +
                                           " kNN PEs, " + std::to_string(knn_cyc(f.knn_pes)) + " cycles a frame)";
                    }
                } else {
                    const Choice c = best_choice(x, level, Weights{});
                    if (!c.reachable) {
                        stuck = true;
                        r.binding = "parallelism";
                        r.binding_detail = "layer " + x + " is at its fastest (PE = C_out, SIMD = C_in)";
                    }
                    f.layers[x] = c.fold;
                }
            }
            FoldEval first;
            if (!stuck) {
                FoldEval e = p_.evaluate(f);
                first = e;
                if (e.valid && !e.fits) repair(level, f, e);
                if (e.valid && e.fits && e.cycles_per_frame < C0) {
                    state = f;
                    se = e;
                    consider(f, e);
                    accepted = true;
                    note("step: " + join(own, 4) + " below " + std::to_string(C0) + " cycles -> " + describe(se));
                }
            }
            if (accepted) continue;
            if (r.binding.empty()) {
                if (first.valid && !first.over.empty()) {
                    // The most over-used resource of the cheapest step.
                    int worst = 0;
                    double wu = -1;
                    for (int i = 0; i < 5; ++i) {
                        const double b = field(p_.budget().limit, i);
                        const double u = b > 0 ? field(first.resources.total, i) / b : 0;
                        if (u > wu) {
                            wu = u;
                            worst = i;
                        }
                    }
                    r.binding = kResourceNames[worst];
                    r.binding_detail = "speeding up " + join(slow, 4) + " below " + std::to_string(C0) +
                                       " cycles needs " + fmt_k(field(first.resources.total, worst)) + " " +
                                       r.binding + ", over the budget of " +
                                       fmt_k(field(p_.budget().limit, worst)) + " (" + budget_text + ")";
                } else {
                    r.binding = "parallelism";
                    r.binding_detail = "no configuration speeds up " + join(slow, 4);
                }
            }
            note("stop: " + r.binding_detail);
            break;
        }
    }

    // 4. Clean-up: cheaper configurations within the final level.
    const std::uint64_t L = met ? T : se.cycles_per_frame;
    for (int pass = 0; pass < 4; ++pass) {
        bool improved = false;
        for (std::size_t li = 0; li < p_.layers().size(); ++li) {
            const auto& l = p_.layers()[li];
            std::vector<Folding> cands;
            const LayerFold cur = state.layers.at(l.name);
            auto with = [&](const std::string& layer, const LayerFold& c) {
                Folding f = state;
                f.layers[layer] = c;
                cands.push_back(std::move(f));
            };
            Weights w;
            for (const auto& c : choices(li, L, w, 4)) with(l.name, c.fold);
            update(w, se);
            for (const auto& c : choices(li, L, w, 2)) with(l.name, c.fold);
            // Other PE/SIMD splits (each PE with its cheapest SIMD) and the narrowest ReLU lanes.
            for (int pe : l.pe_options) {
                LayerFold best = cur;
                double bc = std::numeric_limits<double>::infinity();
                for (int simd : l.simd_options)
                    for (const auto& ram : ram_options_[li]) {
                        LayerFold c = cur;
                        c.pe = pe;
                        c.simd = simd;
                        c.ram_style = ram;
                        if (layer_cyc(li, c) > L) continue;
                        const double cost = weighted(p_.layer_resources(l, c), p_.budget().limit, Weights{});
                        if (cost < bc) {
                            bc = cost;
                            best = c;
                        }
                    }
                if (bc < std::numeric_limits<double>::infinity()) with(l.name, best);
            }
            if (l.relu) {
                LayerFold c = cur;
                const int v = narrowest_relu(li, L);
                c.relu_simd = v == c.pe ? 0 : v;
                with(l.name, c);
                c.relu_simd = 0;
                with(l.name, c);
            }
            // Lanes matching the layer feeding this one: no width converter between them.
            if (!l.input_layer.empty()) {
                const LayerFold& ic = state.layers.at(l.input_layer);
                const int ilanes = relu_lanes(ic);
                if (ilanes != cur.simd && l.in_channels % ilanes == 0) {
                    LayerFold c = cur;
                    c.simd = ilanes;
                    with(l.name, c);
                }
                const std::size_t ii = index_.at(l.input_layer);
                if (ilanes != cur.simd && p_.layers()[ii].out_channels % cur.simd == 0) {
                    LayerFold c = ic;
                    c.relu_simd = cur.simd == c.pe ? 0 : cur.simd;
                    if (relu_cyc(ii, relu_lanes(c)) <= L) with(l.input_layer, c);
                }
            }
            Folding bestf = state;
            FoldEval beste = se;
            for (const auto& f : cands) {
                bool within = true;
                for (const auto& [n, c] : f.layers)
                    if (c != state.layers.at(n) && layer_cyc(index_.at(n), c) > L) within = false;
                if (!within || f.key() == state.key()) continue;
                const FoldEval e = p_.evaluate(f);
                if (e.valid && e.fits && e.cycles_per_frame <= L && e.cost < beste.cost - 1e-9) {
                    bestf = f;
                    beste = e;
                }
            }
            if (bestf.key() != state.key()) {
                state = bestf;
                se = beste;
                improved = true;
            }
        }
        for (int cand : {knn_for(L), state.knn_pes - 1}) {
            if (cand < 1 || cand == state.knn_pes) continue;
            Folding f = state;
            f.knn_pes = cand;
            const FoldEval e = p_.evaluate(f);
            if (e.valid && e.fits && e.cycles_per_frame <= L && e.cost < se.cost - 1e-9) {
                state = f;
                se = e;
                improved = true;
            }
        }
        if (!improved) break;
        note("clean-up pass " + std::to_string(pass + 1) + ": " + describe(se));
    }

    // Normalise: an explicit ReLU lane count equal to the PE is the default.
    for (auto& [n, c] : state.layers)
        if (c.relu_simd == c.pe) c.relu_simd = 0;
    se = p_.evaluate(state);
    r.folding = state;
    r.eval = se;
    r.target_met = se.cycles_per_frame <= T && se.fits;
    if (r.target_met) {
        r.binding.clear();
        r.binding_detail.clear();
    }
    note(std::string(r.target_met ? "target met: " : "target not met: ") + fmt_sps(se.samples_per_second) +
         " samples/s, " + describe(se) + ", bottleneck " + se.bottleneck);
    r.log = log_;
    r.evaluations = p_.evaluations();
    return r;
}

}  // namespace

FoldResult fold(const FoldProblem& p, const FoldOptions& o) {
    if (!(o.target_sps > 0) || !std::isfinite(o.target_sps))
        throw InputError(describe_bad_value("--target-sps", std::to_string(o.target_sps), "a positive number"));
    Search s(p, o);
    return s.run();
}

// ---- the folded config ---------------------------------------------------------------------

std::string folded_config_yaml(const FoldProblem& p, const FoldResult& r, const std::string& base_path,
                               const std::string& model_path) {
    std::ostringstream y;
    const auto& e = r.eval;
    y << "# Folded by `hls4pc-sim fold --target-sps " << fmt_sps(r.target_sps) << "` for " << p.device().name
      << " at " << (int)std::lround(p.budget().max_util * 100) << "% utilisation (docs/fold.md).\n";
    y << "# " << (r.target_met ? "Target met" : "Target NOT met") << ": " << fmt_sps(e.samples_per_second)
      << " samples/s, " << e.cycles_per_frame << " cycles a frame (bottleneck " << e.bottleneck << ").\n";
    if (!r.target_met && !r.binding.empty()) y << "# Binding: " << r.binding << " — " << r.binding_detail << "\n";
    const auto& t = e.resources.total;
    y << "# Estimated: " << fmt_k(t.lut) << " LUT, " << fmt_k(t.ff) << " FF, " << t.bram18 << " BRAM18, "
      << fmt_k(t.lutram) << " LUTRAM, " << t.dsp << " DSP (resource model " << p.resource_model().name << ").\n";
    y << "base: \"" << base_path << "\"\n";
    if (!model_path.empty()) y << "model: \"" << model_path << "\"\n";
    y << "name: " << p.base().name << "-fold\n";
    y << "device: " << p.device().part << "\n";
    y << "knn: {pes: " << r.folding.knn_pes << "}\n";
    y << "layers:\n";
    for (const auto& l : p.layers()) {
        const LayerFold& c = r.folding.layers.at(l.name);
        std::string pad(std::max<int>(1, 16 - (int)l.name.size()), ' ');
        y << "  " << l.name << ":" << pad << "{pe: " << c.pe << ", simd: " << c.simd << ", relu_simd: " << c.relu_simd
          << ", res_type: " << c.res_type << ", ram_style: " << c.ram_style << "}";
        y << "  # " << p.mvau_cycles(l, c) << " cycles";
        if (l.relu) y << ", relu/pool " << p.relu_cycles(l, c);
        y << "\n";
    }
    return y.str();
}

}  // namespace hls4pc::dse
