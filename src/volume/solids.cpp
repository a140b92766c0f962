// Choosing the solids: planes and open surfaces out, surfaces into shells, shells wound outwards.
#include "volume/solids.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "geometry/shape.h"
#include "mesh/mesh_analysis.h"

namespace strahl {

namespace {

/// Triangles that shells are made of, in world coordinates, and where they came from: one mesh
/// primitive, or the scene's lone triangles and polygons (each triangle naming its primitive).
struct Origin {
    const Primitive* mesh = nullptr;        ///< a mesh primitive, or null for the lone surfaces
    std::size_t index = 0;                  ///< the mesh primitive's index in the scene
    Mesh triangles;                         ///< unwelded: three corners each
    std::vector<std::size_t> primitive_of;  ///< lone surfaces: each triangle's primitive
    bool intact = true;  ///< every shell closed and wound outwards: measured as it is
};

/// A closed shell on its way to being measured.
struct Candidate {
    std::size_t origin = 0;
    std::size_t first_primitive = 0;  ///< lone surfaces: the shell's first primitive
    std::size_t surfaces = 0;         ///< lone surfaces: how many primitives it joins
    Mesh mesh;
    std::size_t turned = 0;  ///< triangles turned to face like their neighbours
    bool inside_out = false;
    double volume = 0.0;  ///< signed, as wound (before turning it inside out)
    Bounds box;
    std::optional<Shape> shape;  ///< built when a containment test needs it
};

std::string mesh_name(const Scene& scene, const Primitive& p) {
    for (const MeshInfo& m : scene.meshes)
        if (&scene.primitives[m.primitive] == &p) {
            if (!m.name.empty()) return fmt::format("mesh '{}' ({})", m.name, m.file);
            return fmt::format("mesh {} at {}", m.file, to_string(p.loc));
        }
    return describe_primitive(p);
}

/// A shape's triangles as a mesh in world coordinates: three corners each, welded later.
void add_corners(Mesh& mesh, const std::array<Vec3, 3>& c) {
    auto first = static_cast<std::int32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), c.begin(), c.end());
    mesh.triangles.push_back({first, first + 1, first + 2});
}

/// Appends the surface's triangles in world coordinates; returns how many.
std::size_t add_surface(Mesh& mesh, const Shape& shape) {
    const auto* placed = std::get_if<Transformed>(&shape);
    const Shape& local = placed ? *placed->shape : shape;
    Affine w = placed ? to_world(*placed) : Affine{};
    auto world = [&](const Vec3& p) { return w.point(p); };
    // A mirroring map turns the corners' order round, and with it the side they face.
    const bool mirrored = glm::determinant(w.linear) < 0.0;
    auto add = [&](Vec3 a, Vec3 b, Vec3 c) {
        if (mirrored) std::swap(b, c);
        add_corners(mesh, {world(a), world(b), world(c)});
    };
    std::size_t before = mesh.triangles.size();
    if (const auto* t = std::get_if<Triangle>(&local)) {
        add(t->v0, t->v1, t->v2);
    } else if (const auto* poly = std::get_if<Polygon>(&local)) {
        for (const auto& [a, b, c] : triangulate(poly->vertices))
            add(poly->vertices[static_cast<std::size_t>(a)],
                poly->vertices[static_cast<std::size_t>(b)],
                poly->vertices[static_cast<std::size_t>(c)]);
    } else if (const auto* m = std::get_if<TriangleMesh>(&local)) {
        for (const auto& c : m->geometry->corners) add(c[0], c[1], c[2]);
    }
    return mesh.triangles.size() - before;
}

TriangleMesh shell_shape(const Mesh& mesh) {
    std::vector<std::array<Vec3, 3>> corners;
    corners.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles)
        corners.push_back({mesh.positions[static_cast<std::size_t>(t[0])],
                           mesh.positions[static_cast<std::size_t>(t[1])],
                           mesh.positions[static_cast<std::size_t>(t[2])]});
    return make_triangle_mesh(corners, {});
}

bool box_inside(const Bounds& inner, const Bounds& outer) {
    return outer.lo.x <= inner.lo.x && outer.lo.y <= inner.lo.y && outer.lo.z <= inner.lo.z &&
           inner.hi.x <= outer.hi.x && inner.hi.y <= outer.hi.y && inner.hi.z <= outer.hi.z;
}

/// Whether every vertex of `inner` lies inside `outer`: the shell is nested in it (shells that
/// cross each other overlap, and are both solids).
bool nested(Candidate& inner, Candidate& outer) {
    if (&inner == &outer || !box_inside(inner.box, outer.box)) return false;
    if (!outer.shape) outer.shape = shell_shape(outer.mesh);
    return std::all_of(inner.mesh.positions.begin(), inner.mesh.positions.end(),
                       [&](const Vec3& p) { return contains(*outer.shape, p); });
}

/// Turns every shell whose outermost enclosing shell is wound inwards. A shell wound inwards
/// inside one wound outwards is a cavity (a hollow ball's inner wall) and stays; one that no
/// shell encloses is inside out, and so is every shell nested in it.
void turn_inside_out_trees(std::vector<Candidate>& shells) {
    bool any_inwards = false;
    for (Candidate& c : shells) {
        c.volume = divergence_volume(c.mesh);
        for (const Vec3& p : c.mesh.positions) c.box.expand(p);
        any_inwards = any_inwards || c.volume < 0.0;
    }
    if (!any_inwards) return;
    std::vector<bool> flip(shells.size(), false);
    for (std::size_t i = 0; i < shells.size(); ++i) {
        // Nested shells do not cross, so those holding i form a chain: the outermost is the
        // largest.
        std::size_t root = i;
        for (std::size_t j = 0; j < shells.size(); ++j)
            if (std::abs(shells[j].volume) > std::abs(shells[root].volume) &&
                nested(shells[i], shells[j]))
                root = j;
        flip[i] = shells[root].volume < 0.0;
    }
    for (std::size_t i = 0; i < shells.size(); ++i)
        if (flip[i]) {
            turn_inside_out(shells[i].mesh);
            shells[i].inside_out = true;
        }
}

}  // namespace

Mesh surface_triangles(const Shape& shape) {
    Mesh mesh;
    add_surface(mesh, shape);
    return mesh;
}

bool contains(const Shape& shape, const Vec3& point) {
    // An oblique direction: a line along an axis would run along the faces of boxy shapes.
    static const Vec3 kDir = glm::normalize(Vec3{0.5773502691896258, 0.6180339887498949, 0.5});
    CrossingList crossings;
    strahl::crossings(shape, Ray{point, kDir}, crossings);
    int winding = 0;
    for (const Crossing& c : crossings) {
        if (!(c.t < 0.0)) break;
        if (c.kind == CrossingKind::enter) ++winding;
        if (c.kind == CrossingKind::exit) --winding;
    }
    return winding != 0;
}

std::string describe_primitive(const Primitive& p) {
    if (!p.name.empty()) return fmt::format("'{}'", p.name);
    return fmt::format("the {} at {}", shape_name(p.shape), to_string(p.loc));
}

std::string describe_kind(const Primitive& p, const char* adjective) {
    if (!p.name.empty())
        return fmt::format("the {}{} '{}'", adjective, shape_name(p.shape), p.name);
    return fmt::format("the {}{} at {}", adjective, shape_name(p.shape), to_string(p.loc));
}

namespace {

/// "3 surfaces (the first, the triangle at a.scene:4:1)", or the one surface.
std::string describe_surfaces(const Scene& scene, const std::vector<std::size_t>& prims) {
    const Primitive& first = scene.primitives[prims.front()];
    if (prims.size() == 1) return describe_primitive(first);
    return fmt::format("{} surfaces (the first, {})", prims.size(), describe_primitive(first));
}

/// Sorts the scene's primitives: solids straight into the selection, planes and open surfaces
/// into its left-out list, and the surfaces shells are made of into origins (origins[0] the lone
/// triangles and polygons, then one per mesh).
std::vector<Origin> sort_primitives(const Scene& scene, SolidSelection& sel) {
    std::vector<Origin> origins(1);
    for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
        const Primitive& p = scene.primitives[i];
        const Shape& base = untransformed(p.shape);
        if (std::holds_alternative<Plane>(base)) {
            sel.left_out.push_back(
                {describe_kind(p), "a half-space has no finite volume", p.loc, 0, 0});
            continue;
        }
        Bounds box = bounds(p.shape);
        if (box.empty()) {
            sel.empty.push_back(
                fmt::format("{} is empty: its parts' boxes do not overlap, so its volume is 0",
                            describe_kind(p)));
            continue;
        }
        if (!box.finite()) {
            // A CSG solid's box comes from its parts' boxes, which need not show it bounded:
            // four oblique planes close a tetrahedron, but none has a finite box; an infinite
            // cylinder less the half-spaces beyond two planes across it is a capped cylinder.
            sel.unbounded.emplace_back(
                p.loc,
                std::holds_alternative<Csg>(base)
                    ? fmt::format("{} has no bound strahl can find: its parts' boxes overlap "
                                  "without end (planes and infinite cylinders off the axes have "
                                  "no finite box), so it may be infinite; intersect it with a box "
                                  "that holds it, or leave it out",
                                  describe_kind(p))
                    : fmt::format("{} is unbounded, so its volume is infinite (give it two "
                                  "ends, or leave it out)",
                                  describe_kind(p)));
            continue;
        }
        if (std::holds_alternative<TriangleMesh>(base)) {
            Origin mesh;
            mesh.mesh = &p;
            mesh.index = i;
            add_surface(mesh.triangles, p.shape);
            origins.push_back(std::move(mesh));
            continue;
        }
        if (is_bare_surface(p.shape)) {
            std::size_t n = add_surface(origins[0].triangles, p.shape);
            origins[0].primitive_of.insert(origins[0].primitive_of.end(), n, i);
            continue;
        }
        if (!is_solid(p.shape)) {
            sel.left_out.push_back(
                {describe_kind(p, "open "), "an open surface encloses no volume", p.loc, 0, 0});
            continue;
        }
        sel.scene.primitives.push_back(p);
        sel.source.push_back(i);
    }
    return origins;
}

/// The origin's closed shells, wound consistently, onto `closed`; its open shells, and those
/// that cannot be wound consistently, into the left-out list.
void take_shells(const Scene& scene, std::size_t o, Origin& origin, SolidSelection& sel,
                 std::vector<Candidate>& closed) {
    std::size_t open_shells = 0, open_edges = 0, open_triangles = 0, shells = 0;
    for (MeshShell& shell : split_shells(origin.triangles)) {
        ++shells;
        std::vector<std::size_t> prims;
        if (!origin.mesh) {
            for (std::int32_t t : shell.triangles)
                prims.push_back(origin.primitive_of[static_cast<std::size_t>(t)]);
            std::sort(prims.begin(), prims.end());
            prims.erase(std::unique(prims.begin(), prims.end()), prims.end());
        }
        if (!shell.closed()) {
            origin.intact = false;
            if (origin.mesh) {
                // A mesh's open shells: one note for them all.
                ++open_shells;
                open_edges += shell.open_edges;
                open_triangles += shell.mesh.triangles.size();
                continue;
            }
            // Lone surfaces: one note per open shell, at its first surface.
            sel.left_out.push_back(
                {describe_surfaces(scene, prims),
                 fmt::format("{} not close a solid: {} edge{} belong{} to one surface only",
                             prims.size() == 1 ? "it does" : "they do", shell.open_edges,
                             shell.open_edges == 1 ? "" : "s", shell.open_edges == 1 ? "s" : ""),
                 scene.primitives[prims.front()].loc, prims.size(), shell.open_edges});
            continue;
        }
        Candidate c;
        c.origin = o;
        if (!origin.mesh) {
            c.first_primitive = prims.front();
            c.surfaces = prims.size();
        }
        c.mesh = std::move(shell.mesh);
        if (shell.inconsistent_edges > 0) {
            origin.intact = false;
            std::optional<std::size_t> turned = orient_consistently(c.mesh);
            if (!turned) {
                sel.left_out.push_back(
                    {origin.mesh
                         ? fmt::format("a shell of {} triangles of {}", c.mesh.triangles.size(),
                                       mesh_name(scene, *origin.mesh))
                         : describe_surfaces(scene, prims),
                     "its triangles cannot be wound consistently (it is one-sided)",
                     origin.mesh ? origin.mesh->loc : scene.primitives[c.first_primitive].loc,
                     origin.mesh ? c.mesh.triangles.size() : c.surfaces, 0});
                continue;
            }
            c.turned = *turned;
        }
        closed.push_back(std::move(c));
    }
    if (open_shells > 0)
        sel.left_out.push_back(
            {open_shells == shells ? mesh_name(scene, *origin.mesh)
                                   : fmt::format("{} of the {} shells of {}", open_shells, shells,
                                                 mesh_name(scene, *origin.mesh)),
             fmt::format("{} not close: {} edges belong to one triangle only (holes)",
                         open_shells == 1 || open_shells == shells ? "it does" : "they do",
                         open_edges),
             origin.mesh->loc, open_triangles, open_edges});
}

/// What was mended of a shell or a mesh's shells, as notes.
void note_mended(SolidSelection& sel, const std::string& what, const SourceLoc& loc,
                 std::size_t turned, std::size_t inside_out, std::size_t shells) {
    if (turned > 0)
        sel.mended.push_back({what,
                              fmt::format("{} of its triangles faced the other way from their "
                                          "neighbours: turned to match",
                                          turned),
                              loc});
    if (inside_out > 0)
        sel.mended.push_back(
            {what,
             inside_out == shells
                 ? std::string("it is inside out (wound inwards, its signed volume is "
                               "negative): measured the right way round")
                 : fmt::format("{} of its {} shells are inside out (wound inwards): measured the "
                               "right way round",
                               inside_out, shells),
             loc});
}

/// Adds the closed shells to the selection, each a primitive of its own (a mesh's triangles
/// report crossings at one place once, which two shells on one plane must not share): a mesh of
/// one shell that needed nothing as it is, every other shell as a mesh built from it, at the
/// statement of its mesh or of its first surface.
void add_shells(const Scene& scene, const std::vector<Origin>& origins,
                const std::vector<Candidate>& closed, SolidSelection& sel) {
    std::vector<std::vector<const Candidate*>> per_origin(origins.size());
    for (const Candidate& c : closed) per_origin[c.origin].push_back(&c);
    for (std::size_t o = 1; o < origins.size(); ++o) {
        const std::vector<const Candidate*>& shells = per_origin[o];
        if (shells.empty()) continue;
        const Primitive& p = *origins[o].mesh;
        if (origins[o].intact && shells.size() == 1 && !shells[0]->inside_out) {
            sel.scene.primitives.push_back(p);
            sel.source.push_back(origins[o].index);
            continue;
        }
        std::size_t turned = 0, inside_out = 0;
        for (const Candidate* c : shells) {
            turned += c->turned;
            inside_out += c->inside_out ? 1 : 0;
            Primitive shell = p;
            shell.shape = shell_shape(c->mesh);
            sel.scene.primitives.push_back(std::move(shell));
            sel.source.push_back(origins[o].index);
        }
        note_mended(sel, mesh_name(scene, p), p.loc, turned, inside_out, shells.size());
    }
    for (const Candidate* c : per_origin[0]) {
        const Primitive& first = scene.primitives[c->first_primitive];
        note_mended(
            sel, fmt::format("{} surfaces (the first, {})", c->surfaces, describe_primitive(first)),
            first.loc, c->turned, c->inside_out ? 1 : 0, 1);
        Primitive shell = first;
        shell.shape = shell_shape(c->mesh);
        sel.scene.primitives.push_back(std::move(shell));
        sel.source.push_back(c->first_primitive);
    }
}

}  // namespace

SolidSelection select_solids(const Scene& scene) {
    SolidSelection sel;
    sel.scene.source = scene.source;
    sel.scene.materials = scene.materials;
    std::vector<Origin> origins = sort_primitives(scene, sel);
    std::vector<Candidate> closed;
    for (std::size_t o = 0; o < origins.size(); ++o) take_shells(scene, o, origins[o], sel, closed);
    turn_inside_out_trees(closed);
    add_shells(scene, origins, closed, sel);
    return sel;
}

}  // namespace strahl
