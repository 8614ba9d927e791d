// A resource model with round coefficients set in code, so hand-computed expectations do
// not move when hw_config/resource_model.yaml is recalibrated; and stage nodes built by hand.
#pragma once

#include <string>

#include "graph/graph.hpp"
#include "resources/resources.hpp"
#include "resources/stage_coefficients.hpp"

namespace testsupport {

inline hls4pc::resources::ResourceModel round_model() {
    using namespace hls4pc::resources;
    ResourceModel m;
    m.name = "round";
    m.safe_fraction = 0.8;
    m.memory = MemoryCoeffs{64, 1, 128, 0.25, 5};
    m.multiplier = MultiplierCoeffs{2, 6, -1, 0, 0, 25, 18};  // FINN's form: 80 LUT for 8 x 8
    auto& v = m.stage<MvauCoeffs>("mvau");
    v.base_lut = 300;
    v.base_ff = 200;
    v.lut_scale = 1;
    v.adder_lut_per_bit = 1;
    v.acc_lut_per_bit = 1;
    v.output_lut_per_bit = 1;
    v.dsp_adder_lut_scale = 1;
    v.input_ff_per_bit = 1;
    v.weight_ff_per_bit = 1;
    v.product_ff_stages = 1;
    v.tree_levels_per_stage = 0;  // no tree registers unless a test sets them
    v.dsp_product_ff_stages = 0;
    v.acc_ff_per_bit = 1;
    v.output_ff_per_bit = 1;
    LaneCoeffs lane;
    lane.base_lut = 10;
    lane.base_ff = 20;
    lane.lut_per_bit = 1;
    lane.ff_per_bit = 1;
    m.stage<LaneCoeffs>("split") = m.stage<LaneCoeffs>("relu") = lane;
    auto& add = m.stage<LaneCoeffs>("add") = lane;
    add.adder_lut_per_bit = 1;
    auto& maxpool = m.stage<LaneCoeffs>("maxpool") = lane;
    maxpool.lut_per_bit = 2;
    maxpool.buffer_ff_max_depth = 4;
    m.stage<RequantCoeffs>("requant") = RequantCoeffs{10, 20, 1, 2, 1};
    m.stage<DwcCoeffs>("dwc") = DwcCoeffs{10, 20, 1, 1};
    m.stage<LabelSelectCoeffs>("label_select") = LabelSelectCoeffs{10, 20, 1, 1, 1};
    auto& g = m.stage<GrouperCoeffs>("grouper");
    g.base_lut = 100;
    g.base_ff = 100;
    g.ram_style = "block";
    g.index_bits = 16;
    g.embedding_bits = 32;
    g.sub_lut_per_bit = 1;
    g.adder_lut_per_bit = 1;
    g.pe_ff_per_bit = 1;
    g.select_lut_per_bit = 2;
    g.select_ff_per_bit = 1;
    g.output_ff_per_bit = 1;
    m.fifo = FifoCoeffs{2, 1024, 32, 2, 2, 1, 0, 0};  // Vitis HLS autosrl: <= 2 words or <= 1024 bits
    m.shell = Resources{1000, 2000, 4, 100, 0};
    return m;
}

inline hls4pc::graph::StageNode mvau_node(int in, int out, int pe, int simd, const std::string& ram_style = "auto",
                                          const std::string& res_type = "lut") {
    hls4pc::graph::StageNode n;
    n.name = "layer";
    n.layer = "layer";
    n.config = hls4pc::kernels::MvauConfig::conv(in, out, pe, simd);
    n.ram_style = ram_style;
    n.res_type = res_type;
    n.pixels_in = n.pixels_out = 16;
    n.macs_per_frame = 16.0 * in * out;
    n.latency.schedule = hls4pc::graph::ScheduleSource::Ideal;  // FINN's MVAU structure; tests set as-written
    return n;
}

}  // namespace testsupport
