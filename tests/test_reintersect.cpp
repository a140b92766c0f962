// Property test (pbrt's Reintersect): a ray leaving a surface must not hit that surface again,
// for every shape kind at scales 1e-3 to 1e4, near the origin and far from it, and for a
// transformed shape (an ellipsoid) and a CSG solid (a lens). (Cones have their own harness in
// test_cone.cpp.)
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <variant>

#include "core/numeric.h"  // offset_origin
#include "geometry/shape.h"
#include "intersect/queries.h"
#include "intersect/surface.h"

using namespace strahl;

namespace {

constexpr std::uint64_t kSeed = 0x5eed2024;
constexpr int kRaysPerCase = 10000;
constexpr double kScales[] = {1e-3, 1e-1, 1.0, 1e2, 1e4};
constexpr double kFarFactor = 1e4;  // "far" shapes sit this many sizes away from the origin

constexpr double kMinCos = 1e-3;        // departures closer to the tangent plane are not judged
constexpr double kMinExpected = 1e-3;   // nor are those whose true exit is nearer (× size)
constexpr double kEdgeRel = 1e-6;       // nor those this near (× size) to a rim or a tie of faces
constexpr double kMinTravel = 1e-4;     // a hit nearer than this (× size) is a re-hit
constexpr double kDistRel = 1e-9;       // error allowed on the far-side distance (× size), on top
                                        // of what the start offset can explain:
constexpr double kOffsetBudget = 1e-8;  // the largest start offset accepted, × (1 + max|p|)

enum class Kind { sphere, capped, open, infinite, plane, box, torus, ellipsoid, lens };

const char* kind_name(Kind k) {
    switch (k) {
        case Kind::sphere: return "sphere";
        case Kind::capped: return "capped cylinder";
        case Kind::open: return "open cylinder";
        case Kind::infinite: return "infinite cylinder";
        case Kind::plane: return "plane";
        case Kind::box: return "box";
        case Kind::torus: return "torus";
        case Kind::ellipsoid: return "ellipsoid (a transformed sphere)";
        case Kind::lens: return "lens (an intersection of two spheres)";
    }
    return "?";
}

double uniform(std::mt19937_64& rng, double lo = 0.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vec3 random_in_ball(std::mt19937_64& rng) {
    for (;;) {
        Vec3 v{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        double l2 = glm::dot(v, v);
        if (l2 <= 1.0 && l2 > 1e-6) return v;
    }
}

Vec3 random_unit(std::mt19937_64& rng) {
    return glm::normalize(random_in_ball(rng));
}

/// A random shape of the given kind and size, centred near the origin or far from it.
Shape random_shape(Kind kind, double size, bool far, std::mt19937_64& rng) {
    Vec3 centre = far ? kFarFactor * size * random_unit(rng) : 2.0 * size * random_in_ball(rng);
    double radius = size * uniform(rng, 0.5, 1.5);
    if (kind == Kind::sphere) return Sphere{centre, radius};
    if (kind == Kind::plane) return Plane{centre, random_unit(rng)};
    if (kind == Kind::box) {
        Vec3 half{size * uniform(rng, 0.5, 1.5), size * uniform(rng, 0.5, 1.5),
                  size * uniform(rng, 0.5, 1.5)};
        return Box{centre - half, centre + half};
    }
    if (kind == Kind::torus) {
        double major = size * uniform(rng, 0.8, 1.5);
        return Torus{centre, random_unit(rng), major, major * uniform(rng, 0.2, 0.6)};
    }
    if (kind == Kind::ellipsoid) {
        Vec3 axes =
            size * Vec3{uniform(rng, 0.5, 1.5), uniform(rng, 0.5, 1.5), uniform(rng, 0.5, 1.5)};
        return transformed(Sphere{Vec3{0.0}, 1.0},
                           translation(centre) * rotation(random_unit(rng), 60.0) * scaling(axes));
    }
    if (kind == Kind::lens) {
        double r = size * uniform(rng, 0.8, 1.5);
        Vec3 h = r * uniform(rng, 0.3, 0.7) * random_unit(rng);
        return make_csg(CsgOp::intersect, {Sphere{centre - h, r}, Sphere{centre + h, r}});
    }
    Vec3 half_axis = 0.5 * size * uniform(rng, 1.0, 3.0) * random_unit(rng);
    CylinderKind ck = kind == Kind::capped ? CylinderKind::capped
                      : kind == Kind::open ? CylinderKind::open
                                           : CylinderKind::infinite;
    return make_cylinder(centre - half_axis, centre + half_axis, radius, ck);
}

Vec3 shape_centre(const Shape& s) {
    if (auto* sp = std::get_if<Sphere>(&s)) return sp->center;
    if (auto* pl = std::get_if<Plane>(&s)) return pl->point;
    if (auto* b = std::get_if<Box>(&s)) return 0.5 * (b->lo + b->hi);
    if (auto* t = std::get_if<Torus>(&s)) return t->center;
    if (auto* e = std::get_if<Transformed>(&s)) return to_world(*e).offset;
    if (std::holds_alternative<Csg>(s)) return bounds(s).center();
    const auto& c = std::get<Cylinder>(s);
    return 0.5 * (c.base + c.top);
}

/// What geometry says a ray leaving the surface at p (outward unit normal n, on `part`) along
/// the unit direction d must meet next.
struct Expected {
    bool judged = false;  ///< false: too near a tangent, a rim or a tie to call
    bool hit = false;
    double t = 0.0;
    Part part = Part::surface;
    double far_cosine = 1.0;  ///< |d·n| at the expected hit, where that limits the precision
};

Expected no_hit() {
    return {true, false, 0.0, Part::surface};
}
Expected hit_at(double t, Part part) {
    return {true, true, t, part};
}

/// Distance from p to the side of the cylinder along d, in the plane across the axis, for a
/// point inside the circle or on it.
double side_exit(const Cylinder& c, const Vec3& p, const Vec3& d) {
    Vec3 o = p - c.base;
    Vec3 q = o - glm::dot(o, c.axis) * c.axis;
    Vec3 dp = d - glm::dot(d, c.axis) * c.axis;
    double dd = glm::dot(dp, dp);
    if (dd == 0.0) return kInfinity;
    double qd = glm::dot(q, dp);
    double inside = std::max(0.0, c.radius * c.radius - glm::dot(q, q));
    return (-qd + std::sqrt(qd * qd + dd * inside)) / dd;
}

/// Distance from inside the box (or on its surface) to where the ray along d leaves it, and
/// through which face; a tie of two faces is not judged.
Expected box_exit(const Box& b, const Vec3& p, const Vec3& d, double size) {
    double best = kInfinity, second = kInfinity;
    Part face = Part::surface;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) continue;
        double t = ((d[k] > 0.0 ? b.hi[k] : b.lo[k]) - p[k]) / d[k];
        if (t < best) {
            second = best;
            best = t;
            face = box_face(k, d[k] > 0.0);
        } else if (t < second) {
            second = t;
        }
    }
    if (second - best < kEdgeRel * size) return {};
    return hit_at(best, face);
}

/// Distance to a torus's surface, negative inside: from the tube's middle circle, less r.
/// It changes by at most the distance moved, so a step of that size never passes the surface.
double torus_distance(const Torus& t, const Vec3& from_centre) {
    double h = glm::dot(from_centre, t.axis);
    double rho = glm::length(from_centre - h * t.axis);
    return std::hypot(rho - t.major, h) - t.minor;
}

/// The outward unit normal of the torus at a point of its surface (from the middle circle).
Vec3 torus_normal(const Torus& t, const Vec3& from_centre) {
    Vec3 radial = from_centre - glm::dot(from_centre, t.axis) * t.axis;
    return glm::normalize(from_centre - t.major * glm::normalize(radial));
}

/// What a ray leaving the torus at p along the unit d meets next, by sphere tracing the
/// distance function, then Newton on it; the torus is not convex, so outward rays may meet it
/// again. Not judged: rays that run along the surface they leave, rays that come back within
/// kEdgeRel of the surface without crossing it, and crossings flatter than kMinCos.
Expected torus_next(const Torus& tor, const Vec3& p, const Vec3& d, double size) {
    const Vec3 q = p - tor.center;
    const double near = kEdgeRel * size;
    const double t_max = 2.0 * (tor.major + tor.minor) + near;
    auto distance = [&](double t) { return std::abs(torus_distance(tor, q + t * d)); };
    double t = near;
    // Away from the surface the ray starts on.
    for (double dist = distance(t); dist <= near; dist = distance(t)) {
        if (t > 1e3 * near) return {};
        t += std::max(dist, 1e-3 * near);
    }
    // Steps of the distance never pass the surface; near it again, it is met or brushed.
    bool close = false;
    for (int step = 0; step < 100000 && t < t_max; ++step) {
        double dist = distance(t);
        if (dist <= 1e-3 * near) {
            for (int k = 0; k < 3; ++k) {
                Vec3 x = q + t * d;
                t -= torus_distance(tor, x) / glm::dot(torus_normal(tor, x), d);
            }
            double cosine = std::abs(glm::dot(torus_normal(tor, q + t * d), d));
            if (cosine < kMinCos) return {};
            Expected e = hit_at(t, Part::surface);
            e.far_cosine = cosine;
            return e;
        }
        if (close && dist > near) return {};  // brushed past
        close = dist <= near;
        t += dist;
    }
    return t < t_max ? Expected{} : no_hit();
}

/// Where a ray from the ellipsoid's surface at p goes out again along d: the far root in the
/// unit sphere's space, where t means the same.
Expected ellipsoid_exit(const Transformed& e, const Vec3& p, const Vec3& d) {
    Vec3 q = e.to_local.point(p), v = e.to_local.vector(d);
    double a = glm::dot(v, v), b = glm::dot(q, v), c = glm::dot(q, q) - 1.0;
    double t = (-b + std::sqrt(std::max(0.0, b * b - a * c))) / a;
    Vec3 far_normal = glm::normalize(glm::transpose(e.to_local.linear) * (q + t * v));
    Expected x = hit_at(t, Part::surface);
    x.far_cosine = std::abs(glm::dot(far_normal, d));
    return x;
}

/// The nearer of the two spheres' far sides, from a point inside both (or on one); a tie (the
/// rim) is not judged.
Expected lens_exit(const Csg& lens, const Vec3& p, const Vec3& d, double size) {
    double best = kInfinity, other = kInfinity;
    Vec3 far_normal{0.0};
    for (const Shape& leaf : lens.tree->leaves) {
        const auto& s = std::get<Sphere>(leaf);
        Vec3 o = p - s.center;
        double b = glm::dot(o, d), c = glm::dot(o, o) - s.radius * s.radius;
        double t = -b + std::sqrt(std::max(0.0, b * b - c));
        if (t < best) {
            other = best;
            best = t;
            far_normal = (o + t * d) / s.radius;
        } else {
            other = std::min(other, t);
        }
    }
    if (other - best < kEdgeRel * size) return {};
    Expected x = hit_at(best, Part::surface);
    x.far_cosine = std::abs(glm::dot(far_normal, d));
    return x;
}

Expected expected_next(const Shape& shape, const Vec3& p, Part part, const Vec3& n, const Vec3& d,
                       double size) {
    double cosine = -glm::dot(d, n);
    if (auto* tor = std::get_if<Torus>(&shape)) {
        if (std::abs(cosine) < kMinCos) return {};
        return torus_next(*tor, p, d, size);
    }
    // Leaving outwards: every other solid here is convex, the open tube is part of a convex
    // boundary, and a plane is crossed once. Nothing can be hit.
    if (glm::dot(d, n) > 0.0) return no_hit();
    if (std::holds_alternative<Plane>(shape)) return no_hit();
    if (cosine < kMinCos) return {};

    double t = 0.0;
    Part next = Part::surface;
    if (auto* ell = std::get_if<Transformed>(&shape)) {
        Expected x = ellipsoid_exit(*ell, p, d);
        if (x.t < kMinExpected * size) return {};
        return x;
    } else if (auto* lens = std::get_if<Csg>(&shape)) {
        Expected x = lens_exit(*lens, p, d, size);
        if (!x.judged || x.t < kMinExpected * size) return {};
        return x;
    } else if (auto* b = std::get_if<Box>(&shape)) {
        Expected e = box_exit(*b, p, d, size);
        if (!e.judged || e.t < kMinExpected * size) return {};
        return e;
    } else if (auto* s = std::get_if<Sphere>(&shape)) {
        t = 2.0 * s->radius * cosine;  // the chord
    } else {
        const auto& c = std::get<Cylinder>(shape);
        double h = glm::dot(p - c.base, c.axis);
        double dh = glm::dot(d, c.axis);
        double t_side = side_exit(c, p, d);
        if (c.kind == CylinderKind::infinite) {
            t = t_side;
        } else if (c.kind == CylinderKind::open) {
            // The far wall, unless the ray leaves through an open end first.
            double h_exit = h + t_side * dh;
            if (std::abs(h_exit) < kEdgeRel * size || std::abs(h_exit - c.height) < kEdgeRel * size)
                return {};
            if (h_exit < 0.0 || h_exit > c.height) return no_hit();
            t = t_side;
        } else {
            // Capped: the nearer of the side and the cap plane ahead.
            double t_slab = kInfinity;
            if (part == Part::cap_top)
                t_slab = c.height / -dh;
            else if (part == Part::cap_base)
                t_slab = c.height / dh;
            else if (dh > 0.0)
                t_slab = (c.height - h) / dh;
            else if (dh < 0.0)
                t_slab = -h / dh;
            if (std::abs(t_side - t_slab) < kEdgeRel * size) return {};
            t = std::min(t_side, t_slab);
            next = t_side < t_slab ? Part::surface : dh > 0.0 ? Part::cap_top : Part::cap_base;
        }
    }
    if (t < kMinExpected * size) return {};
    return hit_at(t, next);
}

/// The counts for one shape kind, scale and placement, with the first failure spelled out.
struct Tally {
    int samples = 0;
    int judged = 0;
    int inward = 0;
    int from_caps = 0;
    int rehits = 0;  // hits nearer than kMinTravel·size: the surface found itself again
    int wrong = 0;   // a far side missed, a hit where none should be, wrong distance or face
    int scene_mismatch = 0;  // closest_hit on a one-primitive scene disagrees with first_hit
    int skippable = 0;       // rays whose surface the shader's queries skip (left_behind)
    int skipped_hit = 0;     // ... though the surface has a hit to give
    std::string first_failure;

    void fail(int& counter, std::uint64_t index, const std::string& what) {
        ++counter;
        if (first_failure.empty()) {
            std::ostringstream os;
            os << "case index " << index << ": " << what;
            first_failure = os.str();
        }
    }
};

std::string describe(const Expected& e, const std::optional<Hit>& got) {
    std::ostringstream os;
    os.precision(17);
    os << "expected ";
    if (e.hit)
        os << "a hit at t = " << e.t << " part " << static_cast<int>(e.part);
    else
        os << "no hit";
    os << ", got ";
    if (got)
        os << "t = " << got->t << " part " << static_cast<int>(got->part);
    else
        os << "no hit";
    return os.str();
}

Tally run_case(Kind kind, int scale_index, bool far) {
    const double size = kScales[scale_index];
    // Every ray has its own seed, so a failing index can be rerun alone.
    const std::uint64_t first_index =
        ((static_cast<std::uint64_t>(kind) * 8 + static_cast<std::uint64_t>(scale_index)) * 2 +
         (far ? 1 : 0)) *
        static_cast<std::uint64_t>(kRaysPerCase);

    Scene scene;
    scene.materials.push_back(Material{});
    scene.primitives.push_back(Primitive{});

    Tally tally;
    for (int i = 0; i < kRaysPerCase; ++i) {
        const std::uint64_t index = first_index + static_cast<std::uint64_t>(i);
        std::mt19937_64 rng(kSeed + index);
        const Shape shape = random_shape(kind, size, far, rng);
        const Vec3 centre = shape_centre(shape);

        // Shoot at the shape from a few sizes away until something is hit.
        Ray ray;
        std::optional<Hit> hit;
        for (int attempt = 0; attempt < 100 && !hit; ++attempt) {
            Vec3 origin = centre + 5.0 * size * random_unit(rng);
            Vec3 target = centre + 1.5 * size * random_in_ball(rng);
            ray = Ray{origin, target - origin};
            hit = first_hit(shape, ray, Range::forward());
        }
        if (!hit) continue;
        ++tally.samples;

        Vec3 point, normal;
        const OnSurface on = surface_at(shape, ray.at(hit->t), hit->part, hit->element);
        point = on.point, normal = on.normal;
        Vec3 facing = glm::dot(ray.dir, normal) < 0.0 ? normal : -normal;
        if (hit->part != Part::surface) ++tally.from_caps;

        // A new direction: outwards for even indices, inwards for odd ones.
        Vec3 d = random_unit(rng);
        bool want_out = index % 2 == 0;
        if ((glm::dot(d, normal) > 0.0) != want_out) d = -d;
        if (!want_out) ++tally.inward;
        Ray leaving{offset_origin(point, facing, d), d};
        std::optional<Hit> next = first_hit(shape, leaving, Range::forward());

        // The same through the renderer's path: scene query, shading record, offset.
        scene.primitives[0].shape = shape;
        auto scene_hit = closest_hit(scene, ray, Range::forward());
        bool agree = scene_hit && scene_hit->t == hit->t && scene_hit->part == hit->part &&
                     scene_hit->prim == 0;
        if (agree) {
            SurfacePoint sp = surface_point(scene, ray, *scene_hit);
            Ray scene_leaving{offset_origin(sp.point, sp.facing, d), d};
            auto scene_next = closest_hit(scene, scene_leaving, Range::forward());
            agree = sp.point == point && sp.normal == normal &&
                    scene_next.has_value() == next.has_value() &&
                    (!next || (scene_next->t == next->t && scene_next->part == next->part));
            // Shadow and reflected rays leave on the facing side; where the shader skips the
            // surface they leave, it must have had no hit to give.
            if (glm::dot(d, sp.facing) > 0.0 && left_behind(scene, sp) == 0) {
                ++tally.skippable;
                if (next) tally.fail(tally.skipped_hit, index, "left_behind skips a hit");
            }
        }
        if (!agree) tally.fail(tally.scene_mismatch, index, "closest_hit differs from first_hit");

        Expected e = expected_next(shape, point, hit->part, normal, d, size);
        if (!e.judged) continue;
        ++tally.judged;
        if (next && next->t < kMinTravel * size) {
            tally.fail(tally.rehits, index, "re-hit: " + describe(e, next));
            continue;
        }
        bool ok = next.has_value() == e.hit;
        if (ok && e.hit) {
            // Starting δ off the surface changes a chord met at cosine c by at most δ/c.
            double delta = kOffsetBudget * (1.0 + max_abs_component(point));
            double cosine = std::min(std::abs(glm::dot(d, normal)), e.far_cosine);
            double tol = kDistRel * size + 2.0 * delta / cosine;
            ok = std::abs(next->t - e.t) <= tol && next->part == e.part;
        }
        if (!ok) tally.fail(tally.wrong, index, describe(e, next));
    }
    return tally;
}

void check_kind(Kind kind) {
    for (int s = 0; s < static_cast<int>(std::size(kScales)); ++s) {
        for (bool far : {false, true}) {
            Tally t = run_case(kind, s, far);
            INFO(kind_name(kind) << ", size " << kScales[s] << (far ? ", far away" : ", near")
                                 << ": " << t.samples << " rays, " << t.judged << " judged, "
                                 << t.inward << " inward, " << t.from_caps << " from caps");
            INFO(t.first_failure);
            CHECK(t.samples == kRaysPerCase);
            CHECK(t.rehits == 0);
            CHECK(t.wrong == 0);
            CHECK(t.scene_mismatch == 0);
            CHECK(t.skipped_hit == 0);
            // Flat surfaces and the outsides of convex solids are skipped, nothing else.
            const bool skipped =
                kind != Kind::torus && kind != Kind::ellipsoid && kind != Kind::lens;
            if (skipped)
                CHECK(t.skippable >= kRaysPerCase / 5);
            else
                CHECK(t.skippable == 0);
            // Guard the test itself: almost every ray must be judged, half of them inwards.
            CHECK(t.judged >= kRaysPerCase * 9 / 10);
            CHECK(t.inward >= kRaysPerCase * 4 / 10);
            if (kind == Kind::capped) CHECK(t.from_caps >= kRaysPerCase / 20);
        }
    }
}

}  // namespace

TEST_CASE("reintersect: sphere", "[reintersect]") {
    check_kind(Kind::sphere);
}
TEST_CASE("reintersect: capped cylinder, side and caps", "[reintersect]") {
    check_kind(Kind::capped);
}
TEST_CASE("reintersect: open cylinder", "[reintersect]") {
    check_kind(Kind::open);
}
TEST_CASE("reintersect: infinite cylinder", "[reintersect]") {
    check_kind(Kind::infinite);
}
TEST_CASE("reintersect: plane", "[reintersect]") {
    check_kind(Kind::plane);
}
TEST_CASE("reintersect: box", "[reintersect][box]") {
    check_kind(Kind::box);
}
TEST_CASE("reintersect: torus", "[reintersect][torus]") {
    check_kind(Kind::torus);
}
TEST_CASE("reintersect: ellipsoid, a transformed sphere", "[reintersect][transform]") {
    check_kind(Kind::ellipsoid);
}
TEST_CASE("reintersect: lens, a CSG intersection of two spheres", "[reintersect][csg]") {
    check_kind(Kind::lens);
}
