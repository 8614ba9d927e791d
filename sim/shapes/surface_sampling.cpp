// Surface primitives and the deterministic arithmetic under them (surface_sampling.hpp).
#include <algorithm>

#include "shapes/surface_sampling.hpp"  // last: it turns FP contraction off for this file

namespace hls4pc::shapes {

namespace {

// sin/cos from +, -, * only: reduce to [-pi/4, pi/4] by quarter turns, Taylor to degree 17/18
// (error < 1e-16 there).
double sin_kernel(double x) {
    const double x2 = x * x;
    return x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 +
                x2 * (-1.0 / 39916800 + x2 * (1.0 / 6227020800.0 + x2 * (-1.0 / 1307674368000.0 +
                x2 * (1.0 / 355687428096000.0)))))))));
}
double cos_kernel(double x) {
    const double x2 = x * x;
    return 1.0 + x2 * (-1.0 / 2 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320 +
           x2 * (-1.0 / 3628800 + x2 * (1.0 / 479001600.0 + x2 * (-1.0 / 87178291200.0 +
           x2 * (1.0 / 20922789888000.0 + x2 * (-1.0 / 6402373705728000.0)))))))));
}

// Two unit vectors completing the unit `d` to an orthonormal basis.
void basis(V d, V& e1, V& e2) {
    const V helper = std::fabs(d.x) < 0.9 ? V{1, 0, 0} : V{0, 1, 0};
    e1 = unit(cross(d, helper));
    e2 = cross(d, e1);
}
V circle(V e1, V e2, double angle) {
    double s, c;
    sincos_det(angle, s, c);
    return c * e1 + s * e2;
}

}  // namespace

void sincos_det(double x, double& s, double& c) {
    const double k = std::floor(x * (2.0 / kPi) + 0.5);
    const double y = x - k * (kPi / 2);
    const double sy = sin_kernel(y), cy = cos_kernel(y);
    switch (((long long)k) & 3) {
        case 0: s = sy, c = cy; break;
        case 1: s = cy, c = -sy; break;
        case 2: s = -sy, c = -cy; break;
        default: s = -cy, c = sy; break;
    }
}
double sin_det(double x) {
    double s, c;
    sincos_det(x, s, c);
    return s;
}
double cos_det(double x) {
    double s, c;
    sincos_det(x, s, c);
    return c;
}

V unit_sphere_point(Rng& r) {
    const double z = r.uni(-1, 1), phi = kTwoPi * r.u01();
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    return {s * cos_det(phi), s * sin_det(phi), z};
}

V sample_shape(const Shape& s, Rng& r) {
    if (s.size() == 1) return s[0].sample(r);
    double total = 0;
    for (const auto& p : s) total += p.area;
    double x = r.u01() * total;
    for (const auto& p : s) {
        if (x < p.area) return p.sample(r);
        x -= p.area;
    }
    return s.back().sample(r);
}

void add_parallelogram(Shape& s, V o, V a, V b) {
    s.push_back({norm(cross(a, b)), [=](Rng& r) {
                     const double u = r.u01(), v = r.u01();
                     return o + u * a + v * b;
                 }});
}
void add_triangle(Shape& s, V a, V b, V c) {
    s.push_back({0.5 * norm(cross(b - a, c - a)), [=](Rng& r) {
                     double u = r.u01(), v = r.u01();
                     if (u + v > 1) u = 1 - u, v = 1 - v;
                     return a + u * (b - a) + v * (c - a);
                 }});
}
void add_box(Shape& s, V c, V h) {
    const V ax{2 * h.x, 0, 0}, ay{0, 2 * h.y, 0}, az{0, 0, 2 * h.z};
    const V lo = c - h;
    add_parallelogram(s, lo, ay, az);
    add_parallelogram(s, lo + ax, ay, az);
    add_parallelogram(s, lo, ax, az);
    add_parallelogram(s, lo + ay, ax, az);
    add_parallelogram(s, lo, ax, ay);
    add_parallelogram(s, lo + az, ax, ay);
}
void add_sphere(Shape& s, V c, double radius) {
    s.push_back({4 * kPi * radius * radius, [=](Rng& r) { return c + radius * unit_sphere_point(r); }});
}
void add_cap(Shape& s, V c, double radius, V up, double h0) {
    V e1, e2;
    basis(up, e1, e2);
    s.push_back({2 * kPi * radius * radius * (1 - h0), [=](Rng& r) {
                     const double h = r.uni(h0, 1);  // uniform in height = uniform in area
                     const double q = std::sqrt(std::max(0.0, 1 - h * h));
                     return c + radius * (h * up + q * circle(e1, e2, kTwoPi * r.u01()));
                 }});
}
void add_frustum(Shape& s, V a, double ra, V b, double rb) {
    const V d = b - a;
    const double len = norm(d);
    V e1, e2;
    basis((1.0 / len) * d, e1, e2);
    const double slant = std::sqrt(len * len + (rb - ra) * (rb - ra));
    s.push_back({kPi * (ra + rb) * slant, [=](Rng& r) {
                     const double u = r.u01();
                     // density along the axis grows with the radius
                     const double t = ra == rb ? u : (std::sqrt(ra * ra + u * (rb * rb - ra * ra)) - ra) / (rb - ra);
                     const double rad = ra + (rb - ra) * t;
                     return a + t * d + rad * circle(e1, e2, kTwoPi * r.u01());
                 }});
}
void add_cylinder(Shape& s, V a, V b, double radius) { add_frustum(s, a, radius, b, radius); }
void add_disc(Shape& s, V c, V n, double r0, double r1) {
    V e1, e2;
    basis(n, e1, e2);
    s.push_back({kPi * (r1 * r1 - r0 * r0), [=](Rng& r) {
                     const double rad = std::sqrt(r0 * r0 + r.u01() * (r1 * r1 - r0 * r0));
                     return c + rad * circle(e1, e2, kTwoPi * r.u01());
                 }});
}
void add_torus(Shape& s, V c, V axis, double R, double tube) {
    V e1, e2;
    basis(axis, e1, e2);
    s.push_back({4 * kPi * kPi * R * tube, [=](Rng& r) {
                     double th;
                     do th = kTwoPi * r.u01();  // uniform in area: accept with (R + r cos) / (R + r)
                     while (r.u01() * (R + tube) > R + tube * cos_det(th));
                     const V radial = circle(e1, e2, kTwoPi * r.u01());
                     return c + (R + tube * cos_det(th)) * radial + tube * sin_det(th) * axis;
                 }});
}
void add_tube(Shape& s, std::function<V(double)> f, double length, double tube) {
    s.push_back({kTwoPi * tube * length, [=](Rng& r) {
                     const double t = r.u01();
                     const double dt = 1e-4;
                     const V tangent = unit(f(std::min(1.0, t + dt)) - f(std::max(0.0, t - dt)));
                     V e1, e2;
                     basis(tangent, e1, e2);
                     return f(t) + tube * circle(e1, e2, kTwoPi * r.u01());
                 }});
}
void add_patch(Shape& s, std::function<V(double, double)> f, double area) {
    s.push_back({area, [=](Rng& r) {
                     const double u = r.u01(), v = r.u01();
                     return f(u, v);
                 }});
}
void add_prism(Shape& s, const Poly& poly, std::pair<double, double> centre, V e1, V e2, V e3, double half) {
    auto at = [&](std::pair<double, double> p, double w) { return p.first * e1 + p.second * e2 + w * e3; };
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const auto p = poly[i], q = poly[(i + 1) % n];
        add_triangle(s, at(centre, half), at(p, half), at(q, half));
        add_triangle(s, at(centre, -half), at(p, -half), at(q, -half));
        add_parallelogram(s, at(p, -half), at(q, -half) - at(p, -half), (2 * half) * e3);
    }
}

double curve_length(const std::function<V(double)>& f) {
    double len = 0;
    V prev = f(0);
    for (int i = 1; i <= 2000; ++i) {
        const V cur = f(i / 2000.0);
        len += norm(cur - prev);
        prev = cur;
    }
    return len;
}

}  // namespace hls4pc::shapes
