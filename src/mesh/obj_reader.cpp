// The OBJ reader. tinyobjloader is lenient where strahl must not be: "v nan 1 2" becomes
// (0, 1, 2), "f 1 2" is dropped with a warning and an index past the last vertex is a warning
// naming the file's last line. So every statement is checked here first, with positions;
// tinyobjloader then builds the arrays from a file known to be good.
#include "mesh/obj_reader.h"

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "mesh/face_builder.h"
#include "mesh/mesh_limits.h"
#include "mesh/text_scanner.h"

namespace strahl {

namespace {

/// tinyobjloader stores a face's vertex count in an unsigned char.
constexpr std::int64_t kMaxFaceVertices = 255;

/// Statements that carry nothing a triangle mesh needs: read past, whatever they hold.
constexpr std::array<std::string_view, 34> kIgnored{
    "l",      "p",     "g",     "o",     "s",          "mtllib",    "usemtl",   "cstype", "deg",
    "bmat",   "step",  "curv",  "curv2", "surf",       "parm",      "trim",     "hole",   "scrv",
    "sp",     "end",   "con",   "mg",    "bevel",      "c_interp",  "d_interp", "lod",    "maplib",
    "usemap", "ctech", "stech", "call",  "shadow_obj", "trace_obj", "vw"};

struct ObjCounts {
    std::int64_t positions = 0, normals = 0, texcoords = 0;
    std::int64_t faces = 0, triangles = 0;
};

/// The numbers after 'vn', 'vt' or 'vp' (or after a vertex's x y z, `n` of them read already):
/// at least `least`, at most `most`.
void check_numbers(TextScanner& s, const TextToken& keyword, int least, int most, bool finite,
                   int n = 0) {
    for (TextToken t = s.next_on_line(); !t.empty(); t = s.next_on_line()) {
        if (++n > most)
            s.fail(t, fmt::format("unexpected {}: '{}' takes at most {} numbers", describe(t),
                                  keyword.text, most));
        if (finite)
            s.coordinate(t, "normal component");
        else
            s.number(t, "a number");
    }
    if (n < least) {
        TextToken end = s.next_on_line();
        s.fail(end, fmt::format("'{}' needs {} numbers, found {}", keyword.text, least, n));
    }
}

/// One index of a face corner: 1-based, or negative counting back from the last one defined.
void check_index(TextScanner& s, const TextToken& corner, std::string_view text,
                 std::int64_t defined, std::string_view what) {
    std::int64_t i = 0;
    bool out_of_range = false;
    if (!parse_integer(text, i, out_of_range) || out_of_range)
        s.fail(corner, fmt::format("expected a face corner (v, v/vt, v//vn or v/vt/vn), found {}",
                                   describe(corner)));
    if (i == 0) s.fail(corner, fmt::format("{} index 0 is invalid (OBJ counts from 1)", what));
    if (i > defined || -i > defined)
        s.fail(corner, fmt::format("{} index {} refers to no {} ({} defined before this line)",
                                   what, i, what, defined));
}

void check_corner(TextScanner& s, const TextToken& corner, const ObjCounts& c) {
    std::string_view parts[3];
    int n = 0;
    std::string_view rest = corner.text;
    for (; n < 3; ++n) {
        std::size_t slash = rest.find('/');
        parts[n] = rest.substr(0, slash);
        if (slash == std::string_view::npos) break;
        rest.remove_prefix(slash + 1);
    }
    if (n == 3 || (n >= 1 && parts[n].empty()))
        s.fail(corner, fmt::format("expected a face corner (v, v/vt, v//vn or v/vt/vn), found {}",
                                   describe(corner)));
    check_index(s, corner, parts[0], c.positions, "vertex");
    if (n >= 1 && !parts[1].empty())
        check_index(s, corner, parts[1], c.texcoords, "texture coordinate");
    if (n == 2) check_index(s, corner, parts[2], c.normals, "normal");
}

/// tinyobjloader separates with spaces and tabs only and ends a line at '\r': a vertical tab or
/// form feed (white space to the scanner) or a lone '\r' would make the two read different
/// statements (found by fuzzing: "f \v1 3 1" gave a corner past the last vertex).
void check_separators(std::string_view text, const std::string& name) {
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        auto u = static_cast<unsigned char>(c);
        // A binary byte earlier in the file is the scanner's to report.
        if ((u < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\v' && c != '\f') ||
            u == 0x7f)
            return;
        bool lone_cr = c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n');
        if (c == '\v' || c == '\f' || lone_cr)
            throw InputError(SourceLoc{name, line, static_cast<int>(i - line_start) + 1},
                             fmt::format("unexpected byte 0x{:02x}: OBJ separates with spaces "
                                         "and tabs and ends lines with '\\n'",
                                         static_cast<unsigned char>(c)));
        if (c == '\n') {
            ++line;
            line_start = i + 1;
        }
    }
}

/// Every statement, checked the way strahl checks its own formats.
ObjCounts check(std::string_view text, const std::string& name) {
    check_separators(text, name);
    TextScanner s(text, name, true);
    ObjCounts c;
    for (TextToken k = s.next(); !k.empty(); k = s.next()) {
        if (k.text == "v") {
            if (c.positions >= limits::kMaxMeshVertices)
                s.fail(k,
                       fmt::format("more than {} vertices (the limit)", limits::kMaxMeshVertices));
            for (int axis = 0; axis < 3; ++axis) {
                TextToken t = s.next_on_line();
                if (t.empty())
                    s.fail(t, fmt::format("a vertex needs x, y and z, found {} numbers", axis));
                s.coordinate(t);
            }
            // Then a weight w, or a colour r g b (a common extension).
            check_numbers(s, k, 3, 6, false, 3);
            ++c.positions;
        } else if (k.text == "vn") {
            check_numbers(s, k, 3, 3, true);
            ++c.normals;
        } else if (k.text == "vt") {
            check_numbers(s, k, 1, 3, false);
            ++c.texcoords;
        } else if (k.text == "vp") {
            check_numbers(s, k, 1, 3, false);
        } else if (k.text == "f") {
            std::int64_t n = 0;
            for (TextToken t = s.next_on_line(); !t.empty(); t = s.next_on_line(), ++n) {
                if (n == kMaxFaceVertices)
                    s.fail(t, fmt::format("a face may have at most {} vertices", kMaxFaceVertices));
                check_corner(s, t, c);
            }
            if (n < 3) s.fail(k, fmt::format("a face needs at least 3 vertices, found {}", n));
            c.triangles += n - 2;
            if (c.triangles > limits::kMaxMeshTriangles)
                s.fail(k, fmt::format("more than {} triangles (the limit)",
                                      limits::kMaxMeshTriangles));
            ++c.faces;
        } else if (std::find(kIgnored.begin(), kIgnored.end(), k.text) != kIgnored.end()) {
            s.skip_line();
        } else {
            s.fail(k, "unknown OBJ statement " + describe(k));
        }
    }
    if (c.faces == 0) throw InputError(SourceLoc{name, 0, 0}, "the OBJ file has no faces");
    return c;
}

/// The line of the `index`-th (0-based) statement starting with `keyword`, or 0: only needed
/// for the message when tinyobjloader reads a number differently from the check.
int line_of_statement(std::string_view text, std::string_view keyword, std::size_t index) {
    int line = 1;
    std::size_t seen = 0;
    for (std::size_t at = 0; at < text.size(); ++line) {
        std::size_t end = std::min(text.find('\n', at), text.size());
        std::string_view l = text.substr(at, end - at);
        std::size_t first = l.find_first_not_of(" \t");
        if (first != std::string_view::npos) {
            l.remove_prefix(first);
            std::string_view word = l.substr(0, l.find_first_of(" \t\r"));
            if (word == keyword && seen++ == index) return line;
        }
        at = end + 1;
    }
    return 0;
}

/// tinyobjloader parses numbers with its own code: "0e707107" is 0 to the check (and to C++)
/// but 0·10^707107 = NaN to it (found by fuzzing). Whatever it makes of a number must still
/// be finite.
void check_parsed(std::string_view text, const std::string& name,
                  const std::vector<tinyobj::real_t>& values, std::string_view keyword,
                  const char* what) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (std::isfinite(values[i])) continue;
        std::size_t statement = i / 3;
        throw InputError(SourceLoc{name, line_of_statement(text, keyword, statement), 1},
                         fmt::format("tinyobjloader reads this {} as ({}, {}, {}): write its "
                                     "numbers without extreme exponents",
                                     what, values[3 * statement], values[3 * statement + 1],
                                     values[3 * statement + 2]));
    }
}

/// Normals per position, if the file's per-corner normals allow it (see obj_reader.h).
std::vector<Vec3> vertex_normals(const tinyobj::attrib_t& attrib,
                                 const std::vector<tinyobj::shape_t>& shapes, std::size_t count) {
    if (attrib.normals.empty()) return {};
    std::vector<int> normal_of(count, -1);
    for (const tinyobj::shape_t& shape : shapes)
        for (const tinyobj::index_t& corner : shape.mesh.indices) {
            if (corner.normal_index < 0) return {};
            int& n = normal_of[static_cast<std::size_t>(corner.vertex_index)];
            if (n >= 0 && n != corner.normal_index) return {};
            n = corner.normal_index;
        }
    std::vector<Vec3> normals(count, Vec3{0.0});
    for (std::size_t v = 0; v < count; ++v) {
        if (normal_of[v] < 0) continue;
        auto at = 3 * static_cast<std::size_t>(normal_of[v]);
        normals[v] = Vec3{attrib.normals[at], attrib.normals[at + 1], attrib.normals[at + 2]};
    }
    return normals;
}

}  // namespace

Mesh read_obj(std::string_view bytes, const std::string& name) {
    ObjCounts counts = check(bytes, name);

    tinyobj::ObjReaderConfig config;
    config.triangulate = false;  // cut by FaceBuilder, as for the other formats
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // tinyobjloader would take a byte order mark for part of the first statement.
    if (bytes.starts_with("\xEF\xBB\xBF")) bytes.remove_prefix(3);
    if (!reader.ParseFromString(std::string(bytes), "", config)) {
        std::string why = reader.Error();
        while (!why.empty() && (why.back() == '\n' || why.back() == '.')) why.pop_back();
        throw InputError(SourceLoc{name, 0, 0}, "tinyobjloader: " + why);
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const std::vector<tinyobj::shape_t>& shapes = reader.GetShapes();
    check_parsed(bytes, name, attrib.vertices, "v", "vertex");
    check_parsed(bytes, name, attrib.normals, "vn", "normal");

    Mesh mesh;
    mesh.source = name;
    std::size_t count = attrib.vertices.size() / 3;
    mesh.positions.reserve(count);
    for (std::size_t v = 0; v < count; ++v)
        mesh.positions.push_back(
            Vec3{attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]});
    mesh.triangles.reserve(static_cast<std::size_t>(counts.triangles));
    std::int64_t faces = 0;
    std::vector<std::int32_t> corners;
    FaceBuilder builder;
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t at = 0;
        for (unsigned char n : shape.mesh.num_face_vertices) {
            corners.clear();
            for (std::size_t k = 0; k < n; ++k) {
                std::int32_t v = shape.mesh.indices[at + k].vertex_index;
                // The check above should make this impossible; should the two parsers ever
                // disagree again, a bad index must not reach code that trusts it.
                if (v < 0 || static_cast<std::size_t>(v) >= count)
                    throw InputError(SourceLoc{name, 0, 0},
                                     fmt::format("tinyobjloader read vertex index {} in face {}, "
                                                 "outside the {} vertices strahl counted",
                                                 v + 1, faces + 1, count));
                corners.push_back(v);
            }
            builder.add(mesh, corners);
            at += n;
            ++faces;
        }
    }
    // The check and tinyobjloader must agree on what the file holds.
    if (static_cast<std::int64_t>(count) != counts.positions || faces != counts.faces)
        throw InputError(SourceLoc{name, 0, 0},
                         fmt::format("tinyobjloader read {} vertices and {} faces where strahl "
                                     "counted {} and {}",
                                     count, faces, counts.positions, counts.faces));
    builder.finish(mesh);
    mesh.normals = vertex_normals(attrib, shapes, count);
    return mesh;
}

}  // namespace strahl
