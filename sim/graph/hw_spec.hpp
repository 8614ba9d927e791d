// How the hardware implements a model (hw_config/*.yaml): clock, folding per layer, the
// fixed-point formats, kNN PEs, the URS LFSR, FIFO depths and latency overrides.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fixed/format.hpp"
#include "graph/schedule.hpp"
#include "kernels/lfsr.hpp"

namespace hls4pc::graph {

// The six MVAU formats of a layer, as configured (spec section 3). `mul` unset = the exact
// product of input and weight; `acc` unset = acc_width bits with mul's fraction bits.
struct LayerFormats {
    std::optional<fx::Format> input, weight, bias, mul, acc, output;
};

struct LayerFolding {
    int pe = 1;
    int simd = 1;
    int relu_simd = 0;  // lanes of the ReLU after this layer; 0 = the layer's PE (no DWC)
    std::string res_type = "lut";    // multipliers in "lut" or "dsp" (the paper: 0 DSPs)
    std::string ram_style = "auto";  // weight memory: "auto" (by size), "block" (BRAM), "distributed" (LUTRAM)
    LayerFormats formats;
};

// A stage's loop timing. `ii`, `ii_fold`, `depth`: the ideal schedule's (spec section 8;
// `ii_fold`: II = the stage's fold, the library's MaxPool1D). `schedule` picks the source
// (graph/schedule.hpp); `tool` and `ops` time the as-written loops; `report` holds a
// synthesis report's numbers for `schedule: report`.
struct LatencyParams {
    int ii = 1;
    bool ii_fold = false;
    int depth = 1;  // pipeline depth, paid once a frame
    ScheduleSource schedule = ScheduleSource::AsWritten;
    HlsTool tool = HlsTool::VivadoHls2019_2;
    double clock_mhz = 100.0;
    std::shared_ptr<const OperatorLatency> ops;
    std::shared_ptr<const ReportedSchedule> report;
    bool report_missing = false;  // `--schedule report` on a stage without one: timed as written
};

// The fields a config entry sets; the rest come from the kind's defaults.
struct LatencyOverride {
    std::optional<int> ii;  // 0 = "fold"
    std::optional<int> depth;
    std::optional<ScheduleSource> schedule;
    std::shared_ptr<const ReportedSchedule> report;
    void apply_to(LatencyParams& l) const;
};

// Where the library's MVAUs cannot convert into a layer's output format (their Output_t is
// ap_fixed<W,I,AP_RND_ZERO,AP_WRAP>; docs/library-compat.md): `requant` builds the MVAU with
// its accumulator as output and inserts a `<layer>.requant` stage converting into the wanted
// format; `strict` inserts none and refuses any stage the library cannot express; `any`
// inserts none and simulates the formats as given.
enum class LibraryMode { Requant, Strict, Any };
const char* library_mode_name(LibraryMode m);  // "requant", "strict", "any"

struct HwSpec {
    std::string file;
    std::string name;
    std::string device = "xc7z045";
    double clock_mhz = 100.0;
    std::string model;  // default model file (absolute, resolved against this file)

    // Formats shared by every layer unless a layer overrides them.
    fx::Format point;       // coordinates as they enter (the input quantizer's format)
    fx::Format activation;  // every feature stream
    fx::Format weight;
    fx::Format bias;
    fx::Format score;       // the classifier's output (label select input)
    std::optional<fx::Format> mul;  // unset = exact product
    int acc_width = 32;
    int label_bits = 8;

    int knn_pes = 4;
    std::string knn_res_type = "lut";  // the distance PEs' squarers in "lut" or "dsp" (knn.res_type)
    fx::Format distance;
    double distance_inf = 1e4;
    kernels::LfsrConfig lfsr;

    LibraryMode library = LibraryMode::Requant;

    std::optional<int> fifo_default_depth;        // unset = auto (sized by a simulation)
    std::map<std::string, int> fifo_depths;       // per channel name, words
    std::map<std::string, LayerFolding> layers;   // per layer name; "default" for the rest
    std::map<std::string, LatencyOverride> latency_defaults;  // per stage kind (data file)
    std::map<std::string, LatencyOverride> latency;           // per kind or stage name
    // Where cycles come from unless a `latency:` entry says otherwise, the tool whose
    // scheduling the as-written loops follow, and the operator table they are timed with.
    ScheduleSource schedule = ScheduleSource::AsWritten;
    HlsTool hls_tool = HlsTool::VivadoHls2019_2;
    std::shared_ptr<const OperatorLatency> operator_latency;
    // `--schedule` / `--hls-tool`: every stage, over the config's per-stage choices.
    // `--schedule report` uses the reports there are and times the other stages as written.
    void force_schedule(std::optional<ScheduleSource> s, std::optional<HlsTool> t);
    bool report_fallback = false;

    // Published figures to compare against (paper preset): lut, ff, bram, dsp,
    // samples_per_second, gops. Reports print them beside the models' figures; nothing
    // is tuned to them.
    std::map<std::string, double> published;

    // Paper-stated model facts this config was made for (paper preset); checked by the builder.
    std::optional<int> expect_points, expect_neighbours;
    std::vector<int> expect_groups;

    const LayerFolding& folding(const std::string& layer) const;  // layer, else "default"
    bool has_layer(const std::string& layer) const { return layers.count(layer) != 0; }
    LatencyParams latency_for(const std::string& kind, const std::string& stage) const;
    double clock_period_ns() const { return 1000.0 / clock_mhz; }
};

// Reads a hardware config; `base:` names a config whose values this one overrides.
HwSpec load_hw_spec(const std::string& path);

// The files of a fresh clone.
std::string default_model_path();  // models/pointmlp_lite.yaml
std::string default_hw_path();     // hw_config/zc706_pointmlp_lite.yaml

}  // namespace hls4pc::graph
