// The weights file of a model (HDF5, schema "hls4pc-weights/1", docs/weights-format.md):
// per MVAU layer the integer weight matrix and bias in their fixed-point formats, the
// layer's other formats, and optionally the float originals (BN folded) that the float
// reference and precision sweeps use; per stage the grouper's alpha/beta (Elite).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fixed/format.hpp"

namespace hls4pc::io {

struct LayerWeights {
    int out_channels = 0, in_channels = 0;
    std::vector<std::int64_t> weight;  // C_out x C_in row-major raws of weight_format
    std::vector<std::int64_t> bias;    // C_out raws of bias_format
    fx::Format weight_format, bias_format;
    // The layer's other formats, when the training flow fixed them (they override the
    // hardware config's defaults; docs/weights-format.md).
    std::optional<fx::Format> input_format, mul_format, acc_format, output_format;
    std::vector<float> weight_float;  // C_out x C_in, optional (empty when absent)
    std::vector<float> bias_float;    // C_out, optional
};

struct GeoAffine {
    std::vector<float> alpha, beta;  // the grouper's affine after 'anchor' normalisation (Elite)
};

struct WeightsFile {
    std::string file;
    std::string model;   // the model name it was made for
    std::string source;  // free text: how it was made
    std::optional<fx::Format> point_format;  // the input quantizer's format it was trained with
    std::map<std::string, LayerWeights> layers;  // by layer name (docs/model-config.md)
    std::map<std::string, GeoAffine> geo;        // by stage name
};

// Values one dataset of a weights file may hold (checked before anything is allocated):
// 64 Mi, far above any layer of the models here (512 x 256).
inline constexpr unsigned long long kMaxWeightsPerDataset = 1ull << 26;

struct WeightsReadOptions {
    // false: the float arrays (weight_float, bias_float) are checked for type and shape but
    // not read (layers keep them empty): for runs that use the raws alone, whose start-up
    // the reading of float originals would double.
    bool floats = true;
};

// Throws InputError naming the file, the dataset or attribute, and what is wrong.
WeightsFile load_weights_file(const std::string& path, const WeightsReadOptions& options = {});
// Atomic: the file appears complete or not at all.
void write_weights_file(const std::string& path, const WeightsFile& w);

}  // namespace hls4pc::io
