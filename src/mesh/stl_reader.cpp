// The STL reader. Which encoding a file uses is decided by its size, then by its first word.
#include "mesh/stl_reader.h"

#include <fmt/format.h>

#include "mesh/byte_reader.h"
#include "mesh/mesh_limits.h"
#include "mesh/text_scanner.h"

namespace strahl {

namespace {

constexpr std::size_t kHeaderBytes = 84;    // 80 bytes of anything, then the count
constexpr std::size_t kTriangleBytes = 50;  // normal, three vertices (float32 each), attribute

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        char c = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
        if (c != b[i]) return false;
    }
    return true;
}

/// ASCII STL starts with the word "solid"; so may a binary header, but a binary file has NUL
/// bytes in its first 84 (in the count, unless it is above 16 million) and text has none.
bool looks_ascii(std::string_view bytes) {
    std::size_t i = bytes.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    while (i < bytes.size() &&
           (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n'))
        ++i;
    if (bytes.size() - i < 5 || !iequals(bytes.substr(i, 5), "solid")) return false;
    std::string_view head = bytes.substr(0, kHeaderBytes);
    return head.find('\0') == std::string_view::npos;
}

Mesh read_binary(std::string_view bytes, const std::string& name) {
    if (bytes.size() < kHeaderBytes)
        throw byte_error(name, bytes.size(),
                         "file too short for a binary STL (84 bytes of header and count) and "
                         "not ASCII STL (which starts with 'solid')");
    std::uint32_t n = load<std::uint32_t>(bytes, 80, std::endian::little);
    if (n > limits::kMaxMeshTriangles)
        throw byte_error(name, 80,
                         fmt::format("triangle count {} is above the limit of {}", n,
                                     limits::kMaxMeshTriangles));
    std::uint64_t expected = kHeaderBytes + std::uint64_t{kTriangleBytes} * n;
    if (bytes.size() < expected) {
        std::size_t whole = (bytes.size() - kHeaderBytes) / kTriangleBytes;
        throw byte_error(name, kHeaderBytes + kTriangleBytes * whole,
                         fmt::format("truncated triangle {} of {} (the file ends at byte {})",
                                     whole + 1, n, bytes.size()));
    }
    if (bytes.size() > expected)
        throw byte_error(
            name, expected,
            fmt::format("{} byte{} after the last of {} triangles (binary STL is "
                        "84 bytes plus 50 per triangle)",
                        bytes.size() - expected, bytes.size() - expected == 1 ? "" : "s", n));
    if (n == 0) throw byte_error(name, 80, "the triangle count is 0: the mesh is empty");

    Mesh mesh;
    mesh.source = name;
    mesh.positions.reserve(std::size_t{3} * n);
    mesh.triangles.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        std::size_t at = kHeaderBytes + kTriangleBytes * i + 12;  // past the facet normal
        for (int corner = 0; corner < 3; ++corner) {
            Vec3 p;
            for (int axis = 0; axis < 3; ++axis, at += 4) {
                float f = load<float>(bytes, at, std::endian::little);
                if (const char* problem = limits::coordinate_problem(f))
                    throw byte_error(
                        name, at,
                        fmt::format("triangle {} of {}: coordinate {} {}", i + 1, n, f, problem));
                p[axis] = f;
            }
            mesh.positions.push_back(p);
        }
        auto first = static_cast<std::int32_t>(3 * i);
        mesh.triangles.push_back({first, first + 1, first + 2});
    }
    return mesh;
}

Mesh read_ascii(std::string_view text, const std::string& name) {
    TextScanner s(text, name, false);
    auto expect = [&](std::string_view word, std::string_view why) {
        TextToken t = s.next();
        if (!iequals(t.text, word))
            s.fail(t, fmt::format("expected '{}'{}, found {}", word, why, describe(t)));
    };
    Mesh mesh;
    mesh.source = name;
    expect("solid", "");
    s.skip_line();  // the solid's name
    TextToken end_solid;
    while (true) {
        TextToken t = s.next();
        if (iequals(t.text, "endsolid")) {
            end_solid = t;
            s.skip_line();
            // Some exporters write one file with several solids in a row.
            TextToken after = s.next();
            if (after.empty()) break;
            if (!iequals(after.text, "solid"))
                s.fail(after, "expected 'solid' or the end of the file after 'endsolid', found " +
                                  describe(after));
            s.skip_line();
            continue;
        }
        if (!iequals(t.text, "facet"))
            s.fail(t, "expected 'facet' or 'endsolid', found " + describe(t));
        if (static_cast<std::int64_t>(mesh.triangles.size()) >= limits::kMaxMeshTriangles)
            s.fail(t, fmt::format("more than {} triangles (the limit)", limits::kMaxMeshTriangles));
        expect("normal", " after 'facet'");
        // The normal must be numbers, but its value is not used (see stl_reader.h).
        for (int i = 0; i < 3; ++i) s.number(s.next(), "a normal component");
        expect("outer", "");
        expect("loop", " after 'outer'");
        auto first = static_cast<std::int32_t>(mesh.positions.size());
        for (int corner = 0; corner < 3; ++corner) {
            expect("vertex", " (a facet has three)");
            Vec3 p;
            for (int axis = 0; axis < 3; ++axis) p[axis] = s.coordinate(s.next());
            mesh.positions.push_back(p);
        }
        mesh.triangles.push_back({first, first + 1, first + 2});
        expect("endloop", " (a facet has exactly three vertices)");
        expect("endfacet", "");
    }
    if (mesh.triangles.empty()) s.fail(end_solid, "ASCII STL file has no facets");
    return mesh;
}

}  // namespace

bool is_binary_stl(std::string_view bytes) {
    if (bytes.size() < kHeaderBytes) return false;
    std::uint32_t n = load<std::uint32_t>(bytes, 80, std::endian::little);
    return bytes.size() == kHeaderBytes + std::uint64_t{kTriangleBytes} * n;
}

Mesh read_stl(std::string_view bytes, const std::string& name) {
    if (!is_binary_stl(bytes) && looks_ascii(bytes)) return read_ascii(bytes, name);
    return read_binary(bytes, name);
}

}  // namespace strahl
