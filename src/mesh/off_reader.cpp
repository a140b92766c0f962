// The OFF reader. Vertices and faces are each one line: a line ends a record, so a face with
// a wrong count is caught at its own line rather than garbling all that follow.
#include "mesh/off_reader.h"

#include <fmt/format.h>

#include <vector>

#include "mesh/face_builder.h"
#include "mesh/mesh_limits.h"
#include "mesh/text_scanner.h"

namespace strahl {

namespace {

// The shortest lines a vertex ("0 0 0\n") and a face ("3 0 1 2\n") can take.
constexpr std::uint64_t kMinVertexBytes = 6;
constexpr std::uint64_t kMinFaceBytes = 8;
// A face may end in a colour: an index into a colour map, RGB or RGBA.
constexpr int kMaxFaceColourValues = 4;
// A vertex's colour (RGBA) and texture coordinates.
constexpr int kMaxVertexExtraValues = 6;

struct OffKind {
    bool normals = false;
    bool extras = false;  ///< colours or texture coordinates follow the coordinates
};

OffKind parse_keyword(TextScanner& s, const TextToken& t) {
    std::string_view k = t.text;
    OffKind kind;
    if (k.starts_with("ST")) {
        kind.extras = true;
        k.remove_prefix(2);
    }
    if (k.starts_with("C")) {
        kind.extras = true;
        k.remove_prefix(1);
    }
    if (k.starts_with("N")) {
        kind.normals = true;
        k.remove_prefix(1);
    }
    if (k == "4OFF" || k == "nOFF" || k == "4nOFF")
        s.fail(t, "OFF files of four or n dimensions are not supported");
    if (k != "OFF") s.fail(t, "expected 'OFF' or the vertex count, found " + describe(t));
    return kind;
}

}  // namespace

Mesh read_off(std::string_view bytes, const std::string& name) {
    TextScanner s(bytes, name, true);
    TextToken first = s.next();
    if (first.empty()) s.fail(first, "the OFF file holds nothing but comments and blank lines");
    OffKind kind;
    TextToken counts = first;
    std::int64_t ignored = 0;
    bool out_of_range = false;
    if (!parse_integer(first.text, ignored, out_of_range)) {
        kind = parse_keyword(s, first);
        counts = s.next_on_line();
        if (counts.text == "BINARY") s.fail(counts, "binary OFF is not supported");
        if (counts.empty()) counts = s.next();
    }
    std::int64_t nv = s.integer(counts, "the vertex count");
    TextToken faces_token = s.next_on_line();
    std::int64_t nf = s.integer(faces_token, "the face count");
    TextToken edges = s.next_on_line();
    if (!edges.empty()) s.integer(edges, "the edge count");
    TextToken extra = s.next_on_line();
    if (!extra.empty())
        s.fail(extra, "unexpected " + describe(extra) + " after the vertex, face and edge counts");

    // The counts against the limits and against the bytes left, before anything is allocated.
    if (nv < 0) s.fail(counts, "the vertex count is negative");
    if (nf < 0) s.fail(faces_token, "the face count is negative");
    if (nv > limits::kMaxMeshVertices)
        s.fail(counts, fmt::format("vertex count {} is above the limit of {}", nv,
                                   limits::kMaxMeshVertices));
    if (nf > limits::kMaxMeshTriangles)
        s.fail(faces_token, fmt::format("face count {} is above the limit of {}", nf,
                                        limits::kMaxMeshTriangles));
    if (nf == 0) s.fail(faces_token, "the OFF file has no faces");
    std::uint64_t left = bytes.size() - s.offset() + 1;  // the last line needs no line feed
    auto unv = static_cast<std::uint64_t>(nv), unf = static_cast<std::uint64_t>(nf);
    if (unv > left / kMinVertexBytes)
        s.fail(counts, fmt::format("vertex count {} is more than the {} bytes that follow can hold",
                                   nv, left - 1));
    if (unf > (left - unv * kMinVertexBytes) / kMinFaceBytes)
        s.fail(faces_token, fmt::format("face count {} is more than the {} bytes that follow can "
                                        "hold after {} vertices",
                                        nf, left - 1, nv));

    Mesh mesh;
    mesh.source = name;
    mesh.positions.reserve(unv);
    if (kind.normals) mesh.normals.reserve(unv);
    mesh.triangles.reserve(unf);
    for (std::int64_t i = 0; i < nv; ++i) {
        TextToken t = s.next();
        if (t.empty())
            s.fail(t,
                   fmt::format("expected vertex {} of {}, found the end of the file", i + 1, nv));
        auto more = [&](const char* what) {
            TextToken u = s.next_on_line();
            if (u.empty())
                s.fail(u, fmt::format("vertex {} of {} ends early: expected {}, found the end of "
                                      "the line",
                                      i + 1, nv, what));
            return u;
        };
        Vec3 p{s.coordinate(t), s.coordinate(more("y")), s.coordinate(more("z"))};
        mesh.positions.push_back(p);
        if (kind.normals) {
            Vec3 n;
            for (int axis = 0; axis < 3; ++axis)
                n[axis] = s.coordinate(more("a normal component"), "normal component");
            mesh.normals.push_back(n);
        }
        int extras = 0;
        for (TextToken u = s.next_on_line(); !u.empty(); u = s.next_on_line()) {
            if (!kind.extras || ++extras > kMaxVertexExtraValues)
                s.fail(u, fmt::format("unexpected {} after the coordinates of vertex {} (one "
                                      "vertex per line)",
                                      describe(u), i + 1));
            s.number(u, "a colour or texture value");
        }
    }

    std::vector<std::int32_t> corners;
    FaceBuilder builder;
    std::int64_t triangles = 0;
    for (std::int64_t f = 0; f < nf; ++f) {
        TextToken t = s.next();
        if (t.empty())
            s.fail(t, fmt::format("expected face {} of {}, found the end of the file", f + 1, nf));
        std::int64_t n = s.integer(t, "the number of the face's vertices");
        if (n < 3) s.fail(t, fmt::format("a face needs at least 3 vertices, found {}", n));
        if (n > limits::kMaxFaceCorners)
            s.fail(t, fmt::format("a face may have at most {} vertices, found {}",
                                  limits::kMaxFaceCorners, n));
        triangles += n - 2;
        if (triangles > limits::kMaxMeshTriangles)
            s.fail(t, fmt::format("more than {} triangles (the limit)", limits::kMaxMeshTriangles));
        corners.clear();
        for (std::int64_t k = 0; k < n; ++k) {
            TextToken u = s.next_on_line();
            if (u.empty())
                s.fail(u, fmt::format("face {} of {} ends after {} of its {} vertex indices", f + 1,
                                      nf, k, n));
            std::int64_t index = s.integer(u, "a vertex index");
            if (index < 0 || index >= nv)
                s.fail(u, fmt::format("vertex index {} is out of range (there are {} vertices)",
                                      index, nv));
            corners.push_back(static_cast<std::int32_t>(index));
        }
        builder.add(mesh, corners);
        int colour = 0;
        for (TextToken u = s.next_on_line(); !u.empty(); u = s.next_on_line()) {
            if (++colour > kMaxFaceColourValues)
                s.fail(u, fmt::format("unexpected {} after face {}'s {} vertex indices and colour "
                                      "(one face per line)",
                                      describe(u), f + 1, n));
            s.number(u, "a colour value");
        }
    }
    TextToken after = s.next();
    if (!after.empty()) s.fail(after, "unexpected " + describe(after) + " after the last face");
    builder.finish(mesh);
    return mesh;
}

}  // namespace strahl
