// The mesh encoders the tests write their meshes with. Text formats print the shortest decimal that
// reads back exactly, so a written and re-read mesh has the very same doubles.
#include "encode_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <iterator>

#include "core/file_output.h"

namespace strahl {

namespace {

template <class T>
void append(std::string& out, T value, std::endian order) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (order != std::endian::native) std::reverse(raw, raw + sizeof(T));
    out.append(raw, sizeof(T));
}

const Vec3& corner(const Mesh& mesh, const std::array<std::int32_t, 3>& t, int k) {
    return mesh.positions[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
}

/// The unit normal by the right-hand rule, or zero for a degenerate triangle.
Vec3 facet_normal(const Mesh& mesh, const std::array<std::int32_t, 3>& t) {
    Vec3 a = corner(mesh, t, 0);
    Vec3 n = glm::cross(corner(mesh, t, 1) - a, corner(mesh, t, 2) - a);
    double len = glm::length(n);
    return len > 0.0 ? n / len : Vec3{0.0};
}

}  // namespace

std::string encode_stl_binary(const Mesh& mesh) {
    std::string out = "binary STL written by strahl";
    out.resize(80, ' ');
    append(out, static_cast<std::uint32_t>(mesh.triangles.size()), std::endian::little);
    out.reserve(out.size() + 50 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        Vec3 n = facet_normal(mesh, t);
        for (int axis = 0; axis < 3; ++axis)
            append(out, static_cast<float>(n[axis]), std::endian::little);
        for (int k = 0; k < 3; ++k)
            for (int axis = 0; axis < 3; ++axis)
                append(out, static_cast<float>(corner(mesh, t, k)[axis]), std::endian::little);
        append(out, std::uint16_t{0}, std::endian::little);
    }
    return out;
}

std::string encode_stl_ascii(const Mesh& mesh) {
    std::string out = "solid strahl\n";
    auto it = std::back_inserter(out);
    for (const auto& t : mesh.triangles) {
        Vec3 n = facet_normal(mesh, t);
        fmt::format_to(it, "  facet normal {} {} {}\n    outer loop\n", n.x, n.y, n.z);
        for (int k = 0; k < 3; ++k) {
            const Vec3& p = corner(mesh, t, k);
            fmt::format_to(it, "      vertex {} {} {}\n", p.x, p.y, p.z);
        }
        out += "    endloop\n  endfacet\n";
    }
    out += "endsolid strahl\n";
    return out;
}

std::string encode_ply(const Mesh& mesh, PlyEncoding encoding) {
    bool normals = !mesh.normals.empty();
    const char* format = encoding == PlyEncoding::ascii                  ? "ascii"
                         : encoding == PlyEncoding::binary_little_endian ? "binary_little_endian"
                                                                         : "binary_big_endian";
    std::string out = fmt::format(
        "ply\nformat {} 1.0\ncomment written by strahl\n"
        "element vertex {}\nproperty double x\nproperty double y\n"
        "property double z\n",
        format, mesh.positions.size());
    if (normals) out += "property double nx\nproperty double ny\nproperty double nz\n";
    out += fmt::format("element face {}\nproperty list uchar int vertex_indices\nend_header\n",
                       mesh.triangles.size());
    auto it = std::back_inserter(out);
    std::endian order =
        encoding == PlyEncoding::binary_big_endian ? std::endian::big : std::endian::little;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const Vec3& p = mesh.positions[v];
        if (encoding == PlyEncoding::ascii) {
            fmt::format_to(it, "{} {} {}", p.x, p.y, p.z);
            if (normals)
                fmt::format_to(it, " {} {} {}", mesh.normals[v].x, mesh.normals[v].y,
                               mesh.normals[v].z);
            out += '\n';
            continue;
        }
        for (int axis = 0; axis < 3; ++axis) append(out, p[axis], order);
        if (normals)
            for (int axis = 0; axis < 3; ++axis) append(out, mesh.normals[v][axis], order);
    }
    for (const auto& t : mesh.triangles) {
        if (encoding == PlyEncoding::ascii) {
            fmt::format_to(it, "3 {} {} {}\n", t[0], t[1], t[2]);
            continue;
        }
        append(out, std::uint8_t{3}, order);
        for (std::int32_t i : t) append(out, i, order);
    }
    return out;
}

std::string encode_off(const Mesh& mesh) {
    bool normals = !mesh.normals.empty();
    std::string out = fmt::format("{}\n{} {} 0\n", normals ? "NOFF" : "OFF", mesh.positions.size(),
                                  mesh.triangles.size());
    auto it = std::back_inserter(out);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const Vec3& p = mesh.positions[v];
        fmt::format_to(it, "{} {} {}", p.x, p.y, p.z);
        if (normals)
            fmt::format_to(it, " {} {} {}", mesh.normals[v].x, mesh.normals[v].y,
                           mesh.normals[v].z);
        out += '\n';
    }
    for (const auto& t : mesh.triangles) fmt::format_to(it, "3 {} {} {}\n", t[0], t[1], t[2]);
    return out;
}

std::string encode_obj(const Mesh& mesh) {
    bool normals = !mesh.normals.empty();
    std::string out = "# written by strahl\n";
    auto it = std::back_inserter(out);
    for (const Vec3& p : mesh.positions) fmt::format_to(it, "v {} {} {}\n", p.x, p.y, p.z);
    for (const Vec3& n : mesh.normals) fmt::format_to(it, "vn {} {} {}\n", n.x, n.y, n.z);
    for (const auto& t : mesh.triangles) {
        if (normals)
            fmt::format_to(it, "f {0}//{0} {1}//{1} {2}//{2}\n", t[0] + 1, t[1] + 1, t[2] + 1);
        else
            fmt::format_to(it, "f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    return out;
}

void write_stl_binary(const Mesh& mesh, const std::string& path) {
    write_file_atomically(path, encode_stl_binary(mesh));
}

}  // namespace strahl
