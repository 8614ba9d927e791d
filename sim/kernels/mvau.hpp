// The matrix-vector activation unit (spec section 3): the library's pointwise conv
// (Conv1D_pointwise_buffer + Conv1D_pointwise_mac) and fully connected layer (FCMac).
//
// Streams (flat frames, pixel-major, channel-minor; see docs/stages/mvau.md):
//   conv buffer in : per pixel SF words of SIMD lanes           = in_channels values
//   conv buffer out: per pixel, for nf, for sf: SIMD lanes      = NF*in_channels values
//   mac in         : the buffer's output (NF*SF words a pixel)
//   mac / conv out : per pixel NF words of PE lanes             = out_channels values
//   fc in          : per vector SF words (no replication)       = in_channels values
//   fc out         : per vector NF words of PE lanes            = out_channels values
// Arithmetic per output channel o of a pixel, for sf = 0..SF-1, simd = 0..SIMD-1:
//   mul = Q_Mul(x * w); acc = Q_Acc(acc + mul)
//   Conv: acc starts at 0; at the end acc = Q_Acc(acc + Q_Acc(bias)); out = Q_Out(acc)
//   Fc  : acc starts at Q_Acc(bias);                                  out = Q_Out(acc)
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fixed/format.hpp"
#include "kernels/arith_common.hpp"
#include "kernels/kernel_common.hpp"

namespace hls4pc::kernels {

enum class MvauVariant {
    Conv,  // Conv1D_pointwise_mac: bias added after the last synapse fold
    Fc,    // FCMac: accumulator initialised with the bias
};

struct MvauConfig {
    MvauVariant variant = MvauVariant::Conv;  // which library function
    int in_channels = 64;   // Conv: IFMChannels*KernelDim; Fc: Inputs (C_in of the matrix)
    int out_channels = 64;  // Conv: OFMChannels; Fc: Neurons (C_out of the matrix)
    int pe = 1;             // PECount: output lanes, divides out_channels
    int simd = 1;           // SIMDWidth: input lanes, divides in_channels
    // Formats, library_format(Precision, IntPrecision) by default (AP_RND_ZERO, AP_WRAP), with
    // the widths of the library's synth/conv1d_pointwise_top.cpp.
    fx::Format input = library_format(8, 1);    // InputPrecision, InputIntPrecision
    fx::Format weight = library_format(8, 1);   // WeightsPrecision, WeightsIntPrecision
    fx::Format bias = library_format(8, 1);     // BiasPrecision, BiasIntPrecision
    fx::Format mul = library_format(16, 4);     // MulPrecision, MulIntPrecision
    fx::Format acc = library_format(32, 8);     // AccPrecision, AccIntPrecision
    fx::Format output = library_format(8, 1);   // OutputPrecision, OutputIntPrecision

    // Library keys by variant: Conv -> OFMChannels / IFMChannels*KernelDim, Fc -> Neurons / Inputs.
    static MvauConfig conv(int ifm_channels, int ofm_channels, int pe, int simd, int kernel_dim = 1);
    static MvauConfig fc(int inputs, int neurons, int pe, int simd);

    int neuron_fold() const { return out_channels / pe; }   // NF
    int synapse_fold() const { return in_channels / simd; } // SF
    std::size_t weight_tiles() const { return (std::size_t)neuron_fold() * synapse_fold(); }  // NF*SF
    std::size_t weight_mem_size() const { return (std::size_t)in_channels * out_channels; }
    std::size_t bias_mem_size() const { return (std::size_t)out_channels; }

    // Throws InputError naming `layer`, the library keys and the values, e.g.
    // "layer 'fc1': PECount 3 does not divide Neurons 256".
    void validate(const std::string& layer = "") const;
};

// The library's memories, as raws of cfg.weight / cfg.bias:
//   weight_mem[PE][SIMD][NF*SF] flat: weight (o, c) at (pe*SIMD + simd)*NF*SF + nf*SF + sf,
//     with o = nf*PE + pe and c = sf*SIMD + simd (this is also the dump order);
//   bias_mem[PE][NF] flat: bias of o at pe*NF + nf.
struct MvauWeights {
    std::vector<std::int64_t> weight_mem;
    std::vector<std::int64_t> bias_mem;
};

// Flat index of weight (o, c) in weight_mem, and of bias o in bias_mem.
std::size_t mvau_weight_index(const MvauConfig& cfg, int o, int c);
std::size_t mvau_bias_index(const MvauConfig& cfg, int o);

// matrix: C_out x C_in row-major raws (matrix[o*C_in + c]); bias: C_out raws. Validates cfg
// and that every raw belongs to its format.
MvauWeights mvau_pack_weights(const MvauConfig& cfg, const std::vector<std::int64_t>& matrix,
                              const std::vector<std::int64_t>& bias);
// Quantizes float weights/biases (same shapes) into cfg.weight / cfg.bias with fx::from_double
// (non-finite values are an InputError); counts overflows when the pointers are given.
MvauWeights mvau_quantize_weights(const MvauConfig& cfg, const std::vector<double>& matrix,
                                  const std::vector<double>& bias, std::uint64_t* weight_overflows = nullptr,
                                  std::uint64_t* bias_overflows = nullptr);
// The inverse of mvau_pack_weights.
std::vector<std::int64_t> mvau_weight_matrix(const MvauConfig& cfg, const MvauWeights& w);
std::vector<std::int64_t> mvau_bias_vector(const MvauConfig& cfg, const MvauWeights& w);

// Per-frame overflow counters, one per conversion.
struct MvauCounters {
    std::uint64_t mul = 0;     // Q_Mul(x*w)
    std::uint64_t acc = 0;     // Q_Acc(acc + mul) and Q_Acc(acc + bias)
    std::uint64_t bias = 0;    // Q_Acc(bias)
    std::uint64_t output = 0;  // Q_Out(acc)
    OverflowCounts overflows() const;
};

// The conv input buffer (Conv1D_pointwise_buffer, KernelDim 1 behaviour): re-emits each
// pixel's SF input words once per neuron fold. in: pixels x in_channels; out: pixels x NF x
// in_channels. Pure data movement (no conversion).
Frame mvau_conv_buffer(const MvauConfig& cfg, const Frame& in);
// The MAC over the replicated stream ("mvau-mac"): in pixels x NF x in_channels raws of
// cfg.input (word (pixel, nf, sf) feeds fold nf), out pixels x out_channels raws of cfg.output.
// The bias is handled per cfg.variant.
Frame mvau_mac(const MvauConfig& cfg, const MvauWeights& w, const Frame& replicated,
               MvauCounters* counters = nullptr);
// Conv layer ("mvau-conv") = mvau_conv_buffer + mvau_mac (bias per cfg.variant).
Frame mvau_conv(const MvauConfig& cfg, const MvauWeights& w, const Frame& in, MvauCounters* counters = nullptr);
// FC layer (FCMac): in vectors x in_channels (SF words a vector, read once), out vectors x
// out_channels. Always the FC order (bias first), whatever cfg.variant says; same bits as
// mvau_mac of the replicated stream with the Fc variant.
Frame mvau_fc(const MvauConfig& cfg, const MvauWeights& w, const Frame& in, MvauCounters* counters = nullptr);
// The whole layer of cfg.variant: mvau_conv for Conv, mvau_fc for Fc.
Frame mvau_layer(const MvauConfig& cfg, const MvauWeights& w, const Frame& in, MvauCounters* counters = nullptr);

}  // namespace hls4pc::kernels
