// The 40 procedural shape classes and the pose and normalisation of a cloud
// (procedural_shapes.hpp).
#include "shapes/procedural_shapes.hpp"

#include <algorithm>

#include "util/error.hpp"
#include "shapes/surface_sampling.hpp"  // last: it turns FP contraction off for this file

namespace hls4pc::shapes {

namespace {

V helix(double t) {  // 3 turns, radius 0.6, height 2
    const double a = 3 * kTwoPi * t;
    return {0.6 * cos_det(a), -1 + 2 * t, 0.6 * sin_det(a)};
}
V trefoil(double t) {
    const double a = kTwoPi * t;
    return {(sin_det(a) + 2 * sin_det(2 * a)) / 3, (cos_det(a) - 2 * cos_det(2 * a)) / 3, -sin_det(3 * a) / 3};
}
V spiral(double t) {  // flat Archimedean spiral, 2.5 turns, radius up to 1
    const double a = 2.5 * kTwoPi * t;
    return {(0.1 + 0.9 * t) * cos_det(a), 0, (0.1 + 0.9 * t) * sin_det(a)};
}

struct ShapeDef {
    const char* name;
    std::function<void(Shape&)> build;
};

// The 40 classes, in canonical pose with y up and sizes about 1. Flat letters and signs
// stand in the x-y plane.
const std::vector<ShapeDef>& shape_defs() {
    static const std::vector<ShapeDef> defs = {
        {"sphere", [](Shape& s) { add_sphere(s, {}, 1.0); }},
        {"ellipsoid",
         [](Shape& s) {
             s.push_back({1.0, [](Rng& r) {
                              const V p = unit_sphere_point(r);
                              return V{1.0 * p.x, 0.5 * p.y, 0.3 * p.z};
                          }});
         }},
        {"box", [](Shape& s) { add_box(s, {}, {1.0, 0.5, 0.25}); }},
        {"cube_shell", [](Shape& s) { add_box(s, {}, {0.7, 0.7, 0.7}); }},
        {"cylinder",
         [](Shape& s) {
             add_cylinder(s, {0, -0.5, 0}, {0, 0.5, 0}, 0.6);
             add_disc(s, {0, -0.5, 0}, kY, 0, 0.6);
             add_disc(s, {0, 0.5, 0}, kY, 0, 0.6);
         }},
        {"cone",
         [](Shape& s) {
             add_frustum(s, {0, -0.8, 0}, 0.7, {0, 0.8, 0}, 0.0);
             add_disc(s, {0, -0.8, 0}, kY, 0, 0.7);
         }},
        {"torus", [](Shape& s) { add_torus(s, {}, kY, 0.7, 0.3); }},
        {"pyramid",
         [](Shape& s) {
             const double b = 0.8, y0 = -0.5;
             const V apex{0, 0.9, 0}, p0{-b, y0, -b}, p1{b, y0, -b}, p2{b, y0, b}, p3{-b, y0, b};
             add_parallelogram(s, p0, p1 - p0, p3 - p0);
             add_triangle(s, p0, p1, apex);
             add_triangle(s, p1, p2, apex);
             add_triangle(s, p2, p3, apex);
             add_triangle(s, p3, p0, apex);
         }},
        {"capsule",
         [](Shape& s) {
             add_cylinder(s, {0, -0.6, 0}, {0, 0.6, 0}, 0.35);
             add_cap(s, {0, 0.6, 0}, 0.35, kY, 0);
             add_cap(s, {0, -0.6, 0}, 0.35, -1.0 * kY, 0);
         }},
        {"disc",
         [](Shape& s) {
             add_disc(s, {0, 0.05, 0}, kY, 0, 1.0);
             add_disc(s, {0, -0.05, 0}, kY, 0, 1.0);
             add_cylinder(s, {0, -0.05, 0}, {0, 0.05, 0}, 1.0);
         }},
        {"ring",
         [](Shape& s) {
             add_disc(s, {0, 0.06, 0}, kY, 0.65, 1.0);
             add_disc(s, {0, -0.06, 0}, kY, 0.65, 1.0);
             add_cylinder(s, {0, -0.06, 0}, {0, 0.06, 0}, 1.0);
             add_cylinder(s, {0, -0.06, 0}, {0, 0.06, 0}, 0.65);
         }},
        {"helix", [](Shape& s) { add_tube(s, helix, curve_length(helix), 0.08); }},
        {"cross",
         [](Shape& s) {
             const double w = 0.2;
             add_prism(s, {{w, 1}, {-w, 1}, {-w, w}, {-1, w}, {-1, -w}, {-w, -w}, {-w, -1}, {w, -1}, {w, -w},
                           {1, -w}, {1, w}, {w, w}},
                       {0, 0}, kX, kY, kZ, 0.2);
         }},
        {"l_shape",
         [](Shape& s) {
             add_prism(s, {{-0.5, -1}, {0.7, -1}, {0.7, -0.6}, {-0.1, -0.6}, {-0.1, 1}, {-0.5, 1}}, {-0.3, -0.8}, kX, kY,
                       kZ, 0.2);
         }},
        {"t_shape",
         [](Shape& s) {
             add_prism(s, {{-0.2, -1}, {0.2, -1}, {0.2, 0.6}, {0.8, 0.6}, {0.8, 1}, {-0.8, 1}, {-0.8, 0.6}, {-0.2, 0.6}},
                       {0, 0.8}, kX, kY, kZ, 0.2);
         }},
        {"two_spheres",
         [](Shape& s) {
             add_sphere(s, {-0.55, 0, 0}, 0.45);
             add_sphere(s, {0.55, 0, 0}, 0.45);
         }},
        {"star",
         [](Shape& s) {
             Poly p;
             for (int k = 0; k < 10; ++k) {
                 const double a = kPi / 2 + k * kPi / 5, rad = k % 2 ? 0.42 : 1.0;
                 p.push_back({rad * cos_det(a), rad * sin_det(a)});
             }
             add_prism(s, p, {0, 0}, kX, kY, kZ, 0.15);
         }},
        {"wedge", [](Shape& s) { add_prism(s, {{-1, -0.5}, {1, -0.5}, {1, 0.5}}, {1.0 / 3, -1.0 / 6}, kX, kY, kZ, 0.6); }},
        {"tetrahedron",
         [](Shape& s) {
             const V a{0.6, 0.6, 0.6}, b{0.6, -0.6, -0.6}, c{-0.6, 0.6, -0.6}, d{-0.6, -0.6, 0.6};
             add_triangle(s, a, b, c);
             add_triangle(s, a, b, d);
             add_triangle(s, a, c, d);
             add_triangle(s, b, c, d);
         }},
        {"octahedron",
         [](Shape& s) {
             for (double sx : {-1.0, 1.0})
                 for (double sy : {-1.0, 1.0})
                     for (double sz : {-1.0, 1.0}) add_triangle(s, sx * kX, sy * kY, sz * kZ);
         }},
        {"hemisphere",
         [](Shape& s) {
             add_cap(s, {0, -0.4, 0}, 1.0, kY, 0);
             add_disc(s, {0, -0.4, 0}, kY, 0, 1.0);
         }},
        {"pipe", [](Shape& s) { add_cylinder(s, {0, -1, 0}, {0, 1, 0}, 0.3); }},
        {"dumbbell",
         [](Shape& s) {
             add_sphere(s, {-0.75, 0, 0}, 0.3);
             add_sphere(s, {0.75, 0, 0}, 0.3);
             add_cylinder(s, {-0.5, 0, 0}, {0.5, 0, 0}, 0.08);
         }},
        {"hourglass",
         [](Shape& s) {
             add_frustum(s, {0, -1, 0}, 0.7, {0, 0, 0}, 0.08);
             add_frustum(s, {0, 0, 0}, 0.08, {0, 1, 0}, 0.7);
             add_disc(s, {0, -1, 0}, kY, 0, 0.7);
             add_disc(s, {0, 1, 0}, kY, 0, 0.7);
         }},
        {"bicone",
         [](Shape& s) {
             add_frustum(s, {0, -1, 0}, 0.0, {0, 0, 0}, 0.7);
             add_frustum(s, {0, 0, 0}, 0.7, {0, 1, 0}, 0.0);
         }},
        {"hex_prism",
         [](Shape& s) {
             Poly p;
             for (int k = 0; k < 6; ++k) p.push_back({0.6 * cos_det(k * kPi / 3), 0.6 * sin_det(k * kPi / 3)});
             add_prism(s, p, {0, 0}, kX, kZ, kY, 0.8);
         }},
        {"plane", [](Shape& s) { add_parallelogram(s, {-1, 0, -1}, {2, 0, 0}, {0, 0, 2}); }},
        {"saddle",
         [](Shape& s) {
             add_patch(s, [](double u, double v) {
                 const double x = 2 * u - 1, z = 2 * v - 1;
                 return V{x, 0.5 * (x * x - z * z), z};
             }, 4.5);
         }},
        {"wave",
         [](Shape& s) {
             add_patch(s, [](double u, double v) {
                 const double x = 2 * u - 1, z = 2 * v - 1;
                 return V{x, 0.2 * sin_det(1.5 * kTwoPi * x), z};
             }, 5.0);
         }},
        {"bowl",
         [](Shape& s) {
             add_patch(s, [](double u, double v) {  // paraboloid y = 0.8 rho^2, rho <= 1, open
                 const double rho = std::sqrt(u);
                 const double a = kTwoPi * v;
                 return V{rho * cos_det(a), 0.8 * rho * rho - 0.4, rho * sin_det(a)};
             }, 4.6);
         }},
        {"trefoil_knot", [](Shape& s) { add_tube(s, trefoil, curve_length(trefoil), 0.1); }},
        {"spiral", [](Shape& s) { add_tube(s, spiral, curve_length(spiral), 0.05); }},
        {"jack",
         [](Shape& s) {
             add_cylinder(s, {-1, 0, 0}, {1, 0, 0}, 0.1);
             add_cylinder(s, {0, -1, 0}, {0, 1, 0}, 0.1);
             add_cylinder(s, {0, 0, -1}, {0, 0, 1}, 0.1);
             for (V c : {kX, kY, kZ, -1.0 * kX, -1.0 * kY, -1.0 * kZ}) add_sphere(s, c, 0.16);
         }},
        {"table",
         [](Shape& s) {
             add_box(s, {0, 0.4, 0}, {0.8, 0.04, 0.5});
             for (double x : {-0.7, 0.7})
                 for (double z : {-0.4, 0.4}) add_cylinder(s, {x, -0.6, z}, {x, 0.36, z}, 0.05);
         }},
        {"chair",
         [](Shape& s) {
             add_box(s, {0, 0, 0}, {0.45, 0.04, 0.45});
             add_box(s, {0, 0.5, -0.41}, {0.45, 0.46, 0.04});
             for (double x : {-0.38, 0.38})
                 for (double z : {-0.38, 0.38}) add_cylinder(s, {x, -0.8, z}, {x, -0.04, z}, 0.04);
         }},
        {"stairs",
         [](Shape& s) {
             for (int i = 0; i < 4; ++i) {
                 const double x0 = -1 + 0.5 * i, top = -0.5 + 0.3 * (i + 1);
                 add_box(s, {x0 + 0.25, (-0.5 + top) / 2, 0}, {0.25, (top + 0.5) / 2, 0.5});
             }
         }},
        {"mushroom",
         [](Shape& s) {
             add_cap(s, {0, 0.1, 0}, 0.8, kY, 0);
             add_disc(s, {0, 0.1, 0}, kY, 0.2, 0.8);
             add_cylinder(s, {0, -0.9, 0}, {0, 0.1, 0}, 0.2);
             add_disc(s, {0, -0.9, 0}, kY, 0, 0.2);
         }},
        {"arrow",
         [](Shape& s) {
             add_cylinder(s, {-1, 0, 0}, {0.4, 0, 0}, 0.08);
             add_disc(s, {-1, 0, 0}, kX, 0, 0.08);
             add_frustum(s, {0.4, 0, 0}, 0.28, {1, 0, 0}, 0.0);
             add_disc(s, {0.4, 0, 0}, kX, 0.08, 0.28);
         }},
        {"snowman",
         [](Shape& s) {
             add_sphere(s, {0, -0.45, 0}, 0.5);
             add_sphere(s, {0, 0.33, 0}, 0.34);
             add_sphere(s, {0, 0.82, 0}, 0.2);
         }},
        {"frame",
         [](Shape& s) {
             add_box(s, {0, 0.875, 0}, {1, 0.125, 0.08});
             add_box(s, {0, -0.875, 0}, {1, 0.125, 0.08});
             add_box(s, {0.875, 0, 0}, {0.125, 0.75, 0.08});
             add_box(s, {-0.875, 0, 0}, {0.125, 0.75, 0.08});
         }},
    };
    return defs;
}

const std::vector<Shape>& shapes() {
    static const std::vector<Shape> all = [] {
        std::vector<Shape> v;
        for (const auto& d : shape_defs()) {
            Shape s;
            d.build(s);
            v.push_back(std::move(s));
        }
        return v;
    }();
    return all;
}

}  // namespace

const std::vector<std::string>& procedural_class_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const auto& d : shape_defs()) v.push_back(d.name);
        return v;
    }();
    return names;
}

std::vector<float> procedural_cloud(int label, int points, std::uint64_t seed) {
    if (label < 0 || label >= kProceduralClassCount)
        throw_bad_value("procedural class", std::to_string(label), "0..39");
    const Shape& shape = shapes()[(std::size_t)label];
    Rng r{seed};
    // The pose first, so it does not depend on the number of points.
    const V scale{r.uni(0.8, 1.25), r.uni(0.8, 1.25), r.uni(0.8, 1.25)};
    const double yaw = kTwoPi * r.u01(), tilt_x = r.uni(-0.1, 0.1), tilt_z = r.uni(-0.1, 0.1);
    double sy, cy, sx, cx, sz, cz;
    sincos_det(yaw, sy, cy);
    sincos_det(tilt_x, sx, cx);
    sincos_det(tilt_z, sz, cz);
    auto rotate = [&](V p) {
        p = {p.x * cz - p.y * sz, p.x * sz + p.y * cz, p.z};  // tilt about z
        p = {p.x, p.y * cx - p.z * sx, p.y * sx + p.z * cx};  // tilt about x
        return V{p.x * cy + p.z * sy, p.y, -p.x * sy + p.z * cy};  // yaw about the up axis y
    };
    const double noise = 0.01;
    std::vector<V> pts((std::size_t)points);
    V mean{};
    for (auto& p : pts) {
        V q = sample_shape(shape, r);
        q = {q.x * scale.x, q.y * scale.y, q.z * scale.z};
        q = rotate(q);
        p = {q.x + noise * r.gauss(), q.y + noise * r.gauss(), q.z + noise * r.gauss()};
        mean = mean + p;
    }
    mean = (1.0 / points) * mean;
    double far = 0;
    for (auto& p : pts) {
        p = p - mean;
        far = std::max(far, dot(p, p));
    }
    const double inv = far > 0 ? 1.0 / std::sqrt(far) : 1.0;
    std::vector<float> out((std::size_t)points * 3);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        out[i * 3 + 0] = (float)(pts[i].x * inv);
        out[i * 3 + 1] = (float)(pts[i].y * inv);
        out[i * 3 + 2] = (float)(pts[i].z * inv);
    }
    return out;
}

}  // namespace hls4pc::shapes
