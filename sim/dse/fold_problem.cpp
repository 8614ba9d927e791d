// fold's problem: the layers a folding decides, the budget, the full estimate of a folding
// and each layer's own figures (fold_problem.hpp).
#include "dse/fold_problem.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "check/library_compat.hpp"
#include "graph/builder.hpp"
#include "resources/resource_model_of.hpp"
#include "timing/estimate.hpp"
#include "timing/latency_model.hpp"
#include "util/error.hpp"

namespace hls4pc::dse {

using resources::Resources;

namespace {

// Use above a limit by less than this is rounding, not over budget.
constexpr double kBudgetSlack = 1e-9;
// The cost of any use of a resource the budget has none of: far above any real design's.
constexpr double kNoBudgetCost = 1e9;

std::vector<int> divisors(int n) {
    std::vector<int> d;
    for (int i = 1; i <= n; ++i)
        if (n % i == 0) d.push_back(i);
    return d;
}

}  // namespace

std::string Folding::key() const {
    std::string k = "knn=" + std::to_string(knn_pes);
    for (const auto& [n, l] : layers)
        k += ";" + n + ":" + std::to_string(l.pe) + "," + std::to_string(l.simd) + "," + std::to_string(l.relu_simd) +
             "," + l.res_type + "," + l.ram_style;
    return k;
}

bool FoldBudget::exceeds(const Resources& use, std::size_t i) const { return use[i] > limit[i] + kBudgetSlack; }

double FoldBudget::cost(const Resources& use, const CostWeights& w) const {
    double c = 0;
    for (std::size_t i = 0; i < Resources::kCount; ++i) {
        const double x = use[i], b = limit[i];
        if (x <= 0) continue;
        c += w.w[i] * (b > 0 ? x / b : kNoBudgetCost);
    }
    return c;
}

FoldProblem::FoldProblem(graph::ModelSpec model, graph::HwSpec base, resources::ResourceModel resource_model,
                         resources::Device device, double max_util, std::shared_ptr<const io::WeightsFile> weights)
    : model_(std::move(model)),
      base_(std::move(base)),
      rm_(std::move(resource_model)),
      device_(std::move(device)),
      weights_(std::move(weights)) {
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
    b.weights_file = weights_.get();
    const graph::Graph g = graph::build_graph(model_, hw_for(minimal_folding()), b);
    check::enforce_strict_library(g, base_.file);
    find_layer_stages(g);
    find_input_layers(g);
}

// Each layer's MVAU, its ReLU and the max-pool that ReLU feeds; the groupers.
void FoldProblem::find_layer_stages(const graph::Graph& g) {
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
        } else if (kind == "requant") {
            if (Layer* l = find_layer(s.layer)) l->requant = s;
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
}

// Up the stream from each MVAU to the ReLU whose lanes reach it (through DWCs, pools, splits,
// adds): the layer whose lanes this one's SIMD can match.
void FoldProblem::find_input_layers(const graph::Graph& g) {
    for (auto& l : layers_) {
        if (l.in_channels == 0) throw std::logic_error("fold: layer '" + l.name + "' has no MVAU stage in the graph");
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
        b.weights_file = weights_.get();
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
    const Resources& total = e.resources.total;
    e.fits = true;
    e.cost = budget_.cost(total);
    e.worst_util = 0;
    for (std::size_t i = 0; i < Resources::kCount; ++i) {
        const double x = total[i], b = budget_.limit[i];
        const double u = b > 0 ? x / b : (x > 0 ? std::numeric_limits<double>::infinity() : 0.0);
        if (budget_.exceeds(total, i)) {
            e.fits = false;
            e.over.push_back(Resources::kNames[i]);
        }
        if (u > e.worst_util) {
            e.worst_util = u;
            e.worst_resource = Resources::kNames[i];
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
    std::uint64_t cyc = timing::latency_model("mvau").schedule(n).busy_cycles();
    if (l.requant) {  // its lanes are the PE: never slower than the MVAU, counted all the same
        graph::StageNode r = *l.requant;
        std::get<kernels::RequantConfig>(r.config).simd = c.pe;
        cyc = std::max(cyc, timing::latency_model("requant").schedule(r).busy_cycles());
    }
    return cyc;
}

std::uint64_t FoldProblem::relu_cycles(const Layer& l, const LayerFold& c) const {
    if (!l.relu) return 0;
    const int lanes = c.relu_lanes();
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

Resources FoldProblem::mvau_resources(const Layer& l, const LayerFold& c) const {
    graph::StageNode n = l.mvau;
    auto& cfg = std::get<kernels::MvauConfig>(n.config);
    cfg.pe = c.pe;
    cfg.simd = c.simd;
    n.res_type = c.res_type;
    n.ram_style = c.ram_style;
    Resources r = resources::resource_model_of("mvau").estimate(n, rm_);
    if (l.requant) {
        graph::StageNode q = *l.requant;
        std::get<kernels::RequantConfig>(q.config).simd = c.pe;
        r += resources::resource_model_of("requant").estimate(q, rm_);
    }
    return r;
}

Resources FoldProblem::relu_resources(const Layer& l, int pe, int lanes) const {
    Resources r;
    if (!l.relu) return r;
    graph::StageNode n = *l.relu;
    std::get<kernels::ReluConfig>(n.config).simd = lanes;
    r += resources::resource_model_of("relu").estimate(n, rm_);
    if (l.pool) {
        graph::StageNode p = *l.pool;
        std::get<kernels::MaxPoolConfig>(p.config).simd = lanes;
        r += resources::resource_model_of("maxpool").estimate(p, rm_);
    }
    if (lanes != pe) {
        graph::StageNode d = *l.relu;
        kernels::DwcConfig dc;
        dc.channels = l.out_channels;
        dc.in_lanes = pe;
        dc.out_lanes = lanes;
        dc.format = std::get<kernels::ReluConfig>(l.relu->config).input;
        d.config = dc;
        r += resources::resource_model_of("dwc").estimate(d, rm_);
    }
    return r;
}

Resources FoldProblem::layer_resources(const Layer& l, const LayerFold& c) const {
    return mvau_resources(l, c) + relu_resources(l, c.pe, c.relu_lanes());
}

Resources FoldProblem::knn_resources(int pes) const {
    Resources r;
    for (auto n : groupers_) {
        std::get<kernels::GrouperConfig>(n.config).PEs = pes;
        r += resources::resource_model_of("grouper").estimate(n, rm_);
    }
    return r;
}

}  // namespace hls4pc::dse
