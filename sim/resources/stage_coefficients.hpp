// The coefficient structs of the built-in stage kinds' resource models (one section of
// hw_config/resource_model.yaml each, in ResourceModel::stages by kind name). Each kind's
// schema (key, range, meaning, fit) is beside its model in resources/<kind>.cpp.
#pragma once

#include <string>

namespace hls4pc::resources {

struct MvauCoeffs {
    double base_lut = 0, base_ff = 0;  // control, once a layer
    double lut_scale = 0;              // FINN's c1 on the per-PE datapath
    double adder_lut_per_bit = 0;      // SIMD adders of acc width a PE
    double acc_lut_per_bit = 0;        // the bias add / accumulator, a PE
    double output_lut_per_bit = 0;     // Q_Out (rounding, saturation), a PE
    double dsp_adder_lut_scale = 0;    // res_type dsp: share of the adder LUTs left in fabric
    double input_ff_per_bit = 0;       // the input word (SIMD lanes)
    double weight_ff_per_bit = 0;      // the weight word out of the memory (PE*SIMD lanes)
    double product_ff_stages = 0;      // registered products, LUT multipliers
    double dsp_product_ff_stages = 0;  // the same with DSPs (their registers are inside the DSP)
    double tree_levels_per_stage = 0;  // adder-tree levels between pipeline registers (0: none registered)
    double acc_ff_per_bit = 0;         // accumulators, a PE
    double output_ff_per_bit = 0;      // the output word, a PE
};

// Pixel-wise stages: a base and per-lane terms (bits of the lane's format).
struct LaneCoeffs {
    double base_lut = 0, base_ff = 0;
    double lut_per_bit = 0;  // relu: zero mux + Q_Out; add: the conversion; maxpool: compare + mux
    double ff_per_bit = 0;   // lane registers
    double adder_lut_per_bit = 0;     // add only: the exact adder (max(Wa, Wb) + 1 bits)
    double buffer_ff_max_depth = 0;   // maxpool only: pixel buffer in FF up to this many words
};

// Requant: a lane's conversion is wiring except where it rounds (an adder on the kept bits)
// or saturates (a select of the output bits, the range check folded in).
struct RequantCoeffs {
    double base_lut = 0, base_ff = 0;
    double round_lut_per_bit = 0;     // the rounding adder, a kept bit of a lane
    double saturate_lut_per_bit = 0;  // the saturating select, an output bit of a lane
    double ff_per_bit = 0;            // the output register, an output bit of a lane
};

struct DwcCoeffs {
    double base_lut = 0, base_ff = 0;
    double mux_lut_per_bit = 0;  // per bit of each conversion step (FINN's cset_luts)
    double ff_per_bit = 0;       // the lcm(in, out)-lane buffer
};

struct LabelSelectCoeffs {
    double base_lut = 0, base_ff = 0;
    double compare_lut_per_bit = 0;  // per lane per top entry, score bits
    double mux_lut_per_bit = 0;      // per top entry, score + label bits
    double ff_per_bit = 0;           // the top list and the input word
};

struct GrouperCoeffs {
    double base_lut = 0, base_ff = 0;  // control, the LFSR
    std::string ram_style;             // "block", "distributed" or "auto" for its buffers
    double index_bits = 0;             // point indices (the library's ap_uint<16>)
    double embedding_bits = 0;         // a feature as the library stores it (Embedding<D>: ap_fixed<32,16>)
    double sub_lut_per_bit = 0;        // 3 subtractors a PE, narrowed operand bits
    double adder_lut_per_bit = 0;      // 2 adders a PE (sum of 3 squares), narrowed sum bits
    double pe_ff_per_bit = 0;          // registers a bit of each PE operator's output (3 differences, 3 squares, the sum)
    double select_lut_per_bit = 0;     // selection: per candidate, distance + index bits
    double select_ff_per_bit = 0;      // running minimum and candidates, distance + index bits
    double output_ff_per_bit = 0;      // the output vector (2D feature lanes) and the center
};

}  // namespace hls4pc::resources
