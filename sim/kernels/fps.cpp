#include "kernels/fps.hpp"

#include <cstdlib>

#include "util/error.hpp"

namespace hls4pc::kernels {

void FpsConfig::validate() const {
    const fx::Format pt = point();  // throws for bad WL/IWL
    (void)pt;
    if (N < 1 || N > 65536) throw InputError("N " + std::to_string(N) + " is out of range, expected 1..65536");
    if (NPOINT < 0) throw InputError("NPOINT " + std::to_string(NPOINT) + " must not be negative");
    if (UF < 1) throw InputError("UF " + std::to_string(UF) + " must be a positive integer");
    if (init_farthest < 0 || init_farthest >= N)
        throw InputError("init_farthest " + std::to_string(init_farthest) + " is out of range, expected 0..N-1 (" +
                         std::to_string(N - 1) + ")");
    distance.validate("fps distance");
    if (!distance.use_double && distance.centroid_in_point_format &&
        std::abs(distance.format.frac_bits() - pt.frac_bits()) > 60)
        throw InputError("fps: the point format " + pt.str() + " and the distance format " + distance.format.str() +
                         " have binary points more than 60 bits apart");
}

namespace {

template <class D>
std::vector<std::int64_t> run(const FpsConfig& cfg, const Frame& points, DistanceCounts& counts) {
    detail::DistanceUnit<D> unit(cfg.distance, cfg.point(), points, cfg.N);
    std::vector<D> dist((std::size_t)cfg.N, unit.inf());
    const D minus_one = unit.minus_one();
    std::vector<std::int64_t> out;
    out.reserve((std::size_t)cfg.NPOINT);
    int far = cfg.init_farthest;
    for (int s = 0; s < cfg.NPOINT; ++s) {
        out.push_back(far);
        unit.set_center(far, counts);
        D maxd = minus_one;
        int maxidx = 0;
        for (int i = 0; i < cfg.N; ++i) {
            const D d = unit.d2(i, counts);
            D& di = dist[(std::size_t)i];
            if (d < di) di = d;
            if (di > maxd) {
                maxd = di;
                maxidx = i;
            }
        }
        far = maxidx;
    }
    return out;
}

}  // namespace

std::vector<std::int64_t> fps_sample(const FpsConfig& config, const Frame& points, FpsCounters* counters) {
    config.validate();
    detail::check_points(points, config.N, config.point(), "fps input");
    DistanceCounts counts;
    auto out = config.distance.use_double ? run<double>(config, points, counts)
                                          : run<std::int64_t>(config, points, counts);
    if (counters) {
        counters->coordinate += counts.coordinate;
        counters->center += counts.center;
        counters->difference += counts.difference;
        counters->d2 += counts.d2;
    }
    return out;
}

}  // namespace hls4pc::kernels
