// Turning the syntax tree into a Scene, one statement at a time, in file order. Structure
// (names, repeats, value counts) is checked by BlockReader; this file adds the meaning: defaults,
// ranges, cross-checks between parameters, materials by name, and includes.
#include "scene/builder.h"

#include <filesystem>
#include <map>
#include <optional>

#include "core/limits.h"
#include "core/numeric.h"
#include "scene/block_reader.h"
#include "scene/mesh_import.h"
#include "scene/schema.h"
#include "scene/shape_reader.h"
#include "scene/suggest.h"

namespace strahl {

namespace {

namespace fs = std::filesystem;

/// "line:col" of an earlier definition, with the file name when it lives in another file.
std::string where(const SourceLoc& first, const SourceLoc& here) {
    return first.file == here.file ? line_col(first) : to_string(first);
}

/// For statements a scene has at most one of: remembers where the first was, throws at a second.
void only_once(std::optional<SourceLoc>& first, const SourceLoc& here, const std::string& what) {
    if (first)
        throw InputError(here, "second " + what + "; the first is at " + where(*first, here));
    first = here;
}

bool before(const SourceLoc& a, const SourceLoc& b) {
    return a.line < b.line || (a.line == b.line && a.col < b.col);
}

/// The canonical form of a path, to recognise a file that is included again under another
/// spelling ("a.scene", "./sub/../a.scene"). The file need not exist.
fs::path file_key(const std::string& path) {
    std::error_code ec;
    fs::path key = fs::weakly_canonical(path, ec);
    if (ec) key = fs::absolute(path, ec).lexically_normal();
    return key;
}

struct OpenFile {
    std::string name;  ///< as shown in messages
    fs::path key;      ///< file_key(name)
};

struct Builder {
    const IncludeReader& read_include;
    const MeshReader& read_mesh_file;
    Scene scene;
    std::vector<OpenFile> open_files;  ///< the include stack, root first
    std::optional<SourceLoc> image_at, camera_at, ambient_at;
    std::map<std::string, int, std::less<>> material_ids;  ///< named materials, and "default"
    std::vector<bool> material_used;                       ///< parallel to scene.materials
    int threads = 1;                                       ///< for meshes' trees

    void file(const syntax::File& f);
    void top_level_param(const syntax::Param& p, const syntax::File& f);
    void statement(const syntax::Block& b, const syntax::File& f);

    void image(const syntax::Block& b);
    void camera(const syntax::Block& b);
    void light(const syntax::Block& b);
    void ambient(const syntax::Block& b);
    void named_material(const syntax::Block& b);
    void shape(const syntax::Block& b, const syntax::File& f);
    void mesh(const syntax::Block& b, const syntax::File& f);
    int shape_material(BlockReader& r, const syntax::File& f);
    void include(const syntax::Param& p, const syntax::File& f);
};

[[noreturn]] void unknown_statement(const std::string& name, const SourceLoc& at) {
    std::string message = "unknown statement " + quote(name);
    if (auto near = suggest(name, statement_names())) {
        message += "; did you mean " + quote(*near) + "?";
    } else if (auto note = statement_note(name)) {
        message += " (" + *note + ")";
    }
    throw InputError(at, message);
}

void forbid_label(const syntax::Block& b) {
    if (b.label) {
        throw InputError(b.label->loc, quote(b.name) + " does not take a label");
    }
}

/// The parameters shared by top-level and inline materials.
Material read_material(const syntax::Block& b, std::string name) {
    BlockReader r(b, schema("material"));
    Material m;
    m.name = std::move(name);
    m.loc = b.loc;
    if (const syntax::Item* item = r.item("checker")) {
        const auto& cb = std::get<syntax::Block>(*item);
        forbid_label(cb);
        if (r.has("color")) {
            throw InputError(r.loc("color"),
                             "'color' is not used when the material has a checker pattern");
        }
        BlockReader c(cb, schema("checker"));
        Checker checker;
        checker.even = c.color("even", checker.even);
        checker.odd = c.color("odd", checker.odd);
        checker.size = c.number("size", checker.size, greater_than(0.0));
        c.finish();
        m.checker = checker;
    } else {
        m.color = r.color("color", m.color);
    }
    ValueRange weight = between(0.0, 1.0);
    m.ambient = r.number("ambient", m.ambient, weight);
    m.diffuse = r.number("diffuse", m.diffuse, weight);
    m.specular = r.number("specular", m.specular, weight);
    m.shininess = r.number("shininess", m.shininess, between(0.0, limits::kMaxShininess));
    m.reflect = r.number("reflect", m.reflect, weight);
    m.transparency = r.number("transparency", m.transparency, weight);
    m.ior = r.number("ior", m.ior, above_and_at_most(0.0, limits::kMaxIor));
    r.finish();
    return m;
}

void Builder::file(const syntax::File& f) {
    for (const syntax::Item& item : f.items) {
        if (const auto* p = std::get_if<syntax::Param>(&item)) {
            top_level_param(*p, f);
        } else {
            statement(std::get<syntax::Block>(item), f);
        }
    }
}

void Builder::top_level_param(const syntax::Param& p, const syntax::File& f) {
    if (p.name == "include") return include(p, f);
    if (is_statement(p.name)) {
        throw InputError(p.loc, quote(p.name) + " expects a block: " + p.name + " { ... }");
    }
    unknown_statement(p.name, p.loc);
}

void Builder::statement(const syntax::Block& b, const syntax::File& f) {
    const std::string& n = b.name;
    if (n == "image") return image(b);
    if (n == "perspective" || n == "orthographic") return camera(b);
    if (n == "point_light" || n == "directional_light") return light(b);
    if (n == "ambient_light") return ambient(b);
    if (n == "material") return named_material(b);
    if (is_shape(n)) return shape(b, f);
    if (n == "mesh") return mesh(b, f);
    if (n == "include") {
        throw InputError(b.loc,
                         "'include' expects a file name in quotes, not a block: "
                         "include \"file.scene\"");
    }
    unknown_statement(n, b.loc);
}

void Builder::image(const syntax::Block& b) {
    forbid_label(b);
    only_once(image_at, b.loc, "image statement");
    BlockReader r(b, schema("image"));
    ImageSettings& s = scene.image;
    s.width = r.whole_number("width", s.width, 1, limits::kMaxImageSide);
    s.height = r.whole_number("height", s.height, 1, limits::kMaxImageSide);
    s.samples = r.whole_number("samples", s.samples, 1, limits::kMaxSamples);
    s.max_depth = r.whole_number("max_depth", s.max_depth, 1, limits::kMaxDepth);
    s.background = r.color("background", s.background);
    s.cutoff = r.number("cutoff", s.cutoff, between(0.0, 1.0));
    r.finish();
}

void Builder::camera(const syntax::Block& b) {
    forbid_label(b);
    only_once(camera_at, b.loc, "camera");
    BlockReader r(b, schema(b.name));
    Camera c;
    c.eye = r.vec3("eye");
    c.look_at = r.vec3("look_at");
    c.up = r.vec3("up", c.up);
    if (b.name == "perspective") {
        c.projection = Projection::perspective;
        c.fov = r.number("fov", c.fov, above_and_at_most(0.0, limits::kMaxFov));
    } else {
        c.projection = Projection::orthographic;
        c.view_width = r.number("width", c.view_width, greater_than(0.0));
    }
    r.finish();

    // A camera needs a view direction and an up that is not along it, or it has no frame.
    std::optional<Vec3> dir = unit(c.look_at - c.eye);
    if (!dir) {
        throw InputError(r.loc("look_at"),
                         "'eye' and 'look_at' are the same point, so the camera has no view "
                         "direction; move one of them");
    }
    std::optional<Vec3> up = unit(c.up);
    if (!up) throw InputError(r.loc("up"), "'up' must not be zero");
    if (!(glm::length(glm::cross(*dir, *up)) > kDegenerateRel)) {
        if (r.has("up")) {
            throw InputError(r.loc("up"),
                             "'up' is parallel to the view direction from 'eye' to 'look_at'; "
                             "choose an 'up' that is not");
        }
        throw InputError(b.loc,
                         "the default 'up' (0 1 0) is parallel to the view direction from 'eye' "
                         "to 'look_at'; add an 'up' that is not, e.g. 'up 0 0 1'");
    }
    scene.camera = c;
}

void Builder::light(const syntax::Block& b) {
    BlockReader r(b, schema(b.name));
    Light l;
    l.loc = b.loc;
    l.name = b.label ? b.label->text : "";
    if (b.name == "point_light") {
        l.kind = LightKind::point;
        l.position = r.vec3("position");
    } else {
        l.kind = LightKind::directional;
        std::optional<Vec3> d = unit(r.vec3("direction"));
        if (!d) throw InputError(r.loc("direction"), "'direction' must not be zero");
        l.direction = *d;
    }
    l.color = r.color("color", l.color);
    l.intensity = r.number("intensity", l.intensity, at_least(0.0));
    r.finish();
    scene.lights.push_back(l);
}

void Builder::ambient(const syntax::Block& b) {
    forbid_label(b);
    only_once(ambient_at, b.loc, "ambient_light");
    BlockReader r(b, schema("ambient_light"));
    Color color = r.color("color", Color{1.0});
    double intensity = r.number("intensity", 1.0, at_least(0.0));
    r.finish();
    scene.ambient = color * intensity;
}

void Builder::named_material(const syntax::Block& b) {
    if (!b.label) {
        throw InputError(b.loc, "a material needs a name: material \"name\" { ... }");
    }
    const std::string& name = b.label->text;
    const SourceLoc& at = b.label->loc;
    if (name.empty()) throw InputError(at, "a material name cannot be empty");
    if (name == "default") {
        throw InputError(at, "'default' is the name of the built-in material; choose another");
    }
    if (auto it = material_ids.find(name); it != material_ids.end()) {
        const SourceLoc& first = scene.materials[static_cast<size_t>(it->second)].loc;
        throw InputError(at,
                         "material " + quote(name) + " is already defined at " + where(first, at));
    }
    Material m = read_material(b, name);
    material_ids.emplace(name, static_cast<int>(scene.materials.size()));
    scene.materials.push_back(std::move(m));
    material_used.push_back(false);
}

void Builder::shape(const syntax::Block& b, const syntax::File& f) {
    BlockReader r(b, schema(b.name));
    Primitive prim;
    prim.name = b.label ? b.label->text : "";
    prim.loc = b.loc;
    prim.shape = read_shape(r);
    prim.material = shape_material(r, f);
    r.finish();
    scene.primitives.push_back(std::move(prim));
}

void Builder::mesh(const syntax::Block& b, const syntax::File& f) {
    BlockReader r(b, schema("mesh"));
    MeshPlacement placement;
    placement.name = b.label ? b.label->text : "";
    placement.loc = b.loc;
    const syntax::Value& file = std::get<syntax::Param>(*r.item("file")).values[0];
    if (file.text.empty()) throw InputError(file.loc, "'file' needs a mesh file name");
    std::string path = (fs::path(f.name).parent_path() / file.text).lexically_normal().string();
    if (!is_mesh_file(path))
        throw InputError(
            file.loc,
            "'" + file.text + "' is not a mesh file strahl reads: .obj, .stl, .ply or .off");
    Mesh mesh = read_mesh_file(path, file.loc);
    if (r.has("smooth")) placement.smooth_degrees = r.number("smooth", 30.0, between(0.0, 180.0));
    placement.to_world = read_transform(r);
    placement.material = shape_material(r, f);
    placement.threads = threads;
    r.finish();
    add_mesh(scene, std::move(mesh), placement);
}

/// The material index for a shape: 0 (the default) if none is given, a new anonymous material
/// for an inline block, or the index of a named material defined earlier.
int Builder::shape_material(BlockReader& r, const syntax::File& f) {
    const syntax::Item* item = r.item("material");
    if (!item) return 0;
    if (const auto* inline_block = std::get_if<syntax::Block>(item)) {
        if (inline_block->label) {
            throw InputError(inline_block->label->loc,
                             "an inline material cannot have a name; to share a material, "
                             "define it at the top level: material \"" +
                                 inline_block->label->text + "\" { ... }");
        }
        scene.materials.push_back(read_material(*inline_block, ""));
        material_used.push_back(true);
        return static_cast<int>(scene.materials.size()) - 1;
    }
    const syntax::Value& ref = std::get<syntax::Param>(*item).values[0];
    if (auto it = material_ids.find(ref.text); it != material_ids.end()) {
        material_used[static_cast<size_t>(it->second)] = true;
        return it->second;
    }
    // Defined further down in this file? Then the order is the only problem.
    for (const syntax::Item& later : f.items) {
        const auto* b = std::get_if<syntax::Block>(&later);
        if (b && b->name == "material" && b->label && b->label->text == ref.text &&
            before(ref.loc, b->loc)) {
            throw InputError(ref.loc,
                             "material " + quote(ref.text) + " is used before it is defined at " +
                                 where(b->loc, ref.loc) + "; move the definition above this shape");
        }
    }
    std::vector<std::string_view> known;
    for (const auto& [name, id] : material_ids) known.push_back(name);
    std::string message = "unknown material " + quote(ref.text);
    if (auto near = suggest(ref.text, known)) {
        message += "; did you mean " + quote(*near) + "?";
    } else {
        message += " (define it first: material \"" + ref.text + "\" { ... })";
    }
    throw InputError(ref.loc, message);
}

void Builder::include(const syntax::Param& p, const syntax::File& f) {
    check_values(p, Expect::string, statement_names());
    const syntax::Value& value = p.values[0];
    if (value.text.empty()) throw InputError(value.loc, "'include' needs a file name");
    std::string path = (fs::path(f.name).parent_path() / value.text).lexically_normal().string();

    fs::path key = file_key(path);
    for (size_t i = 0; i < open_files.size(); ++i) {
        if (open_files[i].key != key) continue;
        std::string message = "include cycle: " + quote(open_files[i].name) + " includes itself";
        for (size_t j = i + 1; j < open_files.size(); ++j) {
            message += (j == i + 1 ? " through " : ", ") + quote(open_files[j].name);
        }
        throw InputError(p.loc, message);
    }
    if (open_files.size() > static_cast<size_t>(limits::kMaxIncludeDepth)) {
        throw InputError(p.loc, "includes are nested more than " +
                                    std::to_string(limits::kMaxIncludeDepth) + " levels deep");
    }

    syntax::File included = read_include(path, p.loc);
    open_files.push_back(OpenFile{path, key});
    file(included);
    open_files.pop_back();
}

}  // namespace

Scene build_scene(const syntax::File& root, const IncludeReader& read_include,
                  const MeshReader& read_mesh_file, std::vector<std::string>* warnings,
                  int threads) {
    Builder b{read_include, read_mesh_file, {}, {}, {}, {}, {}, {}, {}, threads};
    b.scene.source = root.name;
    b.scene.materials.push_back(default_material());
    b.material_ids.emplace(b.scene.materials[0].name, 0);
    b.material_used.push_back(true);

    b.open_files.push_back(OpenFile{root.name, file_key(root.name)});
    b.file(root);

    b.scene.has_camera = b.camera_at.has_value();
    if (warnings) {
        for (size_t i = 0; i < b.scene.materials.size(); ++i) {
            if (b.material_used[i]) continue;
            const Material& m = b.scene.materials[i];
            warnings->push_back(to_string(m.loc) + ": warning: material " + quote(m.name) +
                                " is never used");
        }
    }
    return std::move(b.scene);
}

}  // namespace strahl
