// The PLY reader: the header is text (positions are line:col), the body ASCII (line:col) or
// binary (byte offsets).
#include "mesh/ply_reader.h"

#include <fmt/format.h>

#include <array>
#include <vector>

#include "mesh/byte_reader.h"
#include "mesh/face_builder.h"
#include "mesh/mesh_limits.h"
#include "mesh/text_scanner.h"

namespace strahl {

namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct PlyTypeName {
    std::string_view name;
    PlyType type;
};

// The original names and the sized ones later writers use.
constexpr std::array<PlyTypeName, 16> kTypeNames{{
    {"char", PlyType::int8},
    {"int8", PlyType::int8},
    {"uchar", PlyType::uint8},
    {"uint8", PlyType::uint8},
    {"short", PlyType::int16},
    {"int16", PlyType::int16},
    {"ushort", PlyType::uint16},
    {"uint16", PlyType::uint16},
    {"int", PlyType::int32},
    {"int32", PlyType::int32},
    {"uint", PlyType::uint32},
    {"uint32", PlyType::uint32},
    {"float", PlyType::float32},
    {"float32", PlyType::float32},
    {"double", PlyType::float64},
    {"float64", PlyType::float64},
}};

std::size_t size_of(PlyType t) {
    switch (t) {
        case PlyType::int8:
        case PlyType::uint8: return 1;
        case PlyType::int16:
        case PlyType::uint16: return 2;
        case PlyType::int32:
        case PlyType::uint32:
        case PlyType::float32: return 4;
        case PlyType::float64: return 8;
    }
    return 0;
}

bool is_integer(PlyType t) {
    return t != PlyType::float32 && t != PlyType::float64;
}

std::string_view name_of(PlyType t) {
    for (const PlyTypeName& n : kTypeNames)
        if (n.type == t) return n.name;
    return "?";
}

enum class PlyFormat { ascii, little_endian, big_endian };

struct PlyProperty {
    std::string name;
    TextToken token;  ///< the name, for messages
    bool list = false;
    PlyType count_type = PlyType::uint8;
    PlyType type = PlyType::float32;  ///< of the value, or of a list's items
};

struct PlyElement {
    std::string name;
    TextToken token;
    TextToken count_token;
    std::int64_t count = 0;
    std::vector<PlyProperty> properties;

    int find(std::string_view property) const {
        for (std::size_t i = 0; i < properties.size(); ++i)
            if (properties[i].name == property) return static_cast<int>(i);
        return -1;
    }
};

struct PlyHeader {
    PlyFormat format = PlyFormat::ascii;
    std::vector<PlyElement> elements;
    std::size_t body = 0;  ///< offset of the first byte after end_header's line
    int body_line = 1;
    TextToken end;  ///< the end_header token
};

/// What a vertex property is for.
enum class Role { none, x, y, z, nx, ny, nz };

void end_of_header_line(TextScanner& s, std::string_view keyword) {
    TextToken extra = s.next_on_line();
    if (!extra.empty())
        s.fail(extra,
               fmt::format("unexpected {} at the end of the '{}' line", describe(extra), keyword));
    s.skip_line();
}

PlyType parse_type(TextScanner& s, const TextToken& t) {
    if (t.empty()) s.fail(t, "expected a property type, found " + describe(t));
    for (const PlyTypeName& n : kTypeNames)
        if (t.text == n.name) return n.type;
    s.fail(t, "unknown PLY property type " + describe(t));
}

PlyHeader read_header(std::string_view bytes, const std::string& name) {
    TextScanner s(bytes, name, false);
    if (!bytes.starts_with("ply\n") && !bytes.starts_with("ply\r\n"))
        s.fail(TextToken{{}, 1, 1, false}, "not a PLY file: the first line must be 'ply'");
    s.skip_line();
    PlyHeader h;
    bool have_format = false;
    while (true) {
        TextToken k = s.next();
        if (k.empty()) s.fail(k, "the PLY header has no 'end_header' line");
        if (k.text == "comment" || k.text == "obj_info") {
            s.skip_line();
        } else if (k.text == "format") {
            if (have_format) s.fail(k, "second 'format' line");
            TextToken f = s.next_on_line();
            if (f.text == "ascii")
                h.format = PlyFormat::ascii;
            else if (f.text == "binary_little_endian")
                h.format = PlyFormat::little_endian;
            else if (f.text == "binary_big_endian")
                h.format = PlyFormat::big_endian;
            else
                s.fail(f, "unknown PLY format " + describe(f) +
                              " (expected ascii, binary_little_endian or binary_big_endian)");
            TextToken version = s.next_on_line();
            if (version.text != "1.0")
                s.fail(version, "unsupported PLY version " + describe(version) + " (expected 1.0)");
            have_format = true;
            end_of_header_line(s, "format");
        } else if (k.text == "element") {
            PlyElement e;
            e.token = s.next_on_line();
            if (e.token.empty())
                s.fail(e.token, "expected an element name, found " + describe(e.token));
            e.name = std::string(e.token.text);
            for (const PlyElement& other : h.elements)
                if (other.name == e.name) s.fail(e.token, "second element " + describe(e.token));
            e.count_token = s.next_on_line();
            e.count = s.integer(e.count_token, "an element count");
            if (e.count < 0)
                s.fail(e.count_token, "element count " + describe(e.count_token) + " is negative");
            h.elements.push_back(std::move(e));
            end_of_header_line(s, "element");
        } else if (k.text == "property") {
            if (h.elements.empty()) s.fail(k, "'property' before any 'element' line");
            PlyProperty p;
            TextToken t = s.next_on_line();
            if (t.text == "list") {
                p.list = true;
                TextToken count_type = s.next_on_line();
                p.count_type = parse_type(s, count_type);
                if (!is_integer(p.count_type))
                    s.fail(count_type, "a list's length must have an integer type, not " +
                                           describe(count_type));
                p.type = parse_type(s, s.next_on_line());
            } else {
                p.type = parse_type(s, t);
            }
            p.token = s.next_on_line();
            if (p.token.empty())
                s.fail(p.token, "expected a property name, found " + describe(p.token));
            p.name = std::string(p.token.text);
            PlyElement& e = h.elements.back();
            if (e.find(p.name) >= 0)
                s.fail(p.token,
                       "element '" + e.name + "' has a second property " + describe(p.token));
            e.properties.push_back(std::move(p));
            end_of_header_line(s, "property");
        } else if (k.text == "end_header") {
            h.end = k;
            TextToken extra = s.next_on_line();
            if (!extra.empty())
                s.fail(extra, "unexpected " + describe(extra) + " after 'end_header'");
            s.skip_line();
            h.body = s.offset();
            h.body_line = s.line();
            break;
        } else {
            s.fail(k, "unknown PLY header keyword " + describe(k));
        }
    }
    if (!have_format) s.fail(h.end, "the PLY header has no 'format' line");
    return h;
}

/// The elements' counts against the bytes that follow the header, before anything is
/// allocated: an entry takes at least one byte per value in binary (counting a list as its
/// length) and two in ASCII (a digit and a separator).
void check_counts(const PlyHeader& h, std::size_t body_bytes, const std::string& name) {
    std::uint64_t left = body_bytes + (h.format == PlyFormat::ascii ? 1 : 0);  // no last '\n'
    for (const PlyElement& e : h.elements) {
        std::uint64_t least = 0;
        for (const PlyProperty& p : e.properties)
            least += h.format == PlyFormat::ascii ? 2 : size_of(p.list ? p.count_type : p.type);
        if (least == 0) continue;
        auto count = static_cast<std::uint64_t>(e.count);
        if (count > left / least)
            throw token_error(
                name, e.count_token,
                fmt::format("element '{}' claims {} entries, more than the {} bytes after the "
                            "header can hold",
                            e.name, e.count, body_bytes));
        left -= count * least;
    }
}

/// Where the vertex and face data are, checked against the limits.
struct MeshLayout {
    const PlyElement* vertex = nullptr;
    const PlyElement* face = nullptr;
    std::vector<Role> roles;  ///< per vertex property
    bool normals = false;
    int indices = -1;  ///< the face property with the vertex indices
};

MeshLayout find_layout(const PlyHeader& h, const std::string& name) {
    auto fail = [&](const TextToken& t, const std::string& message) {
        throw token_error(name, t, message);
    };
    MeshLayout m;
    for (const PlyElement& e : h.elements) {
        if (e.name == "vertex") m.vertex = &e;
        if (e.name == "face") m.face = &e;
    }
    if (!m.vertex) fail(h.end, "the PLY file has no 'vertex' element");
    if (!m.face) fail(h.end, "the PLY file has no 'face' element (a point cloud is not a mesh)");
    const PlyElement& v = *m.vertex;
    m.roles.assign(v.properties.size(), Role::none);
    constexpr std::array<std::pair<std::string_view, Role>, 6> kRoles{{{"x", Role::x},
                                                                       {"y", Role::y},
                                                                       {"z", Role::z},
                                                                       {"nx", Role::nx},
                                                                       {"ny", Role::ny},
                                                                       {"nz", Role::nz}}};
    int normal_count = 0;
    for (const auto& [property, role] : kRoles) {
        int i = v.find(property);
        bool normal = role == Role::nx || role == Role::ny || role == Role::nz;
        if (i < 0) {
            if (!normal)
                fail(v.token, fmt::format("element 'vertex' has no property '{}'", property));
            continue;
        }
        const PlyProperty& p = v.properties[static_cast<std::size_t>(i)];
        if (p.list)
            fail(p.token,
                 fmt::format("property '{}' of 'vertex' must be a number, not a list", property));
        m.roles[static_cast<std::size_t>(i)] = role;
        normal_count += normal ? 1 : 0;
    }
    // Normals are optional; one or two of nx ny nz alone are not normals.
    m.normals = normal_count == 3;
    if (!m.normals)
        for (Role& r : m.roles)
            if (r == Role::nx || r == Role::ny || r == Role::nz) r = Role::none;

    const PlyElement& f = *m.face;
    m.indices = f.find("vertex_indices");
    if (m.indices < 0) m.indices = f.find("vertex_index");
    if (m.indices < 0) fail(f.token, "element 'face' has no property 'vertex_indices'");
    const PlyProperty& list = f.properties[static_cast<std::size_t>(m.indices)];
    if (!list.list) fail(list.token, "property '" + list.name + "' of 'face' must be a list");
    for (PlyType t : {list.count_type, list.type})
        if (!is_integer(t))
            fail(list.token, fmt::format("property '{}' of 'face' must be a list of integers, "
                                         "not of '{}'",
                                         list.name, name_of(t)));

    if (v.count > limits::kMaxMeshVertices)
        fail(v.count_token, fmt::format("vertex count {} is above the limit of {}", v.count,
                                        limits::kMaxMeshVertices));
    if (f.count > limits::kMaxMeshTriangles)
        fail(f.count_token, fmt::format("face count {} is above the limit of {}", f.count,
                                        limits::kMaxMeshTriangles));
    if (f.count == 0) fail(f.count_token, "the PLY file has no faces");
    return m;
}

Mesh start_mesh(const MeshLayout& m, const std::string& name) {
    Mesh mesh;
    mesh.source = name;
    mesh.positions.reserve(static_cast<std::size_t>(m.vertex->count));
    if (m.normals) mesh.normals.reserve(static_cast<std::size_t>(m.vertex->count));
    mesh.triangles.reserve(static_cast<std::size_t>(m.face->count));
    return mesh;
}

void store(Vec3& position, Vec3& normal, Role role, double value) {
    switch (role) {
        case Role::x: position.x = value; break;
        case Role::y: position.y = value; break;
        case Role::z: position.z = value; break;
        case Role::nx: normal.x = value; break;
        case Role::ny: normal.y = value; break;
        case Role::nz: normal.z = value; break;
        case Role::none: break;
    }
}

// ---- Binary bodies.

class BinaryBody {
public:
    BinaryBody(std::string_view bytes, std::endian order) : bytes_(bytes), order_(order) {}

    bool has(std::size_t at, std::uint64_t n) const { return n <= bytes_.size() - at; }

    std::int64_t integer(std::size_t at, PlyType t) const {
        switch (t) {
            case PlyType::int8: return load<std::int8_t>(bytes_, at, order_);
            case PlyType::uint8: return load<std::uint8_t>(bytes_, at, order_);
            case PlyType::int16: return load<std::int16_t>(bytes_, at, order_);
            case PlyType::uint16: return load<std::uint16_t>(bytes_, at, order_);
            case PlyType::int32: return load<std::int32_t>(bytes_, at, order_);
            case PlyType::uint32: return load<std::uint32_t>(bytes_, at, order_);
            case PlyType::float32:
            case PlyType::float64: break;
        }
        return 0;
    }
    double real(std::size_t at, PlyType t) const {
        if (t == PlyType::float32) return load<float>(bytes_, at, order_);
        if (t == PlyType::float64) return load<double>(bytes_, at, order_);
        return static_cast<double>(integer(at, t));
    }

private:
    std::string_view bytes_;
    std::endian order_;
};

Mesh read_binary_body(std::string_view bytes, const PlyHeader& h, const MeshLayout& m,
                      const std::string& name) {
    BinaryBody body(bytes,
                    h.format == PlyFormat::big_endian ? std::endian::big : std::endian::little);
    Mesh mesh = start_mesh(m, name);
    FaceBuilder builder;
    std::vector<std::int32_t> corners;
    std::int64_t triangles = 0;
    std::size_t at = h.body;
    for (const PlyElement& e : h.elements) {
        if (e.properties.empty()) continue;
        bool vertex = &e == m.vertex, face = &e == m.face;
        for (std::int64_t i = 0; i < e.count; ++i) {
            std::size_t entry = at;
            auto truncated = [&] {
                return byte_error(name, entry,
                                  fmt::format("truncated {} {} of {}", e.name, i + 1, e.count));
            };
            Vec3 p{0.0}, n{0.0};
            for (std::size_t j = 0; j < e.properties.size(); ++j) {
                const PlyProperty& prop = e.properties[j];
                if (!prop.list) {
                    if (!body.has(at, size_of(prop.type))) throw truncated();
                    Role role = vertex ? m.roles[j] : Role::none;
                    if (role != Role::none) {
                        double value = body.real(at, prop.type);
                        if (const char* problem = limits::coordinate_problem(value))
                            throw byte_error(name, at,
                                             fmt::format("vertex {} of {}: {} {} {}", i + 1,
                                                         e.count, prop.name, value, problem));
                        store(p, n, role, value);
                    }
                    at += size_of(prop.type);
                    continue;
                }
                if (!body.has(at, size_of(prop.count_type))) throw truncated();
                std::size_t count_at = at;
                std::int64_t count = body.integer(at, prop.count_type);
                at += size_of(prop.count_type);
                if (count < 0)
                    throw byte_error(name, count_at,
                                     fmt::format("{} {} of {}: negative list length {}", e.name,
                                                 i + 1, e.count, count));
                std::size_t item = size_of(prop.type);
                if (!body.has(at, static_cast<std::uint64_t>(count) * item))
                    throw byte_error(name, entry,
                                     fmt::format("truncated {} {} of {} (its list '{}' has {} "
                                                 "items)",
                                                 e.name, i + 1, e.count, prop.name, count));
                if (!face || static_cast<int>(j) != m.indices) {
                    at += static_cast<std::size_t>(count) * item;
                    continue;
                }
                if (count < 3)
                    throw byte_error(name, count_at,
                                     fmt::format("face {} of {} has {} vertices (a face needs at "
                                                 "least 3)",
                                                 i + 1, e.count, count));
                if (count > limits::kMaxFaceCorners)
                    throw byte_error(name, count_at,
                                     fmt::format("face {} of {} has {} vertices (a face may have "
                                                 "at most {})",
                                                 i + 1, e.count, count, limits::kMaxFaceCorners));
                triangles += count - 2;
                if (triangles > limits::kMaxMeshTriangles)
                    throw byte_error(name, count_at,
                                     fmt::format("more than {} triangles (the limit)",
                                                 limits::kMaxMeshTriangles));
                corners.clear();
                for (std::int64_t k = 0; k < count; ++k, at += item) {
                    std::int64_t index = body.integer(at, prop.type);
                    if (index < 0 || index >= m.vertex->count)
                        throw byte_error(name, at,
                                         fmt::format("face {} of {}: vertex index {} is out of "
                                                     "range (there are {} vertices)",
                                                     i + 1, e.count, index, m.vertex->count));
                    corners.push_back(static_cast<std::int32_t>(index));
                }
                builder.add(mesh, corners);
            }
            if (vertex) {
                mesh.positions.push_back(p);
                if (m.normals) mesh.normals.push_back(n);
            }
        }
    }
    if (at != bytes.size())
        throw byte_error(name, at,
                         fmt::format("{} byte{} after the last element", bytes.size() - at,
                                     bytes.size() - at == 1 ? "" : "s"));
    builder.finish(mesh);
    return mesh;
}

// ---- ASCII bodies: one entry per line.

Mesh read_ascii_body(std::string_view bytes, const PlyHeader& h, const MeshLayout& m,
                     const std::string& name) {
    TextScanner s(bytes, name, false, h.body, h.body_line);
    Mesh mesh = start_mesh(m, name);
    FaceBuilder builder;
    std::vector<std::int32_t> corners;
    std::int64_t triangles = 0;
    for (const PlyElement& e : h.elements) {
        if (e.properties.empty()) continue;
        bool vertex = &e == m.vertex, face = &e == m.face;
        for (std::int64_t i = 0; i < e.count; ++i) {
            auto value = [&](bool first) {
                TextToken t = first ? s.next() : s.next_on_line();
                if (t.empty())
                    s.fail(t, fmt::format("{} {} of {} ends early: expected {}, found {}", e.name,
                                          i + 1, e.count, first ? "its first value" : "a value",
                                          describe(t)));
                return t;
            };
            Vec3 p{0.0}, n{0.0};
            for (std::size_t j = 0; j < e.properties.size(); ++j) {
                const PlyProperty& prop = e.properties[j];
                TextToken t = value(j == 0);
                if (!prop.list) {
                    Role role = vertex ? m.roles[j] : Role::none;
                    if (role == Role::x || role == Role::y || role == Role::z)
                        store(p, n, role, s.coordinate(t));
                    else if (role != Role::none)
                        store(p, n, role, s.coordinate(t, "normal component"));
                    else if (is_integer(prop.type))
                        s.integer(t, "an integer");
                    else
                        s.number(t, "a number");
                    continue;
                }
                std::int64_t count = s.integer(t, "a list length");
                if (count < 0) s.fail(t, "negative list length " + describe(t));
                bool indices = face && static_cast<int>(j) == m.indices;
                if (indices) {
                    if (count < 3)
                        s.fail(t, fmt::format("a face needs at least 3 vertices, found {}", count));
                    if (count > limits::kMaxFaceCorners)
                        s.fail(t, fmt::format("a face may have at most {} vertices, found {}",
                                              limits::kMaxFaceCorners, count));
                    triangles += count - 2;
                    if (triangles > limits::kMaxMeshTriangles)
                        s.fail(t, fmt::format("more than {} triangles (the limit)",
                                              limits::kMaxMeshTriangles));
                    corners.clear();
                }
                for (std::int64_t k = 0; k < count; ++k) {
                    TextToken item = value(false);
                    if (!indices) {
                        if (is_integer(prop.type))
                            s.integer(item, "an integer");
                        else
                            s.number(item, "a number");
                        continue;
                    }
                    std::int64_t index = s.integer(item, "a vertex index");
                    if (index < 0 || index >= m.vertex->count)
                        s.fail(item, fmt::format("vertex index {} is out of range (there are {} "
                                                 "vertices)",
                                                 index, m.vertex->count));
                    corners.push_back(static_cast<std::int32_t>(index));
                }
                if (indices) builder.add(mesh, corners);
            }
            TextToken extra = s.next_on_line();
            if (!extra.empty())
                s.fail(extra, fmt::format("unexpected {} after {} {} of {} (PLY has one element "
                                          "per line)",
                                          describe(extra), e.name, i + 1, e.count));
            if (vertex) {
                mesh.positions.push_back(p);
                if (m.normals) mesh.normals.push_back(n);
            }
        }
    }
    TextToken extra = s.next();
    if (!extra.empty()) s.fail(extra, "unexpected " + describe(extra) + " after the last element");
    builder.finish(mesh);
    return mesh;
}

}  // namespace

Mesh read_ply(std::string_view bytes, const std::string& name) {
    PlyHeader header = read_header(bytes, name);
    MeshLayout layout = find_layout(header, name);
    check_counts(header, bytes.size() - header.body, name);
    return header.format == PlyFormat::ascii ? read_ascii_body(bytes, header, layout, name)
                                             : read_binary_body(bytes, header, layout, name);
}

}  // namespace strahl
