// What `fold` folds and what constrains it: the MVAU layers and the stages each one's
// folding decides, the budget, and the full estimate of a folding (fold_problem.cpp). The
// search is in fold_search.*, the configurations it tries per layer in fold_candidates.*.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "graph/hw_spec.hpp"
#include "graph/model_spec.hpp"
#include "io/weights_file.hpp"
#include "resources/resource_estimate.hpp"
#include "resources/resources.hpp"

namespace hls4pc::dse {

// What fold chooses for one MVAU layer (written to the hw config's `layers.<layer>`).
struct LayerFold {
    int pe = 1;
    int simd = 1;
    int relu_simd = 0;               // lanes of the ReLU after the layer; 0 = the layer's PE
    std::string res_type = "lut";    // kept from the input config unless FoldOptions::allow_dsp
    std::string ram_style = "auto";  // chosen unless FoldOptions::choose_ram_style is off
    int relu_lanes() const { return relu_simd > 0 ? relu_simd : pe; }
    bool operator==(const LayerFold& o) const {
        return pe == o.pe && simd == o.simd && relu_simd == o.relu_simd && res_type == o.res_type &&
               ram_style == o.ram_style;
    }
    bool operator!=(const LayerFold& o) const { return !(*this == o); }
};

struct Folding {
    std::map<std::string, LayerFold> layers;  // every MVAU layer of the model
    int knn_pes = 1;                          // one value for every grouper (hw config knn.pes)
    std::string key() const;                  // a canonical text (cache key, logs)
};

// Weights of the resources in a comparison cost, sum_r w_r * use_r / budget_r (the search
// raises those of the scarce ones); unit weights give FoldEval::cost.
struct CostWeights {
    std::array<double, resources::Resources::kCount> w;
    CostWeights() { w.fill(1.0); }
};

// Budget per resource: max_util x the device's capacity.
struct FoldBudget {
    double max_util = 0.8;
    resources::Resources limit;
    // `use` of resource i above its limit (beyond rounding).
    bool exceeds(const resources::Resources& use, std::size_t i) const;
    // sum_r w_r * use_r / limit_r over the resources used; a resource the device lacks costs
    // as much as 1e9 budgets.
    double cost(const resources::Resources& use, const CostWeights& w = {}) const;
};

// A folding built and estimated.
struct FoldEval {
    bool valid = false;
    std::string error;                 // the builder's message when not valid
    std::uint64_t cycles_per_frame = 0;
    double samples_per_second = 0;
    std::string bottleneck;
    std::vector<std::pair<std::string, std::uint64_t>> stage_cycles;  // graph order
    resources::ResourceEstimate resources;
    bool fits = false;                 // every resource within the budget
    std::vector<std::string> over;     // resources above the budget ("lut", "ff", "bram18", "lutram", "dsp")
    double cost = 0;                   // sum over resources of total / budget (the figure fold minimises)
    double worst_util = 0;             // the largest total / budget
    std::string worst_resource;
};

// The model, the base hardware config, the resource model and the device, loaded once;
// evaluates foldings of it.
class FoldProblem {
public:
    // `weights`: a trained model's file, whose formats (not raws) the graphs take — they decide
    // where requant stages go (docs/library-compat.md); null = the hw config's formats.
    FoldProblem(graph::ModelSpec model, graph::HwSpec base, resources::ResourceModel resource_model,
                resources::Device device, double max_util,
                std::shared_ptr<const io::WeightsFile> weights = nullptr);

    // One MVAU layer and the stages its folding decides.
    struct Layer {
        std::string name;
        graph::StageNode mvau;                 // template (the base config's folding)
        std::optional<graph::StageNode> requant;  // its `<layer>.requant` (lanes = PE), when inserted
        std::optional<graph::StageNode> relu;  // the ReLU whose lanes relu_simd sets (none for the last FC)
        std::optional<graph::StageNode> pool;  // the max-pool fed by that ReLU (its lanes are the ReLU's)
        std::vector<int> pe_options, simd_options, relu_options;  // divisors of C_out, C_in, C_out
        int in_channels = 0, out_channels = 0;
        int weight_bits = 0;
        std::string input_layer;  // the layer whose ReLU lanes feed this MVAU ("" = a grouper, the input)
    };

    const std::vector<Layer>& layers() const { return layers_; }
    const Layer& layer(const std::string& name) const;
    const std::vector<graph::StageNode>& groupers() const { return groupers_; }
    int max_knn_pes() const { return max_knn_pes_; }
    const graph::HwSpec& base() const { return base_; }
    const graph::ModelSpec& model() const { return model_; }
    const resources::ResourceModel& resource_model() const { return rm_; }
    const resources::Device& device() const { return device_; }
    const FoldBudget& budget() const { return budget_; }
    double clock_mhz() const { return base_.clock_mhz; }

    Folding base_folding() const;     // what the base config says (knn.pes, layers' PE/SIMD/...)
    Folding minimal_folding() const;  // PE = SIMD = 1, ReLU lanes = PE, one kNN PE; res/ram as the base
    graph::HwSpec hw_for(const Folding& f) const;

    // Builds (no weights), estimates, prices. Results are cached by Folding::key().
    FoldEval evaluate(const Folding& f) const;
    std::size_t evaluations() const { return evaluations_; }

    // Cycles a frame of one layer's stages under a choice (the latency models), and the
    // slowest grouper's with X PEs.
    std::uint64_t mvau_cycles(const Layer& l, const LayerFold& c) const;
    std::uint64_t relu_cycles(const Layer& l, const LayerFold& c) const;  // ReLU and its max-pool; 0 if none
    std::uint64_t grouper_cycles(int pes) const;
    // The resources of one layer's own stages (MVAU, ReLU, max-pool, the DWC between MVAU and
    // ReLU when their lanes differ) under a choice — what fold compares choices by — and
    // their two parts: the MVAU; the ReLU, its max-pool and that DWC (nothing without a ReLU).
    resources::Resources layer_resources(const Layer& l, const LayerFold& c) const;
    resources::Resources mvau_resources(const Layer& l, const LayerFold& c) const;
    resources::Resources relu_resources(const Layer& l, int pe, int lanes) const;
    resources::Resources knn_resources(int pes) const;  // every grouper with X PEs

private:
    void find_layer_stages(const graph::Graph& g);
    void find_input_layers(const graph::Graph& g);

    graph::ModelSpec model_;
    graph::HwSpec base_;
    resources::ResourceModel rm_;
    resources::Device device_;
    std::shared_ptr<const io::WeightsFile> weights_;
    FoldBudget budget_;
    std::vector<Layer> layers_;
    std::vector<graph::StageNode> groupers_;
    int max_knn_pes_ = 1;
    mutable std::map<std::string, FoldEval> cache_;
    mutable std::size_t evaluations_ = 0;
};

}  // namespace hls4pc::dse
