// Resources of a whole graph on a device: every stage by its kind's model, every FIFO at
// its depth, the fixed shell; the total, the device's utilisation and over-budget flags.
// And the device roofline: the most frames a second any folding of this model could reach
// on the device (docs/resources.md, "Roofline").
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "graph/graph.hpp"
#include "resources/resources.hpp"

namespace hls4pc::resources {

struct StageResourceEstimate {
    std::string name, kind;
    Resources res;
    std::vector<std::string> notes;
};

struct FifoResourceEstimate {
    std::string name;  // the channel's name
    int width_bits = 0;
    std::uint64_t depth_words = 0;
    std::string implementation;  // "srl", "lutram", "bram" or "none" (depth 0)
    Resources res;
};

struct ResourceEstimate {
    std::string model_name, model_file;  // the resource model used
    std::vector<StageResourceEstimate> stages;
    std::vector<FifoResourceEstimate> fifos;
    Resources stages_total, fifos_total, shell;
    Resources total;        // stages + FIFOs + shell
    Device device;
    Resources utilisation;  // total / device, per resource (fractions; lutram against the LUTRAM-capable LUTs)
    // The model's uncertainty band (ResourceModel::band): the total's range and its utilisation's.
    Resources total_low, total_high, utilisation_low, utilisation_high;
    // Does it fit the device (100%) and the safe fraction, band included: "yes" (the band's
    // high end fits), "no" (even its low end does not), "maybe" (the band straddles).
    std::string fits, fits_safe;
    double safe_fraction = 0.8;
    bool over = false;       // some resource above 100% of the device
    bool over_safe = false;  // some resource above safe_fraction
    std::vector<std::string> over_resources, over_safe_resources;  // "lut", "ff", "bram18", "lutram", "dsp"
};

// fifo_depths_words: one depth a channel (g.channels order), words — the depths the run
// uses (systemc::resolve_depths) or any other sizing; 0 = no FIFO on that channel.
ResourceEstimate estimate_resources(const graph::Graph& g, const std::vector<std::uint64_t>& fifo_depths_words,
                                    const ResourceModel& m, const Device& d);

// ---- the device roofline -------------------------------------------------------------------
//
// Budget: the device's LUTs and DSPs less the shell's. A MAC lane costs what the MVAU model
// charges a lane (its multiplier and adder; LUT or DSP implementation, whichever lets more
// lanes fit: DSP lanes first while DSPs last, then LUT lanes); a kNN distance PE what the
// grouper model charges a PE. Ignored (so the bound stays an upper bound): per-layer and
// per-PE control, accumulators, weight memories and BRAM, FIFOs, the pixel-wise stages,
// FFs; lanes are continuous (any divisor-free split of lanes among layers).
//   mac bound    = lanes the budget holds x clock / MACs a frame
//   knn bound    = clock / the cycles a frame of the slowest grouper, with as many distance
//                  PEs as the budget holds (shared among the groupers to equalise their
//                  cycles), from the grouper latency model
//   unfold bound = clock / the largest cycles of a stage at full parallelism (MVAU at
//                  PE = C_out, SIMD = C_in; grouper at X = N; the source's N point words)
//   roofline     = the largest rate at which MAC lanes and distance PEs together fit the
//                  budget and no stage is below its unfolded cycles (<= every bound above).
// `binding` names the lower of the mac and knn bounds (the part that would limit even with
// the whole device), or "unfold" when the roofline is a stage's unfolded cycles.
struct Roofline {
    double clock_mhz = 0;
    double samples_per_second = 0;     // the roofline
    std::uint64_t cycles_per_frame = 0;
    std::string binding;               // the lower alone: "mac" or "knn"; or "unfold"; "none" if nothing fits
    bool shared = false;               // MAC lanes and distance PEs together reach >1% less than either alone
    std::string binding_resource;      // what a faster rate would exceed: "lut", "dsp", "lut+dsp" ("" for unfold)
    std::string detail;                // one sentence for the report
    double mac_bound_sps = 0, knn_bound_sps = 0, unfold_bound_sps = 0;
    double mac_lanes_max = 0;          // the MAC lanes the budget holds (mac bound)
    double mac_lanes = 0;              // MAC lanes at the roofline
    std::string unfold_stage;          // the stage of the unfold bound
    std::vector<std::pair<std::string, int>> knn_pes;  // per grouper, at the roofline
};

Roofline roofline(const graph::Graph& g, const Device& d, const ResourceModel& m, double clock_mhz);
double roofline_samples_per_second(const graph::Graph& g, const Device& d, const ResourceModel& m, double clock_mhz);

}  // namespace hls4pc::resources
