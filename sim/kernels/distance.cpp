#include "kernels/distance.hpp"

#include <cmath>

#include "util/error.hpp"

namespace hls4pc::kernels {

fx::Format point_format(int WL, int IWL) { return fx::Format::make(WL, IWL, true); }

DistanceConfig DistanceConfig::knn_default() { return DistanceConfig{}; }

DistanceConfig DistanceConfig::fps_default() {
    DistanceConfig c;
    c.format = fx::Format::make(32, 16, true);
    c.INF_max_raw = true;
    c.centroid_in_point_format = true;
    return c;
}

DistanceConfig DistanceConfig::double_precision(bool inf_max_raw, double inf) {
    DistanceConfig c;
    c.use_double = true;
    c.INF = inf;
    c.INF_max_raw = inf_max_raw;
    return c;
}

void DistanceConfig::validate(const std::string& where) const {
    if (!std::isfinite(INF)) throw InputError(where + ": INF must be a finite number");
    if (use_double) return;
    if (format.width > 63)
        throw InputError(where + ": distance format " + format.str() +
                         " is too wide, expected at most 63 bits (the exact d2 must fit 127 bits)");
}

std::string DistanceConfig::str() const { return use_double ? std::string("double") : format.str(); }

std::int64_t DistanceConfig::inf_raw() const {
    return INF_max_raw ? format.max_raw() : fx::from_double(INF, format, nullptr, "INF");
}

double DistanceConfig::inf_double() const {
    return INF_max_raw ? std::numeric_limits<double>::max() : INF;
}

void DistanceCounts::append_to(OverflowCounts& out, const std::string& prefix) const {
    out.push_back({prefix + "coordinate", coordinate});
    out.push_back({prefix + "center", center});
    out.push_back({prefix + "difference", difference});
    out.push_back({prefix + "d2", d2});
}

namespace detail {

void check_points(const Frame& points, int n, const fx::Format& pt, const std::string& where) {
    if (points.size() != (std::size_t)n * 3)
        throw InputError(where + ": got " + std::to_string(points.size()) + " coordinate raws, expected 3*N = " +
                         std::to_string((long long)n * 3));
    for (std::size_t j = 0; j < points.size(); ++j)
        if (!pt.contains(points[j]))
            throw InputError(where + ": point " + std::to_string(j / 3) + " coordinate " +
                             std::to_string(j % 3) + " raw " + std::to_string(points[j]) + " is not a raw of " +
                             pt.str());
}

}  // namespace detail
}  // namespace hls4pc::kernels
