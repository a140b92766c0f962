// A minimal Whitted ray tracer for NFF scenes on Embree 3: the reference tools/bench-spd times
// strahl against. Benchmark only, built by tools/embree-ref/build, never linked into strahl.
//
// The work is strahl's for NFF (docs/nff.md): depth 5 counting the eye ray, one sample at each
// pixel's centre, a reflected ray for every hit with Ks > 0 or T > 0, a refracted one for
// T > 0 (fixed weights, no Fresnel), no shadow ray toward a light the surface faces away from,
// Lambert and Phong per light with SPD's light intensity sqrt(n) / (2n), ambient 0.1 of that,
// the same camera (vertical field of view edge to edge). Spheres and open cylinders are user
// geometry, polygons are fans of triangles (convex polygons only; a concave one is refused).
// Camera rays go in 16-ray packets (4x4 pixels, rtcIntersect16) and so do their shadow rays
// (rtcOccluded16, light by light); reflected and refracted rays and their shadow rays go one
// by one, as strahl's do. --single sends every ray alone. Floats, as Embree works in them.
//
// Usage: whitted SCENE.nff [--width W] [--height H] [--threads T] [--max-depth D] [-o OUT.ppm]
//                          [--single] [--stats]
#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

struct V3 {
    float x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 operator-(V3 a, V3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator-(V3 a) {
    return {-a.x, -a.y, -a.z};
}
V3 operator*(float s, V3 a) {
    return {s * a.x, s * a.y, s * a.z};
}
V3 operator*(V3 a, V3 b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}
float dot(V3 a, V3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 cross(V3 a, V3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 normalize(V3 a) {
    return (1.0f / std::sqrt(dot(a, a))) * a;
}
V3 reflect(V3 d, V3 n) {
    return d - (2.0f * dot(d, n)) * n;
}
float max_abs(V3 a) {
    return std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)});
}

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "whitted: %s\n", what.c_str());
    std::exit(2);
}

struct Material {
    V3 color{1, 1, 1};
    float kd = 1, ks = 0, shine = 0, t = 0, ior = 1;
};
struct Sphere {
    V3 c;
    float r;
    unsigned material;
};
struct Cylinder {
    V3 base, axis;  // axis: unit
    float length, r;
    unsigned material;
};
struct Light {
    V3 p, color{1, 1, 1};
};

struct Scene {
    V3 background{0, 0, 0};
    V3 from{0, 0, 1}, at{0, 0, 0}, up{0, 1, 0};
    float angle = 45;
    std::vector<Light> lights;
    std::vector<Material> materials{Material{}};
    std::vector<Sphere> spheres;
    std::vector<Cylinder> cylinders;
    std::vector<V3> vertices;
    std::vector<unsigned> triangles;  // three vertex indices each
    std::vector<unsigned> triangle_material;
    std::vector<V3> triangle_normal;
    float ambient = 0, intensity = 0;
};

// NFF as a stream of whitespace-separated tokens, # to the end of the line a comment.
struct Tokens {
    const char* p;
    const char* end;
    bool next(std::string_view& out) {
        for (;;) {
            while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
            if (p < end && *p == '#') {
                while (p < end && *p != '\n') ++p;
                continue;
            }
            break;
        }
        if (p >= end) return false;
        const char* s = p;
        while (p < end && !std::isspace(static_cast<unsigned char>(*p))) ++p;
        out = std::string_view(s, static_cast<size_t>(p - s));
        return true;
    }
    std::string_view word() {
        std::string_view w;
        if (!next(w)) fail("unexpected end of file");
        return w;
    }
    double number() {
        std::string_view w = word();
        double v = 0;
        auto [q, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
        if (ec != std::errc() || q != w.data() + w.size())
            fail("not a number: '" + std::string(w) + "'");
        return v;
    }
    float f() { return static_cast<float>(number()); }
    V3 v3() {
        V3 a;
        a.x = f();
        a.y = f();
        a.z = f();
        return a;
    }
    bool number_follows() {
        const char* save = p;
        std::string_view w;
        bool ok = next(w) && !w.empty() &&
                  (std::isdigit(static_cast<unsigned char>(w[0])) || w[0] == '-' || w[0] == '+' ||
                   w[0] == '.');
        p = save;
        return ok;
    }
};

void add_polygon(Scene& s, const std::vector<V3>& pts) {
    V3 n{0, 0, 0};  // Newell's normal
    for (size_t i = 0; i < pts.size(); ++i) {
        V3 a = pts[i], b = pts[(i + 1) % pts.size()];
        n = n + V3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    }
    if (dot(n, n) == 0.0f) return;  // zero area: nothing to see
    n = normalize(n);
    for (size_t i = 0; i < pts.size(); ++i) {
        V3 a = pts[i], b = pts[(i + 1) % pts.size()], c = pts[(i + 2) % pts.size()];
        if (dot(cross(b - a, c - b), n) < -1e-6f * std::sqrt(dot(b - a, b - a) * dot(c - b, c - b)))
            fail("a concave polygon: this reference cuts polygons into fans");
    }
    const unsigned first = static_cast<unsigned>(s.vertices.size());
    for (const V3& p : pts) s.vertices.push_back(p);
    for (unsigned i = 1; i + 1 < pts.size(); ++i) {
        s.triangles.insert(s.triangles.end(), {first, first + i, first + i + 1});
        s.triangle_material.push_back(static_cast<unsigned>(s.materials.size() - 1));
        s.triangle_normal.push_back(n);
    }
}

Scene read_nff(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("cannot read " + path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    Tokens t{text.data(), text.data() + text.size()};
    Scene s;
    std::string_view w;
    while (t.next(w)) {
        if (w == "v" || w == "hither") {
            if (w == "hither") t.number();
        } else if (w == "b") {
            s.background = t.v3();
        } else if (w == "from") {
            s.from = t.v3();
        } else if (w == "at") {
            s.at = t.v3();
        } else if (w == "up") {
            s.up = t.v3();
        } else if (w == "angle") {
            s.angle = t.f();
        } else if (w == "resolution") {
            t.number();
            t.number();
        } else if (w == "l") {
            Light l;
            l.p = t.v3();
            if (t.number_follows()) l.color = t.v3();
            s.lights.push_back(l);
        } else if (w == "f") {
            Material m;
            m.color = t.v3();
            m.kd = t.f();
            m.ks = t.f();
            m.shine = t.f();
            m.t = t.f();
            m.ior = t.f();
            s.materials.push_back(m);
        } else if (w == "s") {
            Sphere sp;
            sp.c = t.v3();
            sp.r = t.f();
            sp.material = static_cast<unsigned>(s.materials.size() - 1);
            s.spheres.push_back(sp);
        } else if (w == "c") {
            V3 base = t.v3();
            float br = t.f();
            V3 apex = t.v3();
            float ar = t.f();
            if (br != ar) fail("a cone (unequal radii): this reference has open cylinders only");
            Cylinder c;
            c.base = base;
            V3 along = apex - base;
            c.length = std::sqrt(dot(along, along));
            c.axis = (1.0f / c.length) * along;
            c.r = br;
            c.material = static_cast<unsigned>(s.materials.size() - 1);
            s.cylinders.push_back(c);
        } else if (w == "p") {
            int n = static_cast<int>(t.number());
            std::vector<V3> pts(static_cast<size_t>(n));
            for (V3& p : pts) p = t.v3();
            add_polygon(s, pts);
        } else {
            fail("unsupported NFF entity '" + std::string(w) + "'");
        }
    }
    const double n = static_cast<double>(s.lights.size());
    s.intensity = n > 0 ? static_cast<float>(std::sqrt(n) / (2.0 * n)) : 0.5f;
    s.ambient = 0.1f * s.intensity;  // SPD's Ka = 0.1 for every material
    return s;
}

// ---- user geometry: spheres and open cylinders -------------------------------------------------

void sphere_bounds(const RTCBoundsFunctionArguments* a) {
    const Sphere& s = static_cast<const Sphere*>(a->geometryUserPtr)[a->primID];
    *a->bounds_o = RTCBounds{s.c.x - s.r, s.c.y - s.r, s.c.z - s.r, 0,
                             s.c.x + s.r, s.c.y + s.r, s.c.z + s.r, 0};
}

// The roots of a t^2 + 2 b t + c = 0 whose discriminant b^2 - a c is `disc`, the nearest in
// (tnear, tfar), or -1. The discriminant comes from the distance of the line to the axis or
// centre (Ray Tracing Gems, ch. 7): as b^2 - a c it cancels in float when the shape is small
// and far away, and a hit point off by more than the offset shadows itself.
float nearest_root(float a, float b, float c, float disc, float tnear, float tfar) {
    if (disc < 0 || a == 0) return -1;
    const float q = -(b + std::copysign(std::sqrt(disc), b));
    float t0 = q / a, t1 = q != 0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tnear && t0 < tfar) return t0;
    if (t1 > tnear && t1 < tfar) return t1;
    return -1;
}

// The nearest root in (tnear, tfar) of |o + t d - c|^2 = r^2, or -1.
float sphere_root(const Sphere& s, V3 o, V3 d, float tnear, float tfar) {
    const V3 oc = o - s.c;
    const float a = dot(d, d), b = dot(oc, d), c = dot(oc, oc) - s.r * s.r;
    const V3 l = oc - (b / a) * d;
    return nearest_root(a, b, c, a * (s.r * s.r - dot(l, l)), tnear, tfar);
}

// The nearest root in (tnear, tfar) on the open cylinder's side, or -1.
float cylinder_root(const Cylinder& cy, V3 o, V3 d, float tnear, float tfar) {
    V3 oc = o - cy.base;
    float da = dot(d, cy.axis), oa = dot(oc, cy.axis);
    V3 dp = d - da * cy.axis, op = oc - oa * cy.axis;
    const float a = dot(dp, dp), b = dot(op, dp), c = dot(op, op) - cy.r * cy.r;
    if (a == 0) return -1;  // along the axis: never crosses the side
    const V3 l = op - (b / a) * dp;
    const float disc = a * (cy.r * cy.r - dot(l, l));
    // The nearer root first; past the open ends, the farther one (the inside seen).
    float t = nearest_root(a, b, c, disc, tnear, tfar);
    if (t < 0) return -1;
    float h = oa + t * da;
    if (h >= 0 && h <= cy.length) return t;
    t = nearest_root(a, b, c, disc, t, tfar);
    if (t < 0) return -1;
    h = oa + t * da;
    return h >= 0 && h <= cy.length ? t : -1;
}

template <class Shape, float (*root)(const Shape&, V3, V3, float, float)>
void shape_intersect(const RTCIntersectFunctionNArguments* a) {
    const Shape& s = static_cast<const Shape*>(a->geometryUserPtr)[a->primID];
    RTCRayN* ray = RTCRayHitN_RayN(a->rayhit, a->N);
    RTCHitN* hit = RTCRayHitN_HitN(a->rayhit, a->N);
    for (unsigned i = 0; i < a->N; ++i) {
        if (!a->valid[i]) continue;
        V3 o{RTCRayN_org_x(ray, a->N, i), RTCRayN_org_y(ray, a->N, i), RTCRayN_org_z(ray, a->N, i)};
        V3 d{RTCRayN_dir_x(ray, a->N, i), RTCRayN_dir_y(ray, a->N, i), RTCRayN_dir_z(ray, a->N, i)};
        float t = root(s, o, d, RTCRayN_tnear(ray, a->N, i), RTCRayN_tfar(ray, a->N, i));
        if (t < 0) continue;
        RTCRayN_tfar(ray, a->N, i) = t;
        RTCHitN_primID(hit, a->N, i) = a->primID;
        RTCHitN_geomID(hit, a->N, i) = a->geomID;
        RTCHitN_instID(hit, a->N, i, 0) = a->context->instID[0];
        RTCHitN_u(hit, a->N, i) = 0;
        RTCHitN_v(hit, a->N, i) = 0;
        RTCHitN_Ng_x(hit, a->N, i) = 0;  // the shader finds the normal itself
        RTCHitN_Ng_y(hit, a->N, i) = 0;
        RTCHitN_Ng_z(hit, a->N, i) = 1;
    }
}

template <class Shape, float (*root)(const Shape&, V3, V3, float, float)>
void shape_occluded(const RTCOccludedFunctionNArguments* a) {
    const Shape& s = static_cast<const Shape*>(a->geometryUserPtr)[a->primID];
    for (unsigned i = 0; i < a->N; ++i) {
        if (!a->valid[i]) continue;
        RTCRayN* ray = a->ray;
        V3 o{RTCRayN_org_x(ray, a->N, i), RTCRayN_org_y(ray, a->N, i), RTCRayN_org_z(ray, a->N, i)};
        V3 d{RTCRayN_dir_x(ray, a->N, i), RTCRayN_dir_y(ray, a->N, i), RTCRayN_dir_z(ray, a->N, i)};
        if (root(s, o, d, RTCRayN_tnear(ray, a->N, i), RTCRayN_tfar(ray, a->N, i)) >= 0)
            RTCRayN_tfar(ray, a->N, i) = -INFINITY;
    }
}

void cylinder_bounds(const RTCBoundsFunctionArguments* a) {
    const Cylinder& c = static_cast<const Cylinder*>(a->geometryUserPtr)[a->primID];
    V3 top = c.base + c.length * c.axis;
    *a->bounds_o = RTCBounds{std::min(c.base.x, top.x) - c.r, std::min(c.base.y, top.y) - c.r,
                             std::min(c.base.z, top.z) - c.r, 0,
                             std::max(c.base.x, top.x) + c.r, std::max(c.base.y, top.y) + c.r,
                             std::max(c.base.z, top.z) + c.r, 0};
}

// ---- the tracer -------------------------------------------------------------------------------

enum Geom : unsigned { kSpheres = 0, kCylinders = 1, kTriangles = 2 };

struct Counts {
    long long camera_hits = 0, shadow = 0, reflected = 0, refracted = 0;
};

constexpr float kOffsetRel = 1e-5f;  // float: a few hundred ulps off the surface
constexpr float kShadowReach = 1.0f - 1e-5f;

struct Tracer {
    const Scene& s;
    RTCScene scene;
    int max_depth;
    std::vector<unsigned> geom_of;  // Embree geomID -> Geom

    struct Surface {
        V3 p, facing, d, to_eye;
        const Material* m;
        bool front;
    };

    Surface surface(V3 o, V3 d, float t, unsigned geom, unsigned prim) const {
        Surface sf;
        sf.p = o + t * d;
        V3 n;
        switch (geom_of[geom]) {
            case kSpheres: {
                const Sphere& sp = s.spheres[prim];
                n = (1.0f / sp.r) * (sf.p - sp.c);
                sf.m = &s.materials[sp.material];
                break;
            }
            case kCylinders: {
                const Cylinder& c = s.cylinders[prim];
                V3 q = sf.p - c.base;
                n = normalize(q - dot(q, c.axis) * c.axis);
                sf.m = &s.materials[c.material];
                break;
            }
            default: n = s.triangle_normal[prim]; sf.m = &s.materials[s.triangle_material[prim]];
        }
        sf.d = normalize(d);
        sf.to_eye = -sf.d;
        sf.front = dot(sf.d, n) < 0;
        sf.facing = sf.front ? n : -n;
        return sf;
    }

    static V3 offset(V3 p, V3 n) { return p + (kOffsetRel * (1.0f + max_abs(p))) * n; }

    // Lambert and Phong of one light at sf, given the unit direction l to it.
    V3 light_share(const Surface& sf, const Light& light, V3 l, float ndl) const {
        V3 local = (sf.m->kd * ndl) * sf.m->color;
        if (sf.m->ks > 0) {
            float rv = dot(reflect(-l, sf.facing), sf.to_eye);
            if (rv > 0) {
                float spec = sf.m->ks * std::pow(rv, sf.m->shine);
                local = local + V3{spec, spec, spec};
            }
        }
        return s.intensity * (light.color * local);
    }

    V3 direct_single(const Surface& sf, RTCIntersectContext& ctx, Counts& counts) const {
        V3 sum{0, 0, 0};
        for (const Light& light : s.lights) {
            V3 l = normalize(light.p - sf.p);
            float ndl = dot(sf.facing, l);
            if (ndl <= 0) continue;
            ++counts.shadow;
            V3 o = offset(sf.p, sf.facing);
            V3 d = light.p - o;
            RTCRay r{o.x, o.y, o.z, 0, d.x, d.y, d.z, 0, kShadowReach, 0xffffffffu, 0, 0};
            rtcOccluded1(scene, &ctx, &r);
            if (r.tfar >= 0) sum = sum + light_share(sf, light, l, ndl);
        }
        return sum;
    }

    V3 trace(V3 o, V3 d, int depth, RTCIntersectContext& ctx, Counts& counts) const {
        RTCRayHit rh;
        rh.ray = RTCRay{o.x, o.y, o.z, 0, d.x, d.y, d.z, 0, INFINITY, 0xffffffffu, 0, 0};
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &ctx, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return s.background;
        if (depth == 1) ++counts.camera_hits;
        Surface sf = surface(o, d, rh.ray.tfar, rh.hit.geomID, rh.hit.primID);
        return finish(sf, direct_single(sf, ctx, counts), depth, ctx, counts);
    }

    V3 finish(const Surface& sf, V3 direct, int depth, RTCIntersectContext& ctx,
              Counts& counts) const {
        const Material& m = *sf.m;
        V3 result = (s.ambient * m.color) + direct;
        if (depth >= max_depth) return result;
        float w_reflect = m.ks, w_refract = 0;
        bool refracts = false;
        V3 refracted;
        if (m.t > 0) {
            float eta = sf.front ? 1.0f / m.ior : m.ior;
            float c = -dot(sf.d, sf.facing);
            float k = 1 - eta * eta * (1 - c * c);
            if (k < 0) {
                w_reflect += m.t;  // total internal reflection
            } else {
                refracted = eta * sf.d + (eta * c - std::sqrt(k)) * sf.facing;
                refracts = true;
                w_refract = m.t;
            }
        }
        if (w_reflect > 0 || m.t > 0) {
            ++counts.reflected;
            V3 dir = reflect(sf.d, sf.facing);
            result =
                result + w_reflect * trace(offset(sf.p, sf.facing), dir, depth + 1, ctx, counts);
        }
        if (refracts) {
            ++counts.refracted;
            result = result +
                     w_refract * trace(offset(sf.p, -sf.facing), refracted, depth + 1, ctx, counts);
        }
        return result;
    }

    // n camera rays (n <= 16) as one packet, their shadow rays as packets light by light.
    void trace_packet(const V3* dirs, int n, V3* out, RTCIntersectContext& coherent,
                      RTCIntersectContext& incoherent, Counts& counts) const {
        alignas(64) RTCRayHit16 rh;
        alignas(64) int valid[16];
        for (int i = 0; i < 16; ++i) {
            valid[i] = i < n ? -1 : 0;
            V3 d = i < n ? dirs[i] : dirs[0];
            rh.ray.org_x[i] = s.from.x;
            rh.ray.org_y[i] = s.from.y;
            rh.ray.org_z[i] = s.from.z;
            rh.ray.tnear[i] = 0;
            rh.ray.dir_x[i] = d.x;
            rh.ray.dir_y[i] = d.y;
            rh.ray.dir_z[i] = d.z;
            rh.ray.time[i] = 0;
            rh.ray.tfar[i] = INFINITY;
            rh.ray.mask[i] = 0xffffffffu;
            rh.ray.id[i] = static_cast<unsigned>(i);
            rh.ray.flags[i] = 0;
            rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &coherent, &rh);
        Surface sf[16];
        V3 direct[16];
        bool hit[16];
        for (int i = 0; i < n; ++i) {
            hit[i] = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
            direct[i] = V3{0, 0, 0};
            if (!hit[i]) continue;
            ++counts.camera_hits;
            sf[i] = surface(s.from, dirs[i], rh.ray.tfar[i], rh.hit.geomID[i], rh.hit.primID[i]);
        }
        for (const Light& light : s.lights) {
            alignas(64) RTCRay16 sh;
            alignas(64) int sv[16];
            V3 ls[16];
            float ndls[16];
            int cast = 0;
            for (int i = 0; i < 16; ++i) {
                sv[i] = 0;
                sh.tnear[i] = 0;
                sh.tfar[i] = kShadowReach;
                sh.mask[i] = 0xffffffffu;
                sh.time[i] = 0;
                sh.id[i] = static_cast<unsigned>(i);
                sh.flags[i] = 0;
                sh.org_x[i] = sh.org_y[i] = sh.org_z[i] = 0;
                sh.dir_x[i] = sh.dir_y[i] = 0;
                sh.dir_z[i] = 1;
                if (i >= n || !hit[i]) continue;
                ls[i] = normalize(light.p - sf[i].p);
                ndls[i] = dot(sf[i].facing, ls[i]);
                if (ndls[i] <= 0) continue;
                V3 o = offset(sf[i].p, sf[i].facing);
                V3 d = light.p - o;
                sh.org_x[i] = o.x;
                sh.org_y[i] = o.y;
                sh.org_z[i] = o.z;
                sh.dir_x[i] = d.x;
                sh.dir_y[i] = d.y;
                sh.dir_z[i] = d.z;
                sv[i] = -1;
                ++cast;
            }
            if (cast == 0) continue;
            counts.shadow += cast;
            rtcOccluded16(sv, scene, &incoherent, &sh);
            for (int i = 0; i < n; ++i)
                if (sv[i] && sh.tfar[i] >= 0)
                    direct[i] = direct[i] + light_share(sf[i], light, ls[i], ndls[i]);
        }
        for (int i = 0; i < n; ++i)
            out[i] = hit[i] ? finish(sf[i], direct[i], 1, incoherent, counts) : s.background;
    }
};

float srgb(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
    std::string scene_path, out_path;
    int width = 800, height = 800, threads = 2, max_depth = 5;
    bool single = false, stats = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) fail(a + " needs a value");
            return argv[++i];
        };
        if (a == "--width")
            width = std::stoi(value());
        else if (a == "--height")
            height = std::stoi(value());
        else if (a == "--threads")
            threads = std::stoi(value());
        else if (a == "--max-depth")
            max_depth = std::stoi(value());
        else if (a == "-o")
            out_path = value();
        else if (a == "--single")
            single = true;
        else if (a == "--stats")
            stats = true;
        else if (a == "-h" || a == "--help") {
            std::puts(
                "usage: whitted SCENE.nff [--width W] [--height H] [--threads T] "
                "[--max-depth D] [-o OUT.ppm] [--single] [--stats]");
            return 0;
        } else if (!a.empty() && a[0] == '-')
            fail("unknown flag " + a);
        else
            scene_path = a;
    }
    if (scene_path.empty()) fail("no scene given");
    if (width < 1 || height < 1 || threads < 1 || max_depth < 1) fail("bad size, threads or depth");

    auto start = std::chrono::steady_clock::now();
    const Scene s = read_nff(scene_path);
    const double parse_s = seconds_since(start);

    auto build_start = std::chrono::steady_clock::now();
    const std::string config = "threads=" + std::to_string(threads);
    RTCDevice device = rtcNewDevice(config.c_str());
    if (!device) fail("rtcNewDevice failed");
    RTCScene scene = rtcNewScene(device);
    Tracer tr{s, scene, max_depth, {}};
    auto attach = [&](RTCGeometry g, Geom kind) {
        unsigned id = rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);
        if (tr.geom_of.size() <= id) tr.geom_of.resize(id + 1);
        tr.geom_of[id] = kind;
    };
    if (!s.spheres.empty()) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(s.spheres.size()));
        rtcSetGeometryUserData(g, const_cast<Sphere*>(s.spheres.data()));
        rtcSetGeometryBoundsFunction(g, sphere_bounds, nullptr);
        rtcSetGeometryIntersectFunction(g, shape_intersect<Sphere, sphere_root>);
        rtcSetGeometryOccludedFunction(g, shape_occluded<Sphere, sphere_root>);
        rtcCommitGeometry(g);
        attach(g, kSpheres);
    }
    if (!s.cylinders.empty()) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(s.cylinders.size()));
        rtcSetGeometryUserData(g, const_cast<Cylinder*>(s.cylinders.data()));
        rtcSetGeometryBoundsFunction(g, cylinder_bounds, nullptr);
        rtcSetGeometryIntersectFunction(g, shape_intersect<Cylinder, cylinder_root>);
        rtcSetGeometryOccludedFunction(g, shape_occluded<Cylinder, cylinder_root>);
        rtcCommitGeometry(g);
        attach(g, kCylinders);
    }
    if (!s.triangles.empty()) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   s.vertices.data(), 0, sizeof(V3), s.vertices.size());
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   s.triangles.data(), 0, 3 * sizeof(unsigned),
                                   s.triangles.size() / 3);
        rtcCommitGeometry(g);
        attach(g, kTriangles);
    }
    rtcCommitScene(scene);
    const double build_s = seconds_since(build_start);

    // The camera: strahl's frame, a vertical field of view from edge to edge.
    const V3 forward = normalize(s.at - s.from);
    const V3 right = normalize(cross(forward, normalize(s.up)));
    const V3 up = cross(right, forward);
    const float half_h = std::tan(0.5f * s.angle * 3.14159265358979f / 180.0f);
    const float half_w = half_h * static_cast<float>(width) / static_cast<float>(height);
    auto camera_dir = [&](float px, float py) {
        float sx = 2.0f * px / static_cast<float>(width) - 1.0f;
        float sy = 1.0f - 2.0f * py / static_cast<float>(height);
        return normalize(forward + (sx * half_w) * right + (sy * half_h) * up);
    };

    auto render_start = std::chrono::steady_clock::now();
    std::vector<V3> image(static_cast<size_t>(width) * static_cast<size_t>(height));
    constexpr int kTile = 32;
    const int tiles_x = (width + kTile - 1) / kTile, tiles_y = (height + kTile - 1) / kTile;
    std::atomic<int> next_tile{0};
    std::vector<Counts> counts(static_cast<size_t>(threads));
    auto worker = [&](int id) {
        RTCIntersectContext coherent, incoherent;
        rtcInitIntersectContext(&coherent);
        coherent.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcInitIntersectContext(&incoherent);
        Counts& c = counts[static_cast<size_t>(id)];
        for (int t = next_tile++; t < tiles_x * tiles_y; t = next_tile++) {
            const int x0 = (t % tiles_x) * kTile, y0 = (t / tiles_x) * kTile;
            const int x1 = std::min(x0 + kTile, width), y1 = std::min(y0 + kTile, height);
            for (int by = y0; by < y1; by += 4)
                for (int bx = x0; bx < x1; bx += 4) {
                    V3 dirs[16], out[16];
                    int px[16], py[16], n = 0;
                    for (int y = by; y < std::min(by + 4, y1); ++y)
                        for (int x = bx; x < std::min(bx + 4, x1); ++x) {
                            dirs[n] = camera_dir(static_cast<float>(x) + 0.5f,
                                                 static_cast<float>(y) + 0.5f);
                            px[n] = x;
                            py[n++] = y;
                        }
                    if (single)
                        for (int i = 0; i < n; ++i)
                            out[i] = tr.trace(s.from, dirs[i], 1, incoherent, c);
                    else
                        tr.trace_packet(dirs, n, out, coherent, incoherent, c);
                    for (int i = 0; i < n; ++i)
                        image[static_cast<size_t>(py[i]) * static_cast<size_t>(width) +
                              static_cast<size_t>(px[i])] = out[i];
                }
        }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(worker, i);
    worker(0);
    for (auto& th : pool) th.join();
    const double render_s = seconds_since(render_start);

    auto write_start = std::chrono::steady_clock::now();
    if (!out_path.empty()) {
        std::vector<unsigned char> bytes;
        bytes.reserve(image.size() * 3);
        for (const V3& c : image)
            for (float v : {c.x, c.y, c.z})
                bytes.push_back(static_cast<unsigned char>(std::lround(srgb(v) * 255.0f)));
        std::FILE* f = std::fopen(out_path.c_str(), "wb");
        if (!f) fail("cannot write " + out_path);
        std::fprintf(f, "P6\n%d %d\n255\n", width, height);
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
    }
    const double write_s = seconds_since(write_start);

    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
    if (stats) {
        Counts total;
        for (const Counts& c : counts) {
            total.camera_hits += c.camera_hits;
            total.shadow += c.shadow;
            total.reflected += c.reflected;
            total.refracted += c.refracted;
        }
        std::printf("%dx%d, depth %d, %d threads, %s\n", width, height, max_depth, threads,
                    single ? "single rays" : "16-ray packets for camera and shadow rays");
        std::printf("  primitives %zu spheres, %zu cylinders, %zu triangles\n", s.spheres.size(),
                    s.cylinders.size(), s.triangles.size() / 3);
        std::printf("  parse  %.4f s\n  build  %.4f s\n  render %.4f s\n  write  %.4f s\n", parse_s,
                    build_s, render_s, write_s);
        std::printf(
            "  rays   camera %lld (hits %lld), shadow %lld, reflected %lld, refracted %lld\n",
            static_cast<long long>(width) * height, total.camera_hits, total.shadow,
            total.reflected, total.refracted);
    }
    return 0;
}
