// The topology of a point-MLP classifier as data (models/*.yaml): what the network
// computes, independent of how the hardware folds it (hw_spec.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hls4pc::graph {

struct ModelStageSpec {
    std::string name;     // "s1": prefix of the stage's layer names
    int groups = 256;     // anchors G sampled from the previous stage's points
    int neighbours = 16;  // K
    int expansion = 2;    // width = previous width * expansion
    int pre_blocks = 1;   // residual blocks on the G*K grouped pixels, before the neighbour max
    int pos_blocks = 1;   // residual blocks on the G pooled pixels
};

// What the model's authors published for it (the model file's `published`), printed beside a
// run's accuracy: compared against, never an input. Negative: not published.
struct PublishedAccuracy {
    double oa_float = -1;  // overall accuracy of the float network, 0..1
    double oa_fixed = -1;  // of the quantized one
    std::string data;      // what it was measured on (and trained on)
    bool known() const { return oa_float >= 0 || oa_fixed >= 0; }
};

struct ModelSpec {
    std::string file;
    std::string name = "pointmlp-lite";
    int points = 512;                 // input points a cloud
    int classes = 40;
    std::string sampling = "urs";     // urs | fps
    int fps_start = 0;                // FPS: first sample
    std::string knn_sort = "selection";  // selection | insertion
    // Grouper normalisation: "none" is what the hardware does (spec section 7); "anchor"
    // (PointMLP-Elite's) exists only in the float reference; the pipeline refuses it.
    std::string normalization = "none";
    bool skip_connections = false;    // residual adds in every block (authors' deployment: none)
    double res_expansion = 1.0;       // block bottleneck: net1 maps width -> width*res_expansion
    int embedding = 32;               // 3 -> embedding channels
    std::vector<ModelStageSpec> stages;
    std::vector<int> classifier{512, 256};  // hidden FC widths, then `classes`
    PublishedAccuracy published;

    // Multiply-accumulates a frame, counted as the paper counts them (one op a MAC).
    double macs_per_frame() const;
};

// ---- MVAU layer names (docs/model-config.md) -------------------------------------------
// Composed here only: the builder's stages, the float reference, weights files, hw config
// `layers:` entries, sweeps and fold all meet on these names.

enum class BlockPlace { Pre, Pos };  // a stage's residual blocks before / after its neighbour max-pool

std::string embed_layer();                                                    // "embed"
std::string transfer_layer(const ModelStageSpec& st);                         // "s1.transfer"
std::string block_name(const ModelStageSpec& st, BlockPlace place, int b);    // "s1.pre0", its stages' prefix
std::string block_layer(const ModelStageSpec& st, BlockPlace place, int b, int net);  // "s1.pre0.net1" (net 1, 2)
std::string fc_layer(std::size_t i);                                          // "fc1" (i from 1)

// Every MVAU layer of a model in graph order: embed; per stage its transfer, then the net1
// and net2 of its pre blocks and of its pos blocks; fc1 .. fcN (N = classifier widths + 1).
std::vector<std::string> mvau_layer_names(const ModelSpec& m);

// Reads and validates a model file (YAML or JSON). Errors name the file and field.
ModelSpec load_model_spec(const std::string& path);

}  // namespace hls4pc::graph
