#include "kernels/grouper.hpp"

#include <algorithm>
#include <cctype>

#include "kernels/arith_common.hpp"
#include "util/ascii.hpp"
#include "util/error.hpp"

namespace hls4pc::kernels {

std::string_view to_string(Sampling s) { return s == Sampling::URS ? "urs" : "fps"; }

Sampling parse_sampling(std::string_view text) {
    const std::string t = ascii_lower(text);
    if (t == "urs") return Sampling::URS;
    if (t == "fps") return Sampling::FPS;
    throw InputError("sampling '" + std::string(text) + "' is unknown, expected urs or fps");
}

OverflowCounts SamplingKnnCounters::overflows() const {
    OverflowCounts out;
    out.push_back({"urs.index", urs.index});
    fps.append_to(out, "fps.");
    knn.distance.append_to(out, "knn.");
    out.push_back({"knn.float_swap", knn.float_swap});
    out.push_back({"feature", feature});
    return out;
}

namespace {

UrsConfig urs_config(int n, int npoint, const LfsrConfig& lfsr) {
    UrsConfig u;
    u.MAX_N = n;
    u.MAX_NPOINT = npoint;
    u.INDEX_WIDTH = 16;  // ap_uint<16> idx_array in the library's grouper / urs_knn
    u.lfsr = lfsr;
    u.steps = UrsSteps::AllButLast;
    return u;
}

FpsConfig fps_config(int wl, int iwl, int n, int npoint, int pes, int init, const DistanceConfig& d) {
    FpsConfig f;
    f.WL = wl;
    f.IWL = iwl;
    f.N = n;
    f.NPOINT = npoint;
    f.UF = pes;
    f.init_farthest = init;
    f.distance = d;
    f.distance.centroid_in_point_format = false;  // cx = (acc_t)sampled.x
    return f;
}

KnnConfig knn_config(int n, int k, int pes, KnnSort sort, const DistanceConfig& d, bool float_swap) {
    KnnConfig c;
    c.N = n;
    c.K = k;
    c.PEs = pes;
    c.sort = sort;
    c.distance = d;
    c.distance.centroid_in_point_format = false;
    c.float_swap = float_swap;
    return c;
}

std::vector<std::int64_t> sample(Sampling sampling, Lfsr& lfsr, const UrsConfig& u, const FpsConfig& f,
                                 const Frame& points, SamplingKnnCounters& c) {
    if (sampling == Sampling::URS) {
        lfsr.start_frame();
        return urs_sample(u, lfsr, &c.urs);
    }
    return fps_sample(f, points, &c.fps);
}

}  // namespace

// ---- SampleKnn -----------------------------------------------------------------------------

void SampleKnnConfig::validate() const {
    (void)point();
    if (NPOINT < 0 || NPOINT > N)
        throw InputError("NPOINT " + std::to_string(NPOINT) + " is out of range, expected 0..N (" +
                         std::to_string(N) + ")");
    knn_config(N, K, PEs, sort, distance, false).validate();
    if (sampling == Sampling::URS) urs_config(N, NPOINT, lfsr).validate();
    else fps_config(WL, IWL, N, NPOINT, PEs, init_farthest, distance).validate();
}

std::string SampleKnnConfig::kind() const {
    return std::string(to_string(sampling)) + "-knn-" + std::string(to_string(sort));
}

SampleKnnKernel::SampleKnnKernel(const SampleKnnConfig& config)
    : config_(config), lfsr_((config.validate(), config.lfsr)) {}

SampleKnnResult SampleKnnKernel::run_frame(const Frame& points) {
    const SampleKnnConfig& c = config_;
    detail::check_points(points, c.N, c.point(), c.kind() + " input");
    SampleKnnResult r;
    r.sampled = sample(c.sampling, lfsr_, urs_config(c.N, c.NPOINT, c.lfsr),
                       fps_config(c.WL, c.IWL, c.N, c.NPOINT, c.PEs, c.init_farthest, c.distance), points,
                       r.counters);
    r.neighbours = knn_neighbours(knn_config(c.N, c.K, c.PEs, c.sort, c.distance, false), c.point(), points,
                                  r.sampled, &r.counters.knn);
    r.grouped = gather_points(points, r.neighbours);
    return r;
}

// ---- Grouper -------------------------------------------------------------------------------

void GrouperConfig::validate() const {
    (void)point();
    if (G < 0 || G > N)
        throw InputError("G " + std::to_string(G) + " is out of range, expected 0..N (" + std::to_string(N) + ")");
    if (D < 1) throw InputError("D " + std::to_string(D) + " must be a positive integer");
    if (S < 1 || S > N)
        throw InputError("S " + std::to_string(S) + " is out of range, expected 1..N (" + std::to_string(N) + ")");
    knn_config(N, S, PEs, sort, distance, false).validate();  // N, S (as K), PEs, distance
    if (sampling == Sampling::URS) urs_config(N, G, lfsr).validate();
    else fps_config(WL, IWL, N, G, PEs, init_farthest, distance).validate();
}

std::string GrouperConfig::kind() const { return "grouper-" + std::string(to_string(sampling)); }

GrouperKernel::GrouperKernel(const GrouperConfig& config) : config_(config), lfsr_((config.validate(), config.lfsr)) {}

GrouperResult GrouperKernel::run_frame(const Frame& points, const Frame& features) {
    GrouperResult r;
    run_frame(points, features, r);
    return r;
}

void GrouperKernel::run_frame(const Frame& points, const Frame& features, GrouperResult& r) {
    const GrouperConfig& c = config_;
    detail::check_points(points, c.N, c.point(), c.kind() + " point input");
    if (features.size() != (std::size_t)c.N * (std::size_t)c.D)
        throw InputError(c.kind() + " feature input: got " + std::to_string(features.size()) +
                         " raws, expected N*D = " + std::to_string((long long)c.N * c.D));
    // A vectorised pass first, the message loop only when a raw is bad.
    const bool bad = !raws_within(features.data(), features.size(), c.feature.min_raw(), c.feature.max_raw());
    for (std::size_t j = 0; bad && j < features.size(); ++j)
        if (!c.feature.contains(features[j]))
            throw InputError(c.kind() + " feature input: point " + std::to_string(j / (std::size_t)c.D) +
                             " channel " + std::to_string(j % (std::size_t)c.D) + " raw " +
                             std::to_string(features[j]) + " is not a raw of " + c.feature.str());
    r.counters = SamplingKnnCounters{};
    r.sampled = sample(c.sampling, lfsr_, urs_config(c.N, c.G, c.lfsr),
                       fps_config(c.WL, c.IWL, c.N, c.G, c.PEs, c.init_farthest, c.distance), points, r.counters);
    const bool float_swap = c.sampling == Sampling::FPS && c.fps_float_swap;
    r.neighbours = knn_neighbours(knn_config(c.N, c.S, c.PEs, c.sort, c.distance, float_swap), c.point(), points,
                                  r.sampled, &r.counters.knn);
    r.new_xyz = gather_points(points, r.sampled);

    const std::size_t d = (std::size_t)c.D;
    const fx::Format out_fmt = c.output_format();
    const bool convert = c.output_feature.has_value() && *c.output_feature != c.feature;
    r.new_points.resize((std::size_t)c.G * (std::size_t)c.S * 2 * d);
    std::int64_t* o = r.new_points.data();
    for (int g = 0; g < c.G; ++g) {
        const std::int64_t* center = features.data() + (std::size_t)r.sampled[(std::size_t)g] * d;
        for (int k = 0; k < c.S; ++k) {
            const std::int64_t* nb =
                features.data() + (std::size_t)r.neighbours[(std::size_t)g * (std::size_t)c.S + (std::size_t)k] * d;
            std::copy(nb, nb + d, o);
            std::copy(center, center + d, o + d);
            o += 2 * d;
        }
    }
    if (convert)
        for (auto& v : r.new_points) v = fx::convert(v, c.feature, out_fmt, &r.counters.feature);
}

}  // namespace hls4pc::kernels
