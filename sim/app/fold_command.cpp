// `hls4pc-sim fold`: PE/SIMD per MVAU layer, ReLU lanes and kNN PEs for a target throughput
// at the least resource cost within a fraction of the device (sim/dse/fold.hpp,
// docs/fold.md). Writes the folding as a hardware config (`base:` the input config) that
// `estimate --hw` / `run --hw` load. Exit 0 when the target is met, 1 when it is not (the
// fastest folding that fits is still printed and written), 2 on bad input.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/command.hpp"
#include "app/cli_checks.hpp"
#include "app/pipeline_options.hpp"
#include "dse/fold.hpp"
#include "report/resources_report.hpp"
#include "resources/resources.hpp"
#include "session/schedule_calibration.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace hls4pc::app {

namespace {

namespace fs = std::filesystem;

struct FoldCliOptions {
    session::PipelineOptions pipeline;
    double target_sps = 0;
    std::string device;
    double max_util = 0.8;
    std::string out, report;
    bool allow_dsp = false;
    bool keep_ram_style = false;
    int max_steps = 400;
};

std::string num(double v, int decimals = 0) {
    char b[48];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

std::string k(double v) { return resources::count_text(v); }

// The resources of one layer's stages in an evaluated folding: its MVAU, ReLU, max-pool and
// the width converters in front of them.
resources::Resources layer_total(const dse::FoldProblem::Layer& l, const dse::FoldEval& e) {
    std::vector<std::string> names{l.mvau.name, l.mvau.name + ".dwc"};
    if (l.relu) {
        names.push_back(l.relu->name);
        names.push_back(l.relu->name + ".dwc");
    }
    if (l.pool) names.push_back(l.pool->name);
    resources::Resources r;
    for (const auto& s : e.resources.stages)
        if (std::find(names.begin(), names.end(), s.name) != names.end()) r += s.res;
    return r;
}

int run_fold(const FoldCliOptions& o) {
    const session::Pipeline pl = session::load_pipeline(o.pipeline);
    auto model = resources::load_resource_model(o.pipeline.resource_model.empty()
                                                    ? resources::default_resource_model_path()
                                                    : o.pipeline.resource_model);
    const auto devices =
        resources::load_devices(o.pipeline.devices.empty() ? resources::default_devices_path() : o.pipeline.devices);
    const resources::Device device = resources::find_device(devices, o.device.empty() ? pl.hw.device : o.device);
    std::shared_ptr<const io::WeightsFile> weights;
    if (pl.weights) weights = std::make_shared<const io::WeightsFile>(*pl.weights);
    dse::FoldProblem problem(pl.model, pl.hw, model, device, o.max_util, weights);
    dse::FoldOptions fo;
    fo.target_sps = o.target_sps;
    fo.allow_dsp = o.allow_dsp;
    fo.choose_ram_style = !o.keep_ram_style;
    fo.max_steps = o.max_steps;
    const dse::FoldResult r = dse::fold(problem, fo);
    for (const auto& line : r.log) {
        if (line.rfind("  ", 0) == 0) spdlog::debug("fold: {}", line);
        else spdlog::info("fold: {}", line);
    }
    const auto& e = r.eval;

    auto& out = std::cout;
    out << "fold " << pl.model.name << " on " << device.name << " (" << device.part << "), budget "
        << num(o.max_util * 100) << "% of the device, " << num(problem.clock_mhz()) << " MHz\n";
    out << "  target        " << num(r.target_sps, 1) << " samples/s (at most " << r.target_cycles
        << " cycles a frame)\n";
    if (r.nothing_fits) {
        out << "  result        NOTHING FITS  TARGET NOT MET\n";
        out << "  binding       " << r.binding << ": " << r.binding_detail << "\n";
        out << "  closest       " << num(e.samples_per_second, 1) << " samples/s, " << e.cycles_per_frame
            << " cycles a frame (bottleneck " << e.bottleneck << "), over budget (below)\n";
    } else {
        out << "  result        " << num(e.samples_per_second, 1) << " samples/s, " << e.cycles_per_frame
            << " cycles a frame (bottleneck " << e.bottleneck << ")  "
            << (r.target_met ? "TARGET MET" : "TARGET NOT MET") << "\n";
        if (!r.target_met) out << "  binding       " << r.binding << ": " << r.binding_detail << "\n";
    }
    out << "\nlayer             PE  SIMD  ReLU  res  ram              cycles  relu/pool       LUT       FF  BRAM18   DSP\n";
    for (const auto& l : problem.layers()) {
        const auto& c = r.folding.layers.at(l.name);
        const auto res = layer_total(l, e);
        char line[256];
        const int lanes = c.relu_lanes();
        std::snprintf(line, sizeof line, "%-16s %4d %5d %5s  %-4s %-11s %10llu %10s %9s %8s %7s %5s\n", l.name.c_str(),
                      c.pe, c.simd, l.relu ? std::to_string(lanes).c_str() : "-", c.res_type.c_str(),
                      c.ram_style.c_str(), (unsigned long long)problem.mvau_cycles(l, c),
                      l.relu ? std::to_string(problem.relu_cycles(l, c)).c_str() : "-", k(res.lut).c_str(),
                      k(res.ff).c_str(), resources::count_text(res.bram18, true).c_str(), k(res.dsp).c_str());
        out << line;
    }
    {
        resources::Resources g;
        for (const auto& s : e.resources.stages)
            if (s.kind == "grouper") g += s.res;
        char line[256];
        std::snprintf(line, sizeof line, "%-16s %4d %5s %5s  %-4s %-11s %10llu %10s %9s %8s %7s %5s\n", "knn.pes",
                      r.folding.knn_pes, "", "", "", "", (unsigned long long)problem.grouper_cycles(r.folding.knn_pes),
                      "", k(g.lut).c_str(), k(g.ff).c_str(), resources::count_text(g.bram18, true).c_str(), k(g.dsp).c_str());
        out << line;
    }
    const auto& t = e.resources.total;
    const auto& b = problem.budget().limit;
    const auto cap = device.capacity();
    out << "\n            estimate    budget    device   of budget  of device\n";
    const std::pair<const char*, double> rows[][3] = {
        {{"LUT", t.lut}, {"", b.lut}, {"", cap.lut}},
        {{"FF", t.ff}, {"", b.ff}, {"", cap.ff}},
        {{"BRAM18", t.bram18}, {"", b.bram18}, {"", cap.bram18}},
        {{"LUTRAM", t.lutram}, {"", b.lutram}, {"", cap.lutram}},
        {{"DSP", t.dsp}, {"", b.dsp}, {"", cap.dsp}},
    };
    for (const auto& row : rows) {
        const double used = row[0].second, bud = row[1].second, dev = row[2].second;
        char line[160];
        std::snprintf(line, sizeof line, "  %-8s %9s %9s %9s %10s%% %9s%%%s\n", row[0].first, k(used).c_str(),
                      k(bud).c_str(), k(dev).c_str(), bud > 0 ? num(100 * used / bud, 1).c_str() : "-",
                      dev > 0 ? num(100 * used / dev, 1).c_str() : "-", used > bud + 1e-9 ? "  OVER BUDGET" : "");
        out << line;
    }
    out << "  (stages " << k(e.resources.stages_total.lut) << " LUT / "
        << resources::count_text(e.resources.stages_total.bram18, true) << " BRAM18, FIFOs "
        << k(e.resources.fifos_total.lut) << " LUT / " << resources::count_text(e.resources.fifos_total.bram18, true)
        << " BRAM18 at the estimate's FIFO depths (the hw config's, else one frame's occupancy), shell " << k(e.resources.shell.lut) << " LUT)\n";
    out << "  " << r.evaluations << " foldings evaluated\n";

    if (!o.out.empty()) {
        // Relative to the written file's folder where they share a top-level folder (a
        // folded config kept beside its base in a repository stays valid in any clone).
        const std::string out_dir = fs::absolute(o.out).parent_path().string();
        const std::string base = session::config_path(pl.hw.file, out_dir);
        const std::string model_path = o.pipeline.model.empty() ? "" : session::config_path(o.pipeline.model, out_dir);
        write_file_atomically(o.out, [&](std::ostream& f) { f << dse::folded_config_yaml(problem, r, base, model_path); });
        out << "wrote " << o.out << " (estimate --hw " << o.out << ")\n";
    }
    if (!o.report.empty()) {
        nlohmann::json j;
        j["schema"] = "hls4pc-sim/fold/1";
        j["model"] = pl.model.name;
        j["hw"] = pl.hw.file;
        j["target_sps"] = r.target_sps;
        j["target_cycles"] = r.target_cycles;
        j["target_met"] = r.target_met;
        j["nothing_fits"] = r.nothing_fits;
        j["samples_per_second"] = e.samples_per_second;
        j["cycles_per_frame"] = e.cycles_per_frame;
        j["bottleneck"] = e.bottleneck;
        j["binding"] = r.binding;
        j["binding_detail"] = r.binding_detail;
        j["max_util"] = o.max_util;
        j["device"] = report::counts_json(device.capacity());
        j["device"]["name"] = device.name;
        j["device"]["part"] = device.part;
        j["budget"] = report::counts_json(b);
        j["resources"] = {{"total", report::counts_json(t)},
                          {"utilisation", report::fractions_json(e.resources.utilisation)},
                          {"fits_budget", e.fits}, {"cost", e.cost}};
        j["knn_pes"] = r.folding.knn_pes;
        j["layers"] = nlohmann::json::array();
        for (const auto& l : problem.layers()) {
            const auto& c = r.folding.layers.at(l.name);
            auto lj = report::counts_json(layer_total(l, e));
            lj["name"] = l.name;
            lj["pe"] = c.pe;
            lj["simd"] = c.simd;
            lj["relu_simd"] = c.relu_simd;
            lj["res_type"] = c.res_type;
            lj["ram_style"] = c.ram_style;
            lj["cycles"] = problem.mvau_cycles(l, c);
            lj["relu_cycles"] = problem.relu_cycles(l, c);
            j["layers"].push_back(lj);
        }
        j["evaluations"] = r.evaluations;
        j["log"] = r.log;
        if (!o.out.empty()) j["config"] = o.out;
        write_file_atomically(o.report, [&](std::ostream& f) { f << j.dump(2) << "\n"; });
    }
    return r.target_met ? 0 : 1;
}

}  // namespace

void add_fold_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<FoldCliOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "fold", "choose PE/SIMD, ReLU lanes and kNN PEs for a target samples/s within a device budget");
    cmd->add_option("--target-sps", o->target_sps, "target samples (frames) a second")
        ->required()
        ->check(positive_number());
    cmd->add_option("--model", o->pipeline.model, "model topology (default: the hw config's model)");
    cmd->add_option("--hw", o->pipeline.hw, "hardware config to fold (default: hw_config/zc706_pointmlp_lite.yaml)");
    add_schedule_options(cmd, o->pipeline);
    cmd->add_option("--weights", o->pipeline.weights,
                    "a trained model's weights (HDF5): its formats decide where requant stages go, as in `run` "
                    "(default: the hw config's formats)");
    cmd->add_option("--device", o->device, "device name or part (default: the hw config's device)");
    cmd->add_option("--max-util", o->max_util, "fraction of every device resource the folding may use")
        ->check(fraction_up_to_1())
        ->capture_default_str();
    cmd->add_option("--out", o->out, "write the folded hardware config (YAML) here");
    cmd->add_option("--report", o->report, "write the result as JSON here");
    cmd->add_option("--resource-model", o->pipeline.resource_model,
                    "resource coefficients (default hw_config/resource_model.yaml)");
    cmd->add_option("--devices", o->pipeline.devices, "device table (default hw_config/devices.yaml)");
    cmd->add_flag("--allow-dsp", o->allow_dsp,
                  "let fold move a layer's multipliers to DSPs (res_type dsp); default: keep the config's res_type");
    cmd->add_flag("--keep-ram-style", o->keep_ram_style,
                  "keep the config's ram_style per layer; default: fold chooses auto, block or distributed");
    cmd->add_option("--max-steps", o->max_steps, "bottleneck steps at most")->capture_default_str();
    cmd->add_flag("--skip-connections", o->pipeline.skip_connections, "residual adds in every block");
    cmd->callback([o, &run] { run = [o] { return run_fold(*o); }; });
}

}  // namespace hls4pc::app
