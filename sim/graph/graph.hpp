// The dataflow graph of one accelerator: stages (kernel configs, weights, timing) joined by
// FIFO channels. Built from a model and a hardware config by build_graph (builder.hpp);
// read by the SystemC top, the functional runner and `estimate` alike.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fixed/format.hpp"
#include "graph/hw_spec.hpp"
#include "graph/model_spec.hpp"
#include "kernels/add.hpp"
#include "kernels/dwc.hpp"
#include "kernels/grouper.hpp"
#include "kernels/label_select.hpp"
#include "kernels/maxpool.hpp"
#include "kernels/mvau.hpp"
#include "kernels/relu.hpp"
#include "kernels/requant.hpp"

namespace hls4pc::graph {

// DuplicateStreams: one input copied to two outputs (the points feed the embedding layer
// and the first grouper; a residual block's input feeds net1 and the bypass).
struct SplitConfig {
    int channels = 3;  // values a pixel
    int lanes = 3;     // lanes a word
    fx::Format format;
};

// The stage kinds: each alternative has its descriptor (graph/stage_kind.hpp,
// sim/stages/<kind>.cpp), which names it; a new kind is a new alternative here.
using StageConfig = std::variant<SplitConfig, kernels::MvauConfig, kernels::ReluConfig, kernels::MaxPoolConfig,
                                 kernels::AddConfig, kernels::DwcConfig, kernels::GrouperConfig,
                                 kernels::LabelSelectConfig, kernels::RequantConfig>;
const char* kind_name(const StageConfig& c);  // its descriptor's name (sim/stages/registry.cpp)

constexpr int kNoChannel = -1;

struct StageNode {
    std::string name;    // e.g. "s1.pre0.net1", "s1.pre0.net1.relu", "s1.group"
    std::string layer;   // the model layer it belongs to (weights, folding), or ""
    StageConfig config;
    std::shared_ptr<const kernels::MvauWeights> weights;  // mvau only
    std::uint64_t pixels_in = 0;   // pixels (items) a frame on input 0
    std::uint64_t pixels_out = 0;  // on output 0
    std::vector<int> inputs;       // channel ids by port
    std::vector<int> outputs;      // channel ids by port, kNoChannel = discarded
    LatencyParams latency;
    double macs_per_frame = 0;
    std::string res_type = "lut";    // multipliers in LUTs or DSPs: mvau layers.<layer>.res_type, grouper knn.res_type
    std::string ram_style = "auto";  // mvau: weight memory in BRAM, LUTRAM or chosen by size
    std::string kind() const { return kind_name(config); }
};

struct Channel {
    std::string name;       // "<producer>-><consumer>" (config fifo.depths uses it)
    int producer = -1;      // stage id, -1 = the input source
    int producer_port = 0;
    int consumer = -1;      // stage id, -1 = the output sink
    int consumer_port = 0;
    int lanes = 1;
    fx::Format format;      // of each lane
    int values_per_token = 1;  // a token is one pixel: values = channels
    int words_per_token = 1;   // channels / lanes
    std::uint64_t tokens_per_frame = 0;
    std::optional<int> depth;  // words; unset = auto
    int width_bits() const { return lanes * format.width; }
};

struct Graph {
    std::string model_name;
    std::string hw_name;
    std::string device;          // the hw config's device (resources)
    std::map<std::string, double> published;  // the hw config's published figures (paper preset)
    std::string weights_source;  // "seeded random (seed N)" or the weights file
    double clock_mhz = 100;
    std::vector<StageNode> stages;  // in topological order
    std::vector<Channel> channels;
    int input_channel = -1;   // points: 1 word (3 coordinates) a point
    int output_channel = -1;  // labels: 1 word a frame
    int score_channel = -1;   // the classifier's scores (label select input)
    int points = 0;
    int classes = 0;
    fx::Format point_format;  // the input quantizer's format (with its modes)
    LibraryMode library = LibraryMode::Requant;  // the hw config's `library:` (requant stages inserted or not)
    double macs_per_frame() const;
    int stage_index(const std::string& name) const;   // -1 when absent
    int channel_index(const std::string& name) const;
    // The stage whose output 0 is the layer's output: the MVAU `mvau`, or the `<layer>.requant`
    // stage it feeds (the layer's output format converted from its accumulator).
    int layer_output_stage(int mvau) const;
};

}  // namespace hls4pc::graph
