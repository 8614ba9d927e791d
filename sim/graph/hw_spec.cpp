#include "graph/hw_spec.hpp"

#include <filesystem>

#include "io/yaml_config.hpp"
#include "util/error.hpp"

namespace hls4pc::graph {

namespace fs = std::filesystem;

namespace {

std::string resolve(const std::string& relative_to_file, const std::string& path) {
    fs::path p(path);
    if (p.is_absolute()) return p.string();
    return (fs::path(relative_to_file).parent_path() / p).lexically_normal().string();
}

std::shared_ptr<const ReportedSchedule> read_report(io::ConfigNode& n) {
    auto r = std::make_shared<ReportedSchedule>();
    constexpr long long kMax = 1000000000000000LL;  // 1e15 cycles: beyond any real report
    r->file = n.text("file");
    r->tool = n.text("tool", "");
    r->version = n.text("version", "");
    r->module = n.text("module");
    if (n.has("latency")) r->latency = (std::uint64_t)n.integer("latency", 0, kMax);
    else n.text("latency", "");
    if (n.has("interval")) r->interval = (std::uint64_t)n.integer("interval", 0, kMax);
    else n.text("interval", "");
    if (auto loops = n.optional_child("loops")) {
        for (auto& l : loops->items()) {
            ReportedLoop x;
            x.name = l.text("name");
            x.trip_count = (std::uint64_t)l.integer("trip_count", 0, kMax);
            x.ii = (std::uint64_t)l.integer("ii", 0, 0, kMax);
            x.iteration_latency = (std::uint64_t)l.integer("iteration_latency", 0, 0, kMax);
            x.latency = (std::uint64_t)l.integer("latency", 0, kMax);
            l.reject_unknown_keys();
            r->loops.push_back(x);
        }
    }
    if (auto c = n.optional_child("cosim")) {
        r->cosim_file = c->text("file");
        if (c->has("latency")) r->cosim_latency = (std::uint64_t)c->integer("latency", 0, kMax);
        else c->text("latency", "");
        if (c->has("interval")) r->cosim_interval = (std::uint64_t)c->integer("interval", 1, kMax);
        else c->text("interval", "");
        c->reject_unknown_keys();
    }
    if (!r->latency && !r->interval && r->loops.empty() && !r->cosim_interval)
        n.fail("latency", "", "at least one of latency, interval, loops or cosim.interval");
    n.reject_unknown_keys();
    return r;
}

ScheduleSource read_schedule(io::ConfigNode& n, const std::string& key, ScheduleSource fallback) {
    const std::string v = n.choice(key, schedule_name(fallback), {"ideal", "as-written", "report"});
    return *parse_schedule(v);
}

LatencyOverride read_latency(io::ConfigNode& n, LatencyOverride l) {
    if (n.has("ii")) {
        const std::string v = n.text("ii");
        l.ii = v == "fold" ? 0 : (int)n.integer("ii", 1, 1 << 20);
    } else {
        n.text("ii", "");
    }
    if (n.has("depth")) l.depth = (int)n.integer("depth", 0, 1 << 24);
    else n.text("depth", "");
    if (n.has("schedule")) l.schedule = read_schedule(n, "schedule", ScheduleSource::AsWritten);
    else n.text("schedule", "");
    if (auto r = n.optional_child("report")) l.report = read_report(*r);
    n.reject_unknown_keys();
    return l;
}

std::optional<fx::Format> optional_format(io::ConfigNode& n, const std::string& key, std::optional<fx::Format> fb) {
    if (!n.has(key)) {
        n.text(key, "");
        return fb;
    }
    return n.format(key, fx::Format{});
}

LayerFolding read_folding(io::ConfigNode& n, LayerFolding f) {
    f.pe = (int)n.integer("pe", f.pe, 1, 65536);
    f.simd = (int)n.integer("simd", f.simd, 1, 65536);
    f.relu_simd = (int)n.integer("relu_simd", f.relu_simd, 0, 65536);
    f.res_type = n.choice("res_type", f.res_type, {"lut", "dsp"});
    f.ram_style = n.choice("ram_style", f.ram_style, {"auto", "block", "distributed"});
    if (auto fm = n.optional_child("formats")) {
        f.formats.input = optional_format(*fm, "input", f.formats.input);
        f.formats.weight = optional_format(*fm, "weight", f.formats.weight);
        f.formats.bias = optional_format(*fm, "bias", f.formats.bias);
        f.formats.mul = optional_format(*fm, "mul", f.formats.mul);
        f.formats.acc = optional_format(*fm, "acc", f.formats.acc);
        f.formats.output = optional_format(*fm, "output", f.formats.output);
        fm->reject_unknown_keys();
    }
    n.reject_unknown_keys();
    return f;
}

void read_into(const std::string& path, HwSpec& h, int depth) {
    if (depth > 8) throw InputError(path + ": field 'base': more than 8 nested base configs (a cycle?)");
    io::ConfigNode root = io::ConfigNode::load(path);
    if (root.has("base")) read_into(resolve(path, root.text("base")), h, depth + 1);
    else root.text("base", "");
    h.file = path;
    h.name = root.text("name", h.name.empty() ? fs::path(path).stem().string() : h.name);
    h.device = root.text("device", h.device);
    h.clock_mhz = root.number("clock_mhz", h.clock_mhz, 1.0, 2000.0);
    if (root.has("model")) h.model = resolve(path, root.text("model"));
    else root.text("model", "");

    if (auto f = root.optional_child("formats")) {
        h.point = f->format("point", h.point);
        h.activation = f->format("activation", h.activation);
        h.weight = f->format("weight", h.weight);
        h.bias = f->format("bias", h.bias);
        h.score = f->format("score", h.score);
        if (f->has("mul") && f->text("mul") == "exact") h.mul.reset();
        else h.mul = optional_format(*f, "mul", h.mul);
        h.acc_width = (int)f->integer("acc_width", h.acc_width, 2, 64);
        h.label_bits = (int)f->integer("label_bits", h.label_bits, 1, 32);
        f->reject_unknown_keys();
    }
    if (auto k = root.optional_child("knn")) {
        h.knn_pes = (int)k->integer("pes", h.knn_pes, 1, 4096);
        h.knn_res_type = k->choice("res_type", h.knn_res_type, {"lut", "dsp"});
        h.distance = k->format("distance", h.distance);
        h.distance_inf = k->number("inf", h.distance_inf, 0.0, 1e300);
        k->reject_unknown_keys();
    }
    if (auto l = root.optional_child("lfsr")) {
        h.lfsr.SEED_WIDTH = (int)l->integer("seed_width", h.lfsr.SEED_WIDTH, 1, 64);
        h.lfsr.seed = (std::uint64_t)l->integer("seed", (long long)h.lfsr.seed, 0, (1LL << 62));
        if (l->has("taps")) {
            h.lfsr.taps.clear();
            for (long long t : l->integers("taps", 0, 63)) h.lfsr.taps.push_back((int)t);
        } else {
            l->text("taps", "");
        }
        l->reject_unknown_keys();
        try {
            h.lfsr.validate();
        } catch (const InputError& e) {
            throw InputError(l->where() + ": " + e.what());
        }
    }
    {
        const std::string mode = root.choice("library", library_mode_name(h.library), {"requant", "strict", "any"});
        h.library = mode == "strict" ? LibraryMode::Strict : mode == "any" ? LibraryMode::Any : LibraryMode::Requant;
    }
    if (auto f = root.optional_child("fifo")) {
        if (f->has("default_depth")) {
            const std::string v = f->text("default_depth");
            if (v == "auto") h.fifo_default_depth.reset();
            else h.fifo_default_depth = (int)f->integer("default_depth", 1, 1 << 26);
        } else {
            f->text("default_depth", "");
        }
        if (auto d = f->optional_child("depths")) {
            for (const auto& k : d->keys()) h.fifo_depths[k] = (int)d->integer(k, 1, 1 << 26);
            d->reject_unknown_keys();
        }
        f->reject_unknown_keys();
    }
    if (auto layers = root.optional_child("layers")) {
        for (const auto& k : layers->keys()) {
            auto n = layers->child(k);
            LayerFolding base = h.layers.count(k) ? h.layers[k] : LayerFolding{};
            h.layers[k] = read_folding(n, base);
        }
    }
    if (root.has("latency_defaults")) {
        io::ConfigNode d = io::ConfigNode::load(resolve(path, root.text("latency_defaults")));
        for (const auto& k : d.keys()) {
            auto n = d.child(k);
            h.latency_defaults[k] = read_latency(n, LatencyOverride{});
        }
    } else {
        root.text("latency_defaults", "");
    }
    if (root.has("schedule")) h.schedule = read_schedule(root, "schedule", h.schedule);
    else root.text("schedule", "");
    h.hls_tool = *parse_tool(root.choice("hls_tool", tool_name(h.hls_tool), {"vivado-hls-2019.2", "vitis-hls-2022.2"}));
    if (root.has("operator_latency")) h.operator_latency = load_operator_latency(resolve(path, root.text("operator_latency")));
    else root.text("operator_latency", "");
    if (auto lat = root.optional_child("latency")) {
        for (const auto& k : lat->keys()) {
            // The source is no HLS loop a synthesis report could time: it models the input
            // DMA, one point word a cycle; accepting an override would silently ignore it.
            if (k == "source")
                lat->fail(k, lat->value_text(k),
                          "no 'source' entry: not supported, the source streams one point word a cycle "
                          "(docs/pipeline.md) and latency comes from the models (docs/estimate.md); set ii/depth "
                          "overrides of a stage kind or a stage instead");
            auto n = lat->child(k);
            h.latency[k] = read_latency(n, h.latency.count(k) ? h.latency[k] : LatencyOverride{});
        }
    }
    if (auto pub = root.optional_child("published")) {
        for (const auto& k : pub->keys()) {
            if (k == "bram")
                pub->fail(k, k, "bram18 or bram36: say which block RAM unit the figure counts (RAMB18 or RAMB36)");
            if (k != "lut" && k != "ff" && k != "bram18" && k != "bram36" && k != "dsp" && k != "samples_per_second" &&
                k != "gops")
                pub->fail(k, k, "one of lut, ff, bram18, bram36, dsp, samples_per_second, gops");
            h.published[k] = pub->number(k, 0, 0, 1e12);
        }
    }
    if (auto e = root.optional_child("expect_model")) {
        if (e->has("points")) h.expect_points = (int)e->integer("points", 1, 65536);
        else e->text("points", "");
        if (e->has("neighbours")) h.expect_neighbours = (int)e->integer("neighbours", 1, 65536);
        else e->text("neighbours", "");
        if (e->has("groups")) {
            h.expect_groups.clear();
            for (long long g : e->integers("groups", 1, 65536)) h.expect_groups.push_back((int)g);
        } else {
            e->text("groups", "");
        }
        e->reject_unknown_keys();
    }
    root.reject_unknown_keys();
}

}  // namespace

const char* library_mode_name(LibraryMode m) {
    switch (m) {
        case LibraryMode::Requant: return "requant";
        case LibraryMode::Strict: return "strict";
        case LibraryMode::Any: return "any";
    }
    return "?";
}

const LayerFolding& HwSpec::folding(const std::string& layer) const {
    auto it = layers.find(layer);
    if (it != layers.end()) return it->second;
    it = layers.find("default");
    if (it != layers.end()) return it->second;
    throw InputError(file + ": field 'layers': no entry for layer '" + layer + "' and no 'default' entry");
}

void LatencyOverride::apply_to(LatencyParams& l) const {
    if (ii) {
        l.ii_fold = *ii == 0;
        l.ii = *ii == 0 ? 1 : *ii;
    }
    if (depth) l.depth = *depth;
    if (schedule) l.schedule = *schedule;
    if (report) l.report = report;
}

void HwSpec::force_schedule(std::optional<ScheduleSource> s, std::optional<HlsTool> t) {
    if (t) hls_tool = *t;
    if (!s) return;
    schedule = *s;
    report_fallback = *s == ScheduleSource::Report;
    for (auto& kv : latency) kv.second.schedule.reset();
}

LatencyParams HwSpec::latency_for(const std::string& kind, const std::string& stage) const {
    LatencyParams l;
    if (auto it = latency_defaults.find(kind); it != latency_defaults.end()) it->second.apply_to(l);
    if (auto it = latency.find(kind); it != latency.end()) it->second.apply_to(l);
    l.schedule = schedule;
    l.tool = hls_tool;
    l.clock_mhz = clock_mhz;
    l.ops = operator_latency;
    if (auto it = latency.find(kind); it != latency.end()) it->second.apply_to(l);
    if (auto it = latency.find(stage); it != latency.end()) it->second.apply_to(l);
    if (l.schedule == ScheduleSource::Report && !l.report && report_fallback) {
        l.schedule = ScheduleSource::AsWritten;
        l.report_missing = true;
    }
    if (l.schedule == ScheduleSource::Report && !l.report)
        throw InputError(file + ": field 'latency." + stage + "': schedule 'report' but no report for stage '" +
                         stage + "' (expected a `report:` entry, as `hls4pc-sim calibrate --csynth DIR --write-hw` writes)");
    return l;
}

HwSpec load_hw_spec(const std::string& path) {
    HwSpec h;
    h.point = fx::Format::parse("ap_fixed<8,2,AP_RND_CONV,AP_SAT>");
    h.activation = fx::Format::parse("ap_fixed<8,3,AP_RND_ZERO,AP_WRAP>");
    h.weight = fx::Format::parse("ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>");
    h.bias = fx::Format::parse("ap_fixed<8,3,AP_RND_ZERO,AP_WRAP>");
    h.score = h.activation;
    h.distance = fx::Format::parse("ap_fixed<32,22>");
    h.model = default_model_path();
    read_into(path, h, 0);
    if (!h.operator_latency) h.operator_latency = load_operator_latency(default_operator_latency_path());
    return h;
}

std::string default_model_path() { return std::string(HLS4PC_SOURCE_DIR) + "/models/pointmlp_lite.yaml"; }
std::string default_hw_path() { return std::string(HLS4PC_SOURCE_DIR) + "/hw_config/zc706_pointmlp_lite.yaml"; }

}  // namespace hls4pc::graph
