// The configurations fold considers for each layer: PE, SIMD and ReLU lanes among the
// divisors of the channels, res_type and ram_style as FoldOptions allow, ranked by their own
// resources; the kNN PEs. Each layer's cycles and resources are cached: the search asks for
// the same ones many times (fold_candidates.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "dse/fold_options.hpp"
#include "dse/fold_problem.hpp"

namespace hls4pc::dse {

class FoldCandidates {
public:
    FoldCandidates(const FoldProblem& p, const FoldOptions& o);

    struct Choice {
        LayerFold fold;
        bool reachable = true;  // every stage of the layer within the level
        double cost = 0;        // the layer's own resources, weighted (FoldBudget::cost)
    };

    // Layers by their index in FoldProblem::layers().
    std::size_t index(const std::string& layer) const { return index_.at(layer); }
    const std::vector<std::string>& res_types(std::size_t li) const { return res_options_[li]; }
    const std::vector<std::string>& ram_styles(std::size_t li) const { return ram_options_[li]; }

    // Every configuration of a layer whose stages are within `level`, by weighted local cost
    // (at most `keep`, cheapest first); when none is, the fastest one (reachable = false).
    std::vector<Choice> within(std::size_t li, std::uint64_t level, const CostWeights& w, std::size_t keep);
    Choice cheapest(const std::string& layer, std::uint64_t level, const CostWeights& w) {
        return within(index(layer), level, w, 1).front();
    }
    // The fewest kNN PEs giving every grouper at most `level` cycles (the most if none does).
    int knn_pes_for(std::uint64_t level);
    // The fewest ReLU lanes keeping the ReLU (and its max-pool) within `level`; 0 if the
    // layer has no ReLU.
    int narrowest_relu(std::size_t li, std::uint64_t level);

    // A layer's figures (FoldProblem's, cached).
    std::uint64_t mvau_cycles(std::size_t li, int pe, int simd);
    std::uint64_t relu_cycles(std::size_t li, int lanes);
    std::uint64_t layer_cycles(std::size_t li, const LayerFold& c) {
        return std::max(mvau_cycles(li, c.pe, c.simd), relu_cycles(li, c.relu_lanes()));
    }
    std::uint64_t knn_cycles(int pes);
    const resources::Resources& mvau_resources(std::size_t li, const LayerFold& c);
    const resources::Resources& relu_resources(std::size_t li, int pe, int lanes);

private:
    // The ReLU lanes within `level` for a PE, "0" (= PE) first, cheapest first, at most `keep`.
    struct ReluPart {
        int relu_simd = 0;
        double cost = 0;
    };
    std::vector<ReluPart> relu_parts(std::size_t li, int pe, std::uint64_t level, const CostWeights& w,
                                     std::size_t keep);
    Choice fastest(std::size_t li, std::uint64_t level, const CostWeights& w);

    const FoldProblem& p_;
    std::map<std::string, std::size_t> index_;
    std::vector<std::vector<std::string>> res_options_, ram_options_;
    std::map<std::tuple<std::size_t, int, int>, std::uint64_t> mvau_cycles_;
    std::map<std::pair<std::size_t, int>, std::uint64_t> relu_cycles_;
    std::map<std::tuple<std::size_t, int, int, std::string, std::string>, resources::Resources> mvau_resources_;
    std::map<std::tuple<std::size_t, int, int>, resources::Resources> relu_resources_;
    std::map<int, std::uint64_t> knn_cycles_;
};

}  // namespace hls4pc::dse
