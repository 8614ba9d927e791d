// The grouper's `stage` variants: urs and fps (the whole grouper), urs-sampling,
// fps-sampling, {urs,fps}-knn-{selection,insertion}. Keys are the library's template
// parameters plus a few optional keys of our own (docs/stage-command.md).
#include <algorithm>

#include "stages/grouper_command.hpp"
#include "kernels/fps.hpp"
#include "kernels/grouper.hpp"
#include "kernels/knn.hpp"
#include "kernels/urs.hpp"
#include "util/error.hpp"

namespace hls4pc::stages {

namespace {

using kernels::Frame;

const fx::Format kIndexFormat = fx::Format::make(16, 16, false);  // the library's ap_uint<16> indices

// Optional LFSR keys of our own; SEED_WIDTH is the library's.
kernels::LfsrConfig read_lfsr(StageParams& p) {
    kernels::LfsrConfig l;
    l.SEED_WIDTH = p.integer("SEED_WIDTH", l.SEED_WIDTH);
    const int seed = p.integer("Seed", (int)l.seed);
    if (seed < 0) p.fail("Seed", std::to_string(seed), "a non-negative LFSR seed");
    l.seed = (std::uint64_t)seed;
    const std::string reset = p.text("LfsrReset", "per_frame");
    try {
        l.reset = kernels::parse_lfsr_reset(reset);
    } catch (const InputError&) {
        p.fail("LfsrReset", reset, "per_frame or free_running");
    }
    try {
        l.validate();
    } catch (const InputError& e) {
        throw InputError(p.file() + ": LFSR keys: " + e.what());
    }
    return l;
}

// "DistanceFormat": an ap_fixed spelling or "double"; "DistanceINF": the INF value.
kernels::DistanceConfig read_distance(StageParams& p, kernels::DistanceConfig d) {
    const std::string text = p.text("DistanceFormat", "");
    if (text == "double") {
        d = kernels::DistanceConfig::double_precision(d.INF_max_raw, d.INF);
    } else if (!text.empty()) {
        try {
            d.format = fx::Format::parse(text);
        } catch (const InputError& e) {
            p.fail("DistanceFormat", text, std::string("an ap_fixed format or \"double\": ") + e.what());
        }
    }
    if (p.has("DistanceINF")) {
        d.INF = p.number("DistanceINF", d.INF);
        d.INF_max_raw = false;
    } else {
        p.number("DistanceINF", 0);
    }
    try {
        d.validate("distance");
    } catch (const InputError& e) {
        throw InputError(p.file() + ": DistanceFormat/DistanceINF: " + e.what());
    }
    return d;
}

// Reads N points a frame (one word of 3 coordinates each) and returns the frame count.
Frame read_points(const std::string& path, const fx::Format& point, int n, std::size_t* frames) {
    const Frame values = read_stream(path, 3, point);
    *frames = whole_frames(path, values.size() / 3, (std::size_t)n, "N point words");
    return values;
}

Frame slice(const Frame& all, std::size_t frame, std::size_t per_frame) {
    return Frame(all.begin() + (std::ptrdiff_t)(frame * per_frame), all.begin() + (std::ptrdiff_t)((frame + 1) * per_frame));
}

void validated(const std::string& file, const std::function<void()>& validate) {
    try {
        validate();
    } catch (const InputError& e) {
        throw InputError(file + ": " + e.what());
    }
}

StageOutputs run_urs(StageParams& p, const StagePaths& paths) {
    kernels::UrsConfig cfg;
    cfg.MAX_N = p.integer("MAX_N");
    cfg.MAX_NPOINT = p.integer("MAX_NPOINT");
    cfg.INDEX_WIDTH = p.integer("INDEX_WIDTH", cfg.INDEX_WIDTH);
    cfg.lfsr = read_lfsr(p);
    const int frames = p.integer("Frames", 1);
    p.reject_unknown_keys();
    if (frames < 1 || (long long)frames * std::max(cfg.MAX_NPOINT, 1) > (1LL << 26))
        p.fail("Frames", std::to_string(frames), "at least 1, with Frames x MAX_NPOINT at most 2^26 output words");
    validated(p.file(), [&] { cfg.validate(); });
    kernels::UrsKernel kernel(cfg);
    Frame out;
    StageOutputs r;
    for (int f = 0; f < frames; ++f) {
        kernels::UrsCounters c;
        const Frame idx = kernel.run_frame(&c);
        out.insert(out.end(), idx.begin(), idx.end());
        accumulate(r.overflows, c.overflows());
    }
    r.frames = (std::size_t)frames;
    r.out = kernels::pack(out, 1, cfg.index_format());
    return r;
}

StageOutputs run_fps(StageParams& p, const StagePaths& paths) {
    kernels::FpsConfig cfg;
    cfg.WL = p.integer("WL");
    cfg.IWL = p.integer("IWL");
    cfg.N = p.integer("N");
    cfg.NPOINT = p.integer("NPOINT");
    cfg.UF = p.integer("UF", cfg.UF);
    cfg.init_farthest = p.integer("init_farthest", cfg.init_farthest);
    cfg.distance = read_distance(p, cfg.distance);
    p.reject_unknown_keys();
    validated(p.file(), [&] { cfg.validate(); });
    StageOutputs r;
    const Frame points = read_points(paths.in, cfg.point(), cfg.N, &r.frames);
    Frame out;
    for (std::size_t f = 0; f < r.frames; ++f) {
        kernels::FpsCounters c;
        const auto idx = kernels::fps_sample(cfg, slice(points, f, (std::size_t)cfg.N * 3), &c);
        out.insert(out.end(), idx.begin(), idx.end());
        accumulate(r.overflows, kernels::overflows_of(c));
    }
    r.out = kernels::pack(out, 1, kIndexFormat);
    return r;
}

StageOutputs run_sample_knn(StageParams& p, const StagePaths& paths, kernels::Sampling sampling,
                            kernels::KnnSort sort) {
    kernels::SampleKnnConfig cfg;
    cfg.sampling = sampling;
    cfg.sort = sort;
    cfg.WL = p.integer("WL");
    cfg.IWL = p.integer("IWL");
    cfg.N = p.integer("N");
    cfg.NPOINT = p.integer("NPOINT");
    cfg.K = p.integer("K");
    cfg.PEs = p.integer("PEs", cfg.PEs);
    if (sampling == kernels::Sampling::URS)
        cfg.lfsr = read_lfsr(p);
    else
        cfg.init_farthest = p.integer("init_farthest", cfg.init_farthest);
    cfg.distance = read_distance(p, cfg.distance);
    p.reject_unknown_keys();
    validated(p.file(), [&] { cfg.validate(); });
    kernels::SampleKnnKernel kernel(cfg);
    StageOutputs r;
    const Frame points = read_points(paths.in, cfg.point(), cfg.N, &r.frames);
    Frame out;
    for (std::size_t f = 0; f < r.frames; ++f) {
        const kernels::SampleKnnResult res = kernel.run_frame(slice(points, f, (std::size_t)cfg.N * 3));
        out.insert(out.end(), res.grouped.begin(), res.grouped.end());
        accumulate(r.overflows, res.counters.overflows());
        accumulate(r.overflows, res.counters.hazards());
    }
    r.out = kernels::pack(out, 3, cfg.point());
    return r;
}

StageOutputs run_grouper(StageParams& p, const StagePaths& paths, kernels::Sampling sampling) {
    kernels::GrouperConfig cfg;
    cfg.sampling = sampling;
    cfg.WL = p.integer("WL");
    cfg.IWL = p.integer("IWL");
    cfg.N = p.integer("N");
    cfg.G = p.integer("G");
    cfg.S = p.integer("S");
    cfg.PEs = p.integer("PEs", cfg.PEs);
    cfg.D = p.integer("D");
    if (sampling == kernels::Sampling::URS)
        cfg.lfsr = read_lfsr(p);
    else
        cfg.init_farthest = p.integer("init_farthest", cfg.init_farthest);
    const std::string sort = p.text("KnnSort", "selection");
    try {
        cfg.sort = kernels::parse_knn_sort(sort);
    } catch (const InputError&) {
        p.fail("KnnSort", sort, "selection or insertion");
    }
    fx::Format library_feature = cfg.feature;
    library_feature.quant = fx::Quant::TRN;
    cfg.feature = p.format_or("Feature", library_feature);
    if (p.has("OutputFeaturePrecision") || p.has("OutputFeatureIntPrecision"))
        cfg.output_feature = p.format_or("OutputFeature", cfg.feature);
    else
        p.format_or("OutputFeature", cfg.feature);  // marks the optional keys as known
    cfg.distance = read_distance(p, cfg.distance);
    cfg.fps_float_swap = p.boolean("FpsFloatSwap", cfg.fps_float_swap);
    p.reject_unknown_keys();
    validated(p.file(), [&] { cfg.validate(); });
    kernels::GrouperKernel kernel(cfg);
    StageOutputs r;
    const Frame points = read_points(paths.in, cfg.point(), cfg.N, &r.frames);
    const Frame features = read_stream(paths.in2, cfg.D, cfg.feature);
    const std::size_t feature_frames =
        whole_frames(paths.in2, features.size() / (std::size_t)cfg.D, (std::size_t)cfg.N, "N feature words of D lanes");
    if (feature_frames != r.frames)
        throw InputError(paths.in2 + ": " + std::to_string(feature_frames) + " frames of features, but " + paths.in +
                         " has " + std::to_string(r.frames) + " frames of points");
    Frame grouped, centers;
    for (std::size_t f = 0; f < r.frames; ++f) {
        const kernels::GrouperResult res = kernel.run_frame(slice(points, f, (std::size_t)cfg.N * 3),
                                                            slice(features, f, (std::size_t)cfg.N * cfg.D));
        grouped.insert(grouped.end(), res.new_points.begin(), res.new_points.end());
        centers.insert(centers.end(), res.new_xyz.begin(), res.new_xyz.end());
        accumulate(r.overflows, res.counters.overflows());
        accumulate(r.overflows, res.counters.hazards());
    }
    r.out = kernels::pack(grouped, 2 * cfg.D, cfg.output_format());
    r.out2 = kernels::pack(centers, 3, cfg.point());
    return r;
}


StageRun sample_knn(kernels::Sampling sampling, kernels::KnnSort sort) {
    return [sampling, sort](StageParams& p, const StagePaths& s) { return run_sample_knn(p, s, sampling, sort); };
}
StageRun whole_grouper(kernels::Sampling sampling) {
    return [sampling](StageParams& p, const StagePaths& s) { return run_grouper(p, s, sampling); };
}

using kernels::KnnSort;
using kernels::Sampling;
const char* const kSampleKnn = "sampling + kNN: NPOINT*K grouped neighbour point words a frame";
const std::vector<StageCommandVariant> kVariants = {
    {"urs", "URS + kNN + [neighbour, center] features (--in2 features, --out2 new xyz)", true, false, true,
     whole_grouper(Sampling::URS), true, {"grouper-urs"}},
    {"fps", "FPS + kNN + [neighbour, center] features (--in2 features, --out2 new xyz)", true, false, true,
     whole_grouper(Sampling::FPS), true, {"grouper-fps"}},
    {"urs-sampling", "uniform random sampling by LFSR (MAX_NPOINT index words a frame; no input)", false, false,
     false, run_urs, false, {"urs"}},
    {"fps-sampling", "farthest point sampling (N point words in, NPOINT index words out)", false, false, false,
     run_fps, true, {"fps"}},
    {"urs-knn-selection", kSampleKnn, false, false, false, sample_knn(Sampling::URS, KnnSort::Selection), true,
     {"urs-knn-selection"}},
    {"urs-knn-insertion", kSampleKnn, false, false, false, sample_knn(Sampling::URS, KnnSort::Insertion), true,
     {"urs-knn-insertion"}},
    {"fps-knn-selection", kSampleKnn, false, false, false, sample_knn(Sampling::FPS, KnnSort::Selection), true,
     {"fps-knn-selection"}},
    {"fps-knn-insertion", kSampleKnn, false, false, false, sample_knn(Sampling::FPS, KnnSort::Insertion), true,
     {"fps-knn-insertion"}},
};

}  // namespace

const std::vector<StageCommandVariant>& grouper_stage_variants() { return kVariants; }

}  // namespace hls4pc::stages
