// Label select (LabelSelect_Batch): kernels/label_select.hpp, timing/label_select.cpp, resources/label_select.cpp, docs/stages/label_select.md.
#include "kernels/label_select.hpp"
#include "stages/descriptor_support.hpp"

namespace hls4pc::stages {
namespace {

class LabelSelectKernel final : public functional::StageKernel {
public:
    explicit LabelSelectKernel(const graph::StageNode& n) : cfg_(std::get<kernels::LabelSelectConfig>(n.config)) {}
    void run(const std::array<const kernels::Frame*, 2>& in, std::array<kernels::Frame, 2>& out,
             functional::StageCounters&) override {
        out[0] = kernels::label_select(cfg_, *in[0]);
    }

private:
    kernels::LabelSelectConfig cfg_;
};

void label_select_defines(hls::Defines& d, const graph::StageNode& s) {
    const auto& c = std::get<kernels::LabelSelectConfig>(s.config);
    d.add("NUM_CLASSES", c.num_classes);
    d.add("PE", c.pe);
    d.add("NUM_TOP", c.num_top);
    d.add("LABEL_BITS", c.label_bits);
    d.format("INPUT", c.input);
}

graph::StageNode label_select_calibration(io::ConfigNode& p) {
    kernels::LabelSelectConfig c;
    c.num_classes = calibration_int(p, "classes");
    c.pe = calibration_int(p, "pe");
    c.num_top = calibration_int(p, "top", 1);
    c.input = calibration_format(calibration_int(p, "bits", 8));
    c.label_bits = calibration_int(p, "label_bits", 8);
    c.validate(p.file());
    graph::StageNode n;
    n.config = c;
    return n;
}

StageOutputs run_label_select(StageParams& p, const StagePaths& paths) {
    kernels::LabelSelectConfig cfg;
    cfg.num_classes = p.integer("NumClasses");
    cfg.pe = p.integer("PECount");
    cfg.num_top = p.integer("NumTop", 1);
    cfg.input = p.format("Input", kRndZero, kWrap);
    cfg.label_bits = p.integer("OutputPrecision", 8);
    p.reject_unknown_keys();
    require_positive(p, "PECount", cfg.pe);
    p.require_divides("PECount", cfg.pe, "NumClasses", cfg.num_classes);
    cfg.validate();
    StageOutputs r;
    const Frame in = read_frames(paths.in, cfg.pe, cfg.input, (std::size_t)cfg.words_in(), "NumClasses/PECount words",
                                 &r.frames);
    r.out = kernels::pack(kernels::label_select(cfg, in), 1, cfg.output_format());
    return r;
}

const std::vector<StageCommandVariant> label_select_commands = {
    {"default", "top-NumTop labels of each score vector (FINN LabelSelect)", false, false, false, run_label_select,
     true, {"label-select"}},
};

// Glue: FINN's LabelSelect_Batch (hls4pc_glue::label_select).
void label_select_hls_stage(hls::StageEmitter& e, const graph::StageNode& s) {
    const auto& c = std::get<kernels::LabelSelectConfig>(s.config);
    if (e.out_bits(0) != c.label_bits)
        throw InputError("export-hls --project: stage '" + s.name + "': labels leave " + std::to_string(e.out_bits(0)) +
                         " bits a word; the glue writes one " + std::to_string(c.label_bits) + "-bit label a word");
    e.line("hls4pc_glue::label_select<" + std::to_string(s.pixels_in) + ", " + std::to_string(c.num_classes) + ", " +
           std::to_string(c.pe) + ", " + std::to_string(c.num_top) + ", " + c.input.str() + ", " +
           std::to_string(c.input.width) + ", " + (c.input.is_signed ? "true" : "false") + ", " +
           std::to_string(c.label_bits) + ">(in0, out0);");
}

}  // namespace
}  // namespace hls4pc::stages

template <>
const hls4pc::graph::StageKindDescriptor& hls4pc::graph::descriptor_of<hls4pc::kernels::LabelSelectConfig>() {
    using namespace hls4pc;
    static const StageKindDescriptor d = stages::describe<stages::LabelSelectKernel>(
        {
        "label_select",
        "the top-NumTop labels of each score vector (ties: the lower label)",
        "LabelSelect_Batch (FINN)",
        "docs/stages/label_select.md",
        {"labelselect"},
        {{"NumClasses", "int", "", "scores a vector"},
         {"PECount", "int", "", "lanes a word; divides NumClasses"},
         {"NumTop", "int", "1", "labels a vector"},
         stages::format_param("Input", "", "the scores"),
         {"OutputPrecision", "int", "8", "label bits (ap_uint); must hold NumClasses-1"}},
        {{"in0", "PE lanes of scores a word, NumClasses/PE words a vector"}},
        {{"out0", "one label (ap_uint<OutputPrecision>) a word, NumTop words a vector"}},
        {},
        {{"classes", "int", "", "scores a vector"}, {"pe", "int", "", "lanes a word"}, {"top", "int", "1", "labels a vector"},
         {"bits", "int", "8", "score width"}, {"label_bits", "int", "8", "label width"}}},
        timing::make_label_select_latency(), resources::make_label_select_resources(), stages::label_select_defines,
        stages::label_select_calibration, stages::label_select_commands, stages::label_select_hls_stage);
    return d;
}
