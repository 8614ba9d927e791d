// The pieces procedural shapes are made of: deterministic arithmetic (splitmix64 numbers,
// sin/cos from +, -, * only, 3-vectors) and surface primitives, each sampled uniformly in
// area (surface_sampling.cpp). Used by procedural_shapes.cpp.
//
// Bit-identical on every machine: no fused multiply-add contraction (GCC contracts a*b+c
// into an FMA by default whenever the target has one, e.g. -march=x86-64-v3), no libm
// transcendental functions, only IEEE-exact +, -, *, /, sqrt. The pragma below turns
// contraction off for the rest of the file that includes this header (its inline
// arithmetic included): include it last, after the standard headers.
#pragma once

#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "util/splitmix.hpp"

#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace hls4pc::shapes {

struct Rng : SplitMix64 {
    double uni(double a, double b) { return uniform(a, b); }
    double gauss() {  // Irwin-Hall(4), rescaled to unit variance: bounded by +-3.46
        return (u01() + u01() + u01() + u01() - 2.0) * 1.7320508075688772;
    }
};

constexpr double kPi = 3.141592653589793;
constexpr double kTwoPi = 6.283185307179586;

// sin/cos to < 1e-16 for arguments below 100 in magnitude.
void sincos_det(double x, double& s, double& c);
double sin_det(double x);
double cos_det(double x);

struct V {
    double x = 0, y = 0, z = 0;
};
inline V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V operator*(double s, V a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm(V a) { return std::sqrt(dot(a, a)); }
inline V unit(V a) { return (1.0 / norm(a)) * a; }

inline const V kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

// A surface is a list of parts, each with its area (the share of points it gets).
struct Part {
    double area;
    std::function<V(Rng&)> sample;
};
using Shape = std::vector<Part>;
using Poly = std::vector<std::pair<double, double>>;  // 2-D points

V unit_sphere_point(Rng& r);
// One point of the shape: a part chosen by area, then a point on it.
V sample_shape(const Shape& s, Rng& r);

void add_parallelogram(Shape& s, V o, V a, V b);  // o + u a + v b, u, v in [0, 1]
void add_triangle(Shape& s, V a, V b, V c);
void add_box(Shape& s, V c, V h);  // the six faces of an axis-aligned box, half extents h
void add_sphere(Shape& s, V c, double radius);
// The zone of a sphere above height h0*radius along `up` (h0 = 0: a hemisphere).
void add_cap(Shape& s, V c, double radius, V up, double h0);
// The side of a frustum from radius ra at a to radius rb at b (a cone when one is 0).
void add_frustum(Shape& s, V a, double ra, V b, double rb);
void add_cylinder(Shape& s, V a, V b, double radius);
// A flat annulus r0..r1 around c, normal n (r0 = 0: a disc).
void add_disc(Shape& s, V c, V n, double r0, double r1);
void add_torus(Shape& s, V c, V axis, double R, double tube);
// A tube of radius `tube` around the curve f(t), t in [0, 1] (points uniform in t).
void add_tube(Shape& s, std::function<V(double)> f, double length, double tube);
// A surface patch f(u, v), u, v in [0, 1], uniform in (u, v).
void add_patch(Shape& s, std::function<V(double, double)> f, double area);
// A prism over a polygon that is star-shaped around `centre` (2-D points in the plane of
// e1, e2), extruded by +-half along e3: both caps as triangle fans, and the side walls.
void add_prism(Shape& s, const Poly& poly, std::pair<double, double> centre, V e1, V e2, V e3, double half);
double curve_length(const std::function<V(double)>& f);  // of f(t), t in [0, 1]

}  // namespace hls4pc::shapes
