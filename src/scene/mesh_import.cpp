// Mesh triangles into primitives, smooth normals, and the framing of a bare mesh.
#include "scene/mesh_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include "core/file_extension.h"
#include "core/numeric.h"
#include "mesh/read_mesh.h"
#include "mesh/weld.h"

namespace strahl {

namespace {

Vec3 face_normal(const Mesh& m, const std::array<std::int32_t, 3>& t) {
    const Vec3& a = m.positions[static_cast<size_t>(t[0])];
    const Vec3& b = m.positions[static_cast<size_t>(t[1])];
    const Vec3& c = m.positions[static_cast<size_t>(t[2])];
    return glm::cross(b - a, c - a);  // length: twice the area, so sums weigh by area
}

/// Per corner, the area-weighted mean of the normals of the faces around its vertex that lie
/// within the angle of the corner's own face: edges sharper than that stay sharp.
std::vector<std::array<Vec3, 3>> smooth_normals(const Mesh& mesh, double degrees) {
    WeldMap weld = weld_map(mesh.positions);
    // The faces around each welded vertex in increasing order, all in one array: vertex w's
    // are faces[first[w]] .. faces[first[w + 1] - 1] (a vector per vertex cost an allocation
    // each, millions for a large STL file).
    const size_t triangles = mesh.triangles.size();
    std::vector<std::uint32_t> first(weld.kept + 1, 0);
    for (const auto& t : mesh.triangles)
        for (std::int32_t v : t)
            ++first[static_cast<size_t>(weld.index[static_cast<size_t>(v)]) + 1];
    for (size_t w = 0; w < weld.kept; ++w) first[w + 1] += first[w];
    std::vector<std::uint32_t> faces(first.back());
    {
        std::vector<std::uint32_t> next(first.begin(), first.end() - 1);
        for (size_t f = 0; f < triangles; ++f)
            for (std::int32_t v : mesh.triangles[f])
                faces[next[static_cast<size_t>(weld.index[static_cast<size_t>(v)])]++] =
                    static_cast<std::uint32_t>(f);
    }
    std::vector<Vec3> normals(triangles);
    std::vector<double> lengths(triangles);
    for (size_t f = 0; f < triangles; ++f) {
        normals[f] = face_normal(mesh, mesh.triangles[f]);
        lengths[f] = glm::length(normals[f]);
    }
    const double cos_limit = std::cos(radians(degrees));
    std::vector<std::array<Vec3, 3>> out(triangles);
    for (size_t f = 0; f < triangles; ++f) {
        double len_f = lengths[f];
        for (int k = 0; k < 3; ++k) {
            auto v = static_cast<size_t>(mesh.triangles[f][static_cast<size_t>(k)]);
            const auto w = static_cast<size_t>(weld.index[v]);
            Vec3 sum{0.0};
            for (std::uint32_t i = first[w]; i < first[w + 1]; ++i) {
                const size_t g = faces[i];
                double len_g = lengths[g];
                if (len_f > 0.0 && len_g > 0.0 &&
                    glm::dot(normals[f], normals[g]) >= cos_limit * len_f * len_g)
                    sum += normals[g];
            }
            double len = glm::length(sum);
            out[f][static_cast<size_t>(k)] = len > 0.0 ? sum / len : Vec3{0.0};
        }
    }
    return out;
}

}  // namespace

bool is_mesh_file(const std::string& path) {
    const std::string ext = lowercase_extension(path);
    return ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".off";
}

void add_mesh(Scene& scene, Mesh mesh, const MeshPlacement& placement) {
    if (placement.to_world) {
        const Affine& a = *placement.to_world;
        for (Vec3& p : mesh.positions) p = a.point(p);
        Mat3 normal_map = glm::transpose(glm::inverse(a.linear));
        for (Vec3& n : mesh.normals) n = glm::normalize(normal_map * n);
        // A mirroring transform (determinant < 0) turns counter-clockwise corners clockwise,
        // and with them every face normal inwards: the corners are put back in outward order.
        if (glm::determinant(a.linear) < 0.0)
            for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    }
    std::vector<std::array<Vec3, 3>> corner_normals;
    if (placement.smooth_degrees) corner_normals = smooth_normals(mesh, *placement.smooth_degrees);
    const bool file_normals = !placement.smooth_degrees && !mesh.normals.empty();

    std::vector<std::array<Vec3, 3>> corners(mesh.triangles.size());
    for (size_t f = 0; f < mesh.triangles.size(); ++f)
        for (size_t k = 0; k < 3; ++k)
            corners[f][k] = mesh.positions[static_cast<size_t>(mesh.triangles[f][k])];
    if (file_normals) {
        corner_normals.resize(mesh.triangles.size());
        for (size_t f = 0; f < mesh.triangles.size(); ++f)
            for (size_t k = 0; k < 3; ++k)
                corner_normals[f][k] = mesh.normals[static_cast<size_t>(mesh.triangles[f][k])];
    }

    MeshInfo info;
    info.name = placement.name;
    info.file = mesh.source;
    info.loc = placement.loc;
    info.primitive = scene.primitives.size();
    Primitive p;
    p.shape = make_triangle_mesh(std::move(corners), std::move(corner_normals), placement.threads);
    p.material = placement.material;
    p.name = placement.name;
    p.loc = placement.loc;
    scene.primitives.push_back(std::move(p));
    mesh.normals.clear();
    info.mesh = std::move(mesh);
    scene.meshes.push_back(std::move(info));
}

Scene scene_from_mesh_file(const std::string& path, int threads) {
    Mesh mesh = read_mesh(path);
    Scene scene;
    scene.source = path;
    scene.materials.push_back(default_material());
    Material m = default_material();
    m.name = "mesh";
    m.color = Color{0.78, 0.76, 0.72};
    m.diffuse = 0.8;
    m.specular = 0.25;
    m.shininess = 40.0;
    scene.materials.push_back(m);
    MeshPlacement placement;
    placement.name = std::filesystem::path(path).stem().string();
    placement.loc = SourceLoc{path, 0, 0};
    placement.material = 1;
    placement.threads = threads;
    if (mesh.normals.empty()) placement.smooth_degrees = 30.0;
    add_mesh(scene, std::move(mesh), placement);

    // Frame it: from the front, above and to the right, the bounding sphere filling the view.
    Bounds box;
    for (const Vec3& p : scene.meshes.back().mesh.positions) box.expand(p);
    Vec3 centre = box.empty() ? Vec3{0.0} : box.center();
    double radius = box.empty() ? 1.0 : std::max(0.5 * glm::length(box.extent()), kPointMeshRadius);
    Vec3 from = glm::normalize(Vec3{0.55, 0.45, -1.0});
    scene.camera.projection = Projection::perspective;
    scene.camera.fov = 40.0;
    scene.camera.look_at = centre;
    scene.camera.eye = centre + from * (1.15 * radius / std::sin(radians(20.0)));
    scene.camera.up = Vec3{0.0, 1.0, 0.0};
    scene.has_camera = true;
    scene.ambient = Color{0.12};
    Light key;
    key.position = scene.camera.eye + Vec3{radius, 2.0 * radius, 0.0};
    key.intensity = 0.9;
    key.loc = placement.loc;
    scene.lights.push_back(key);
    return scene;
}

}  // namespace strahl
