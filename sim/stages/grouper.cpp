// Grouper (URS or FPS sampling + kNN + grouping; the library's grouper_urs / grouper_fps):
// kernels/grouper.hpp (urs, fps, knn, lfsr), timing/grouper.cpp, resources/grouper.cpp,
// docs/stages/grouper.md.
#include "kernels/grouper.hpp"
#include "stages/descriptor_support.hpp"
#include "stages/grouper_command.hpp"

namespace hls4pc::stages {
namespace {

class GrouperStageKernel final : public functional::StageKernel {
public:
    explicit GrouperStageKernel(const graph::StageNode& n) : kernel_(std::get<kernels::GrouperConfig>(n.config)) {}
    void run(const std::array<const kernels::Frame*, 2>& in, std::array<kernels::Frame, 2>& out,
             functional::StageCounters& c) override {
        // r_ keeps the buffers between frames: swapping with out hands this frame's
        // results on and takes the (recycled) out buffers for the next frame.
        r_.new_points.swap(out[1]);
        kernel_.run_frame(*in[0], *in[1], r_);
        out[0].swap(r_.new_xyz);
        out[1].swap(r_.new_points);
        c.add(r_.counters.overflows());
        c.add_hazards(r_.counters.hazards());
    }
    bool last_grouping(std::vector<std::int64_t>& sampled, std::vector<std::int64_t>& neighbours) const override {
        sampled = r_.sampled;
        neighbours = r_.neighbours;
        return true;
    }

private:
    kernels::GrouperKernel kernel_;
    kernels::GrouperResult r_;
};

void grouper_defines(hls::Defines& d, const graph::StageNode& s) {
    const auto& c = std::get<kernels::GrouperConfig>(s.config);
    d.add("N", c.N, "points in");
    d.add("NPOINT", c.G, "groups (sampled centers)");
    d.add("K", c.S, "neighbours a group");
    d.add("D", c.D, "feature channels in; 2*D out");
    d.add("DIST_PE", c.PEs, "distance PEs X");
    d.add("WL", c.WL, "point coordinate bits");
    d.add("IWL", c.IWL);
    d.add("SAMPLING", c.sampling == kernels::Sampling::URS ? 0 : 1, "0 URS, 1 FPS");
    d.add("SORT", c.sort == kernels::KnnSort::Selection ? 0 : 1, "0 selection, 1 insertion");
    d.add("SEED_WIDTH", c.lfsr.SEED_WIDTH);
    d.add("LFSR_SEED", c.lfsr.seed);
    std::uint64_t mask = 0;
    std::string taps;
    for (int t : c.lfsr.taps) {
        mask |= std::uint64_t(1) << t;
        taps += (taps.empty() ? "bits " : ", ") + std::to_string(t);
    }
    std::ostringstream m;
    m << "0x" << std::hex << mask << "ull";
    d.add("LFSR_TAPS", m.str(), taps);
    d.add("INIT_FARTHEST", c.init_farthest);
    d.format("FEATURE", c.feature);
    d.format("OUTPUT", c.output_format());
    d.format("DIST", c.distance.format);
}

graph::StageNode grouper_calibration(io::ConfigNode& p) {
    kernels::GrouperConfig c;
    c.N = calibration_int(p, "points");
    c.G = calibration_int(p, "groups");
    c.S = calibration_int(p, "neighbours");
    c.PEs = calibration_int(p, "pes");
    c.D = calibration_int(p, "channels");
    c.WL = calibration_int(p, "point_bits", 8);
    c.IWL = std::min(c.WL, 2);
    c.feature = calibration_format(calibration_int(p, "feature_bits", 8));
    const int wd = calibration_int(p, "distance_bits", 32);
    c.distance.format = fx::Format::make(wd, std::max(1, wd - 10), true);
    c.sampling = p.choice("sampling", "urs", {"urs", "fps"}) == "fps" ? kernels::Sampling::FPS : kernels::Sampling::URS;
    c.G = std::min(c.G, c.N);
    validate_for_calibration(c, p);
    graph::StageNode n;
    n.config = c;
    return n;
}

// The library's grouper_urs between glue that turns the pipeline's packed words into its
// Point<WL,IWL> / Embedding<D> structs and back.
void grouper_hls_stage(hls::StageEmitter& e, const graph::StageNode& s) {
    const auto& c = std::get<kernels::GrouperConfig>(s.config);
    if (c.sampling != kernels::Sampling::URS || c.sort != kernels::KnnSort::Selection)
        throw InputError("export-hls --project: stage '" + s.name + "': " + c.kind() +
                         " is not exported yet (grouper_urs with selection sort is)");
    const fx::Format feat = c.feature, outf = c.output_format();
    if (e.in_bits(1) != c.D * feat.width)
        throw InputError("export-hls --project: stage '" + s.name + "': features arrive " + std::to_string(e.in_bits(1)) +
                         " bits a word; grouper_urs reads one point's " + std::to_string(c.D) + " features a word");
    const std::string wl = std::to_string(c.WL) + ", " + std::to_string(c.IWL), d = std::to_string(c.D);
    if (s.outputs.at(0) < 0) e.discarded_output(0, 3 * c.WL, (std::uint64_t)c.G);
    e.line("#pragma HLS DATAFLOW");
    e.line("hls::stream<Point<" + wl + "> > points(\"" + s.name + ".points\"), centres(\"" + s.name + ".centres\");");
    e.line("hls::stream<Embedding<" + d + "> > features(\"" + s.name + ".features\");");
    e.line("hls::stream<Embedding<2 * " + d + "> > grouped(\"" + s.name + ".grouped\");");
    e.line("hls4pc_glue::words_to_points<" + std::to_string(c.N) + ", " + wl + ">(in0, points);");
    e.line("hls4pc_glue::words_to_embeddings<" + std::to_string(c.N) + ", " + d + ", " + feat.str() + ", " +
           std::to_string(feat.width) + ">(in1, features);");
    e.line("grouper_urs<" + wl + ", " + std::to_string(c.N) + ", " + std::to_string(c.G) + ", " + std::to_string(c.S) +
           ", " + std::to_string(c.PEs) + ", " + d + ", " + std::to_string(c.lfsr.SEED_WIDTH) +
           ">(points, features, centres, grouped);");
    e.line("hls4pc_glue::points_to_words<" + std::to_string(c.G) + ", " + wl + ">(centres, out0);");
    e.line("hls4pc_glue::embeddings_to_words<" + std::to_string((std::uint64_t)c.G * (std::uint64_t)c.S) + ", 2 * " + d +
           ", " + outf.str() + ", " + std::to_string(outf.width) + ">(grouped, out1);");
}

}  // namespace
}  // namespace hls4pc::stages

template <>
const hls4pc::graph::StageKindDescriptor& hls4pc::graph::descriptor_of<hls4pc::kernels::GrouperConfig>() {
    using namespace hls4pc;
    static const StageKindDescriptor d = stages::describe<stages::GrouperStageKernel>(
        {
        "grouper",
        "sampling (URS by LFSR or FPS), kNN by X distance PEs, grouping into [neighbour, center] features",
        "grouper_urs / grouper_fps (urs, fps, knn)",
        "docs/stages/grouper.md",
        {"grouper_urs", "grouper_fps"},
        {{"WL", "int", "", "point coordinate bits"},
         {"IWL", "int", "", "point coordinate integer bits"},
         {"N", "int", "", "points a frame"},
         {"G", "int", "", "groups (sampled centers); sampling variants: NPOINT"},
         {"S", "int", "", "neighbours a group; sampling variants: K"},
         {"PEs", "int", "4", "distance PEs X (timing and resources only)"},
         {"D", "int", "", "feature channels in (2*D out)"},
         {"SEED_WIDTH", "int", "16", "URS: LFSR width"},
         {"Seed", "int", "42", "URS: LFSR seed (ours)"},
         {"LfsrReset", "choice (per_frame|free_running)", "per_frame", "URS: LFSR reseeded each frame or not (ours)"},
         {"init_farthest", "int", "0", "FPS: the first sample"},
         {"DistanceFormat", "format or \"double\"", "ap_fixed<32,22>", "kNN/FPS distances (ours)"},
         {"DistanceINF", "number", "the format's largest value", "the distance that marks an empty slot (ours)"},
         stages::format_param("Feature", "ap_fixed<32,16>", "the feature lanes (ours; the library's type)"),
         stages::format_param("OutputFeature", "the feature format", "the output lanes (ours)"),
         {"KnnSort", "choice (selection|insertion)", "selection", "the kNN sort (the library: selection)"},
         {"FpsFloatSwap", "bool", "true", "FPS: the library's float temporary in grouper_fps's swap"},
         {"MAX_N", "int", "", "urs-sampling: points"},
         {"MAX_NPOINT", "int", "", "urs-sampling: samples"},
         {"INDEX_WIDTH", "int", "16", "urs-sampling: index bits"},
         {"Frames", "int", "1", "urs-sampling: frames to generate (ours)"},
         {"NPOINT", "int", "", "fps-sampling and *-knn-*: samples"},
         {"K", "int", "", "*-knn-*: neighbours"},
         {"UF", "int", "4", "fps-sampling: unroll factor (timing only)"}},
        {{"in0", "points: one word of 3 coordinates ap_fixed<WL,IWL> (x low), N a frame"},
         {"in1", "features: D lanes of Feature a word, N a frame"}},
        {{"out0", "new xyz: G center point words a frame"},
         {"out1", "grouped features: G*S words of 2D lanes (neighbour channels low, center high)"}},
        {{"urs.index", "values", "a URS index overflowed its width"},
         {"fps.coordinate", "values", "FPS: a coordinate overflowed the distance format"},
         {"fps.center", "values", "FPS: a center coordinate overflowed"},
         {"fps.difference", "values", "FPS: a difference overflowed"},
         {"fps.d2", "values", "FPS: a squared distance overflowed"},
         {"knn.coordinate", "values", "kNN: a coordinate overflowed the distance format"},
         {"knn.center", "values", "kNN: a center coordinate overflowed"},
         {"knn.difference", "values", "kNN: a difference overflowed"},
         {"knn.d2", "values", "kNN: a squared distance overflowed"},
         {"knn.float_swap", "values", "FPS: the float temporary of the swap changed a value"},
         {"feature", "values", "a feature overflowed the output format"},
         {"knn.inf_hazard", "slots", "neighbour slots left unfilled: fewer than K points nearer than INF"}},
        {{"points", "int", "", "N"}, {"groups", "int", "", "G (at most N)"}, {"neighbours", "int", "", "K"},
         {"pes", "int", "", "distance PEs X"}, {"channels", "int", "", "feature channels D"},
         {"point_bits", "int", "8", "coordinate width"}, {"feature_bits", "int", "8", "feature width"},
         {"distance_bits", "int", "32", "distance width"}, {"sampling", "choice (urs|fps)", "urs", "the sampling"}}},
        timing::make_grouper_latency(), resources::make_grouper_resources(), stages::grouper_defines,
        stages::grouper_calibration, stages::grouper_stage_variants(), stages::grouper_hls_stage);
    return d;
}
