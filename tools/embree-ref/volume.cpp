// A minimal volume caster for a closed triangle mesh on Embree 3: the reference tools/bench-mesh
// times `strahl volume` against. Benchmark only, built by tools/embree-ref/build, never linked
// into strahl.
//
// strahl's parallel projection at its defaults, with one lattice of N x N in place of its four
// of (N/2) x (N/2): the view direction 40 degrees around and 40 degrees down, a window fitted to
// the vertices' projection times 1.05, N lines along its longer side spaced h apart, the lattice
// turned by 0.309 rad and shifted by (sqrt 2 - 1, sqrt 3 - 1) of a cell, only the lines inside
// the window cast. Each line is one ray whose intersection filter records every crossing and
// rejects it, so the traversal goes on to the end; the crossings, sorted, are walked with a
// winding count (against the triangle's normal enters), and the inside lengths times h^2 add
// up to the volume. 16-ray packets of neighbouring lines (rtcIntersect16), or --packet 1.
//
// Reads binary STL. Prints the volume, the mesh's divergence-theorem volume (in doubles) and
// the times.
//
// Usage: volume MESH.stl [--lattice N (2048)] [--threads T (2)] [--packet 16|1]
#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "volume: %s\n", what.c_str());
    std::exit(2);
}

struct F3 {
    float x, y, z;
};

struct D3 {
    double x = 0, y = 0, z = 0;
};
D3 operator+(D3 a, D3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
D3 operator-(D3 a, D3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
D3 operator*(double s, D3 a) {
    return {s * a.x, s * a.y, s * a.z};
}
double dot(D3 a, D3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
D3 cross(D3 a, D3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
D3 normalize(D3 a) {
    return (1.0 / std::sqrt(dot(a, a))) * a;
}
D3 d3(F3 f) {
    return {f.x, f.y, f.z};
}

// Binary STL as a triangle soup: three vertices per triangle, in the file's order.
std::vector<F3> read_stl(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("cannot read " + path);
    char header[80];
    std::uint32_t count = 0;
    in.read(header, 80);
    in.read(reinterpret_cast<char*>(&count), 4);
    if (!in) fail(path + ": too short for binary STL");
    std::vector<char> body(static_cast<size_t>(count) * 50);
    in.read(body.data(), static_cast<std::streamsize>(body.size()));
    if (!in || in.peek() != EOF) fail(path + ": size does not match its triangle count");
    std::vector<F3> v(static_cast<size_t>(count) * 3);
    for (size_t t = 0; t < count; ++t) std::memcpy(&v[3 * t], body.data() + 50 * t + 12, 36);
    return v;
}

struct Crossing {
    float t;
    int sign;  // +1 entering, -1 leaving
    unsigned prim;
};

// The context a ray carries into the filter: where its crossings go.
struct CollectContext {
    RTCIntersectContext ctx;
    const F3* vertices;
    D3 dir;
    std::vector<Crossing>* lanes;  // one list per ray id
};

void collect(const RTCFilterFunctionNArguments* a) {
    auto* c = reinterpret_cast<CollectContext*>(a->context);
    for (unsigned i = 0; i < a->N; ++i) {
        if (a->valid[i] == 0) continue;
        a->valid[i] = 0;  // rejected: the traversal goes on
        const unsigned prim = RTCHitN_primID(a->hit, a->N, i);
        const F3* v = c->vertices + 3 * static_cast<size_t>(prim);
        D3 n = cross(d3(v[1]) - d3(v[0]), d3(v[2]) - d3(v[0]));
        const double dn = dot(c->dir, n);
        if (dn == 0) continue;  // along the face: no crossing
        c->lanes[RTCRayN_id(a->ray, a->N, i)].push_back(
            Crossing{RTCRayN_tfar(a->ray, a->N, i), dn < 0 ? 1 : -1, prim});
    }
}

// The inside length along one line from its crossings (sorted here). Crossings of one kind
// at one distance (a line through an edge two faces share) count once.
double inside_length(std::vector<Crossing>& xs, double same) {
    std::sort(xs.begin(), xs.end(), [](const Crossing& a, const Crossing& b) { return a.t < b.t; });
    double length = 0, start = 0;
    int winding = 0;
    for (size_t k = 0; k < xs.size(); ++k) {
        if (k > 0 && xs[k].sign == xs[k - 1].sign && xs[k].t - xs[k - 1].t <= same) continue;
        const int before = winding;
        winding += xs[k].sign;
        if (before <= 0 && winding > 0) start = xs[k].t;
        if (before > 0 && winding <= 0) length += xs[k].t - start;
    }
    xs.clear();
    return length;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
    std::string path;
    int n = 2048, threads = 2, packet = 16;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) fail(a + " needs a value");
            return argv[++i];
        };
        if (a == "--lattice")
            n = std::stoi(value());
        else if (a == "--threads")
            threads = std::stoi(value());
        else if (a == "--packet")
            packet = std::stoi(value());
        else if (a == "-h" || a == "--help") {
            std::puts("usage: volume MESH.stl [--lattice N] [--threads T] [--packet 1|16]");
            return 0;
        } else if (!a.empty() && a[0] == '-')
            fail("unknown flag " + a);
        else
            path = a;
    }
    if (path.empty()) fail("no mesh given");
    if (n < 2 || threads < 1 || (packet != 1 && packet != 16))
        fail("bad lattice, threads or packet");

    auto start = std::chrono::steady_clock::now();
    const std::vector<F3> v = read_stl(path);
    const size_t triangles = v.size() / 3;
    if (triangles == 0) fail(path + ": no triangles");
    double divergence = 0;
    for (size_t t = 0; t < triangles; ++t)
        divergence += dot(d3(v[3 * t]), cross(d3(v[3 * t + 1]), d3(v[3 * t + 2])));
    divergence /= 6.0;
    const double read_s = seconds_since(start);

    auto build_start = std::chrono::steady_clock::now();
    const std::string config = "threads=" + std::to_string(threads);
    RTCDevice device = rtcNewDevice(config.c_str());
    if (!device) fail("rtcNewDevice failed");
    RTCScene scene = rtcNewScene(device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    std::vector<unsigned> index(v.size());
    for (size_t k = 0; k < index.size(); ++k) index[k] = static_cast<unsigned>(k);
    // Embree may read 16 bytes at the last vertex: the buffer gets a float of slack.
    std::vector<float> vbuf(3 * v.size() + 1);
    std::memcpy(vbuf.data(), v.data(), v.size() * sizeof(F3));
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vbuf.data(), 0,
                               sizeof(F3), v.size());
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, index.data(), 0,
                               3 * sizeof(unsigned), triangles);
    rtcSetGeometryIntersectFilterFunction(g, collect);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
    const double build_s = seconds_since(build_start);

    // strahl's default view and window (src/volume/view.cpp).
    const double deg = 3.14159265358979323846 / 180.0;
    const double around = 40 * deg, down = 40 * deg;
    const D3 fwd = normalize(
        D3{std::cos(down) * std::sin(around), -std::sin(down), std::cos(down) * std::cos(around)});
    const D3 hint = std::fabs(fwd.y) < 0.9 ? D3{0, 1, 0} : D3{0, 0, 1};
    const D3 right = normalize(cross(fwd, hint));
    const D3 up = cross(right, fwd);
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    D3 blo{INFINITY, INFINITY, INFINITY}, bhi{-INFINITY, -INFINITY, -INFINITY};
    for (const F3& f : v) {
        D3 p = d3(f);
        lo_x = std::min(lo_x, dot(p, right));
        hi_x = std::max(hi_x, dot(p, right));
        lo_y = std::min(lo_y, dot(p, up));
        hi_y = std::max(hi_y, dot(p, up));
        blo = D3{std::min(blo.x, p.x), std::min(blo.y, p.y), std::min(blo.z, p.z)};
        bhi = D3{std::max(bhi.x, p.x), std::max(bhi.y, p.y), std::max(bhi.z, p.z)};
    }
    const double r = 0.5 * std::sqrt(dot(bhi - blo, bhi - blo));
    const D3 centre = 0.5 * (blo + bhi);
    const double mid_x = 0.5 * (lo_x + hi_x), mid_y = 0.5 * (lo_y + hi_y);
    const D3 origin = mid_x * right + mid_y * up + dot(centre, fwd) * fwd - 2.0 * r * fwd;
    const double half_w = 1.05 * 0.5 * (hi_x - lo_x), half_h = 1.05 * 0.5 * (hi_y - lo_y);
    const double h = 2.0 * std::max(half_w, half_h) / n;
    const double angle = 0.309, ca = std::cos(angle), sa = std::sin(angle);
    const double ox = std::sqrt(2.0) - 1.0, oy = std::sqrt(3.0) - 1.0;
    // Lattice point (i, j) sits at ((i + ox) e1 + (j + oy) e2) h, e1 and e2 the turned axes.
    const int reach = static_cast<int>(std::ceil(std::hypot(half_w, half_h) / h)) + 2;
    const double same = 1e-6 * r;

    auto cast_start = std::chrono::steady_clock::now();
    const int rows = 2 * reach + 1;
    std::vector<double> row_volume(static_cast<size_t>(rows), 0.0);
    std::vector<long long> row_rays(static_cast<size_t>(rows), 0);
    std::atomic<int> next_row{0};
    auto worker = [&]() {
        std::vector<Crossing> lanes[16];
        CollectContext c;
        rtcInitIntersectContext(&c.ctx);
        c.ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        c.vertices = v.data();
        c.dir = fwd;
        c.lanes = lanes;
        std::vector<std::pair<double, double>> pts;
        for (int row = next_row++; row < rows; row = next_row++) {
            const double j = row - reach + oy;
            // The lattice points of this row inside the window.
            pts.clear();
            for (int ii = -reach; ii <= reach; ++ii) {
                const double i = ii + ox;
                const double x = (i * ca - j * sa) * h, y = (i * sa + j * ca) * h;
                if (std::fabs(x) <= half_w && std::fabs(y) <= half_h) pts.emplace_back(x, y);
            }
            double sum = 0;
            if (packet == 1) {
                for (auto [x, y] : pts) {
                    D3 o = origin + x * right + y * up;
                    RTCRayHit rh;
                    rh.ray = RTCRay{static_cast<float>(o.x),
                                    static_cast<float>(o.y),
                                    static_cast<float>(o.z),
                                    0,
                                    static_cast<float>(fwd.x),
                                    static_cast<float>(fwd.y),
                                    static_cast<float>(fwd.z),
                                    0,
                                    INFINITY,
                                    0xffffffffu,
                                    0,
                                    0};
                    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                    rtcIntersect1(scene, &c.ctx, &rh);
                    sum += inside_length(lanes[0], same);
                }
            } else {
                for (size_t k0 = 0; k0 < pts.size(); k0 += 16) {
                    alignas(64) RTCRayHit16 rh;
                    alignas(64) int valid[16];
                    for (int k = 0; k < 16; ++k) {
                        const bool on = k0 + static_cast<size_t>(k) < pts.size();
                        auto [x, y] = on ? pts[k0 + static_cast<size_t>(k)] : pts[k0];
                        D3 o = origin + x * right + y * up;
                        valid[k] = on ? -1 : 0;
                        rh.ray.org_x[k] = static_cast<float>(o.x);
                        rh.ray.org_y[k] = static_cast<float>(o.y);
                        rh.ray.org_z[k] = static_cast<float>(o.z);
                        rh.ray.tnear[k] = 0;
                        rh.ray.dir_x[k] = static_cast<float>(fwd.x);
                        rh.ray.dir_y[k] = static_cast<float>(fwd.y);
                        rh.ray.dir_z[k] = static_cast<float>(fwd.z);
                        rh.ray.time[k] = 0;
                        rh.ray.tfar[k] = INFINITY;
                        rh.ray.mask[k] = 0xffffffffu;
                        rh.ray.id[k] = static_cast<unsigned>(k);
                        rh.ray.flags[k] = 0;
                        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
                        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
                    }
                    rtcIntersect16(valid, scene, &c.ctx, &rh);
                    for (int k = 0; k < 16; ++k)
                        if (valid[k]) sum += inside_length(lanes[k], same);
                }
            }
            row_volume[static_cast<size_t>(row)] = sum * h * h;
            row_rays[static_cast<size_t>(row)] = static_cast<long long>(pts.size());
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& th : pool) th.join();
    double volume = 0;
    long long rays = 0;
    for (int row = 0; row < rows; ++row) {
        volume += row_volume[static_cast<size_t>(row)];
        rays += row_rays[static_cast<size_t>(row)];
    }
    const double cast_s = seconds_since(cast_start);
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);

    std::printf("triangles   %zu\n", triangles);
    std::printf("lattice     %d x %d, %lld rays, %s\n", n, n, rays,
                packet == 1 ? "single rays" : "16-ray packets");
    std::printf("volume      %.10f\n", volume);
    std::printf("divergence  %.10f\n", divergence);
    std::printf("relative    %+.2e\n", volume / divergence - 1.0);
    std::printf("read %.4f s, build %.4f s, cast %.4f s\n", read_s, build_s, cast_s);
    return 0;
}
