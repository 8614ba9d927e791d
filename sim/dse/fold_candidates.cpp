// The configurations fold tries per layer, and their cached figures (fold_candidates.hpp).
#include "dse/fold_candidates.hpp"

#include <algorithm>
#include <limits>

namespace hls4pc::dse {

using resources::Resources;

FoldCandidates::FoldCandidates(const FoldProblem& p, const FoldOptions& o) : p_(p) {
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

std::uint64_t FoldCandidates::mvau_cycles(std::size_t li, int pe, int simd) {
    const auto key = std::make_tuple(li, pe, simd);
    auto it = mvau_cycles_.find(key);
    if (it != mvau_cycles_.end()) return it->second;
    LayerFold c;
    c.pe = pe;
    c.simd = simd;
    return mvau_cycles_[key] = p_.mvau_cycles(p_.layers()[li], c);
}

std::uint64_t FoldCandidates::relu_cycles(std::size_t li, int lanes) {
    const auto key = std::make_pair(li, lanes);
    auto it = relu_cycles_.find(key);
    if (it != relu_cycles_.end()) return it->second;
    LayerFold c;
    c.pe = lanes;
    return relu_cycles_[key] = p_.relu_cycles(p_.layers()[li], c);
}

std::uint64_t FoldCandidates::knn_cycles(int pes) {
    auto it = knn_cycles_.find(pes);
    if (it != knn_cycles_.end()) return it->second;
    return knn_cycles_[pes] = p_.grouper_cycles(pes);
}

const Resources& FoldCandidates::mvau_resources(std::size_t li, const LayerFold& c) {
    const auto key = std::make_tuple(li, c.pe, c.simd, c.res_type, c.ram_style);
    auto it = mvau_resources_.find(key);
    if (it != mvau_resources_.end()) return it->second;
    return mvau_resources_[key] = p_.mvau_resources(p_.layers()[li], c);
}

const Resources& FoldCandidates::relu_resources(std::size_t li, int pe, int lanes) {
    const auto key = std::make_tuple(li, pe, lanes);
    auto it = relu_resources_.find(key);
    if (it != relu_resources_.end()) return it->second;
    return relu_resources_[key] = p_.relu_resources(p_.layers()[li], pe, lanes);
}

std::vector<FoldCandidates::ReluPart> FoldCandidates::relu_parts(std::size_t li, int pe, std::uint64_t level,
                                                                 const CostWeights& w, std::size_t keep) {
    const auto& l = p_.layers()[li];
    const FoldBudget& budget = p_.budget();
    if (!l.relu) return {ReluPart{0, 0}};
    std::vector<ReluPart> parts;
    if (relu_cycles(li, pe) <= level) parts.push_back(ReluPart{0, budget.cost(relu_resources(li, pe, pe), w)});
    for (int v : l.relu_options)
        if (v != pe && relu_cycles(li, v) <= level)
            parts.push_back(ReluPart{v, budget.cost(relu_resources(li, pe, v), w)});
    std::stable_sort(parts.begin(), parts.end(), [](const ReluPart& a, const ReluPart& b) { return a.cost < b.cost; });
    if (parts.size() > keep) parts.resize(keep);
    return parts;
}

std::vector<FoldCandidates::Choice> FoldCandidates::within(std::size_t li, std::uint64_t level, const CostWeights& w,
                                                           std::size_t keep) {
    const auto& l = p_.layers()[li];
    std::vector<Choice> out;
    for (int pe : l.pe_options) {
        const std::vector<ReluPart> rparts = relu_parts(li, pe, level, w, keep);
        if (rparts.empty()) continue;
        for (int simd : l.simd_options) {
            if (mvau_cycles(li, pe, simd) > level) continue;
            for (const auto& res : res_options_[li])
                for (const auto& ram : ram_options_[li]) {
                    LayerFold c{pe, simd, 0, res, ram};
                    const double mc = p_.budget().cost(mvau_resources(li, c), w);
                    for (const auto& r : rparts) {
                        c.relu_simd = r.relu_simd;
                        out.push_back(Choice{c, true, mc + r.cost});
                    }
                }
        }
    }
    if (out.empty()) return {fastest(li, level, w)};
    std::stable_sort(out.begin(), out.end(), [](const Choice& a, const Choice& b) { return a.cost < b.cost; });
    if (out.size() > keep) out.resize(keep);
    return out;
}

// Nothing reaches the level: the fastest MVAU (full parallelism), the cheapest memories and
// multipliers, the fewest ReLU lanes within the level (else all).
FoldCandidates::Choice FoldCandidates::fastest(std::size_t li, std::uint64_t level, const CostWeights& w) {
    const auto& l = p_.layers()[li];
    Choice best;
    best.reachable = false;
    best.cost = std::numeric_limits<double>::infinity();
    for (const auto& res : res_options_[li])
        for (const auto& ram : ram_options_[li]) {
            LayerFold c{l.out_channels, l.in_channels, 0, res, ram};
            const double cost = p_.budget().cost(mvau_resources(li, c), w);
            if (cost < best.cost) best = Choice{c, false, cost};
        }
    for (int v : l.relu_options)
        if (relu_cycles(li, v) <= level || v == l.out_channels) {
            best.fold.relu_simd = v == best.fold.pe ? 0 : v;
            break;
        }
    return best;
}

int FoldCandidates::knn_pes_for(std::uint64_t level) {
    if (p_.groupers().empty()) return 1;
    int lo = 1, hi = p_.max_knn_pes();
    if (knn_cycles(hi) > level) return hi;
    while (lo < hi) {
        const int mid = lo + (hi - lo) / 2;
        if (knn_cycles(mid) <= level) hi = mid;
        else lo = mid + 1;
    }
    return lo;
}

int FoldCandidates::narrowest_relu(std::size_t li, std::uint64_t level) {
    const auto& l = p_.layers()[li];
    if (!l.relu) return 0;
    for (int v : l.relu_options)
        if (relu_cycles(li, v) <= level) return v;
    return l.out_channels;
}

}  // namespace hls4pc::dse
