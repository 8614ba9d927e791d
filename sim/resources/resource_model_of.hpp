// The resource model of a stage kind: one file each (resources/<kind>.cpp), named by the
// kind's descriptor (sim/stages/<kind>.cpp), like the latency models (timing/<kind>.cpp). FIFOs and
// the shell are not stages: resources/fifo.cpp and resources/shell.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "graph/graph.hpp"
#include "resources/coefficients.hpp"
#include "resources/resources.hpp"
#include "resources/stage_coefficients.hpp"

namespace hls4pc::resources {

struct StageResources {
    Resources res;
    std::vector<std::string> notes;  // what was chosen (memory kinds, multiplier kind)
};

class ResourceModelOf {
public:
    virtual ~ResourceModelOf() = default;
    virtual StageResources estimate_stage(const graph::StageNode& stage, const ResourceModel& m) const = 0;
    // Its section of hw_config/resource_model.yaml: what the loader reads and calibrate fits.
    virtual CoefficientSection coefficients() const = 0;
    Resources estimate(const graph::StageNode& stage, const ResourceModel& m) const {
        return estimate_stage(stage, m).res;
    }
};

// The model of a kind ("mvau", "relu", ...: its descriptor's, graph/stage_kind.hpp);
// throws std::logic_error for an unknown kind.
const ResourceModelOf& resource_model_of(const std::string& kind);

std::unique_ptr<ResourceModelOf> make_split_resources();
std::unique_ptr<ResourceModelOf> make_mvau_resources();
std::unique_ptr<ResourceModelOf> make_relu_resources();
std::unique_ptr<ResourceModelOf> make_requant_resources();
std::unique_ptr<ResourceModelOf> make_maxpool_resources();
std::unique_ptr<ResourceModelOf> make_add_resources();
std::unique_ptr<ResourceModelOf> make_dwc_resources();
std::unique_ptr<ResourceModelOf> make_grouper_resources();
std::unique_ptr<ResourceModelOf> make_label_select_resources();

// A FIFO of `depth` words of `width_bits`: SRL when shallow or small (fifo.auto_srl_*), else
// a memory by the memory rule; 0 words = no FIFO. `implementation` is "srl", "lutram",
// "bram" or "none".
struct FifoEstimate {
    std::string implementation;
    Resources res;
};
FifoEstimate fifo_resources(const ResourceModel& m, std::uint64_t width_bits, std::uint64_t depth);

// The fixed shell (AXI DMA, interconnect, Zynq PS glue), from the data file.
Resources shell_resources(const ResourceModel& m);

// Per-unit costs the roofline needs, from the same models.
struct MacLaneCost {
    double lut_lane_luts = 0;  // one MAC lane with a LUT multiplier
    double dsp_lane_luts = 0;  // one MAC lane with a DSP multiplier: the LUTs left
    double dsp_lane_dsps = 0;  // ... and its DSPs
};
MacLaneCost mvau_lane_cost(const kernels::MvauConfig& c, const ResourceModel& m);
// One distance PE of a grouper (3 subtractors, 3 squarers, 2 adders, its registers) at the
// operand widths HLS narrows them to; squarers in DSPs when res_type is "dsp".
Resources grouper_pe_cost(const kernels::GrouperConfig& c, const ResourceModel& m, const std::string& res_type = "lut");

}  // namespace hls4pc::resources
