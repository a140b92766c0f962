// The NFF reader. NFF is read as a stream of whitespace-separated tokens, not lines: SPD itself
// writes entities on fewer lines than the spec shows. The native lexer's tokens serve (NFF has
// identifiers, numbers and # comments), so positions come for free; they are read one at a
// time (TokenStream), and a token kept for a message is a copy.
#include "scene/nff_reader.h"

#include <array>
#include <cmath>
#include <optional>

#include "core/limits.h"
#include "core/numeric.h"
#include "geometry/cone.h"
#include "geometry/polygon.h"
#include "geometry/triangle.h"
#include "scene/lexer.h"
#include "scene/suggest.h"

namespace strahl {

namespace {

constexpr int kMaxPolygonVertices = 1 << 20;

// Ka: NFF has none; SPD's own reader (readnff.c) takes 0.1 for every material. The full ambient
// term would add half of white at each surface a ray crosses, and SPD's glass would clip to
// white (docs/nff.md).
constexpr double kAmbient = 0.1;

constexpr std::array<std::string_view, 8> kKeywords{"v", "b", "l", "f", "c", "s", "p", "pp"};

/// About how many primitives the text holds: the lines that start with a shape's keyword, as
/// SPD writes them. The primitives are reserved for that many, so that a large database is not
/// copied each time their array grows; an entity elsewhere on a line only makes it grow.
size_t likely_primitives(std::string_view text) {
    size_t count = 0;
    size_t line = 0;
    while (line < text.size()) {
        size_t i = line;
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        if (i + 1 < text.size() && (text[i] == 's' || text[i] == 'p' || text[i] == 'c') &&
            (text[i + 1] == ' ' || text[i + 1] == '\t' || text[i + 1] == 'p'))
            ++count;
        const size_t end = text.find('\n', i);
        if (end == std::string_view::npos) break;
        line = end + 1;
    }
    return count;
}

class NffReader {
public:
    NffReader(std::string_view text, const std::string& name)
        : tokens_(text, name), name_(name), text_(text) {}

    Scene read(std::vector<std::string>* warnings, bool camera_required) {
        scene_.source = name_;
        scene_.primitives.reserve(likely_primitives(text_));
        scene_.materials.push_back(default_material());
        scene_.materials[0].ambient = kAmbient;  // for objects before the first f
        scene_.image.samples = 1;
        scene_.image.max_depth = 5;  // SPD: depth 5, counting the eye ray
        while (peek().kind != TokenKind::end) statement();
        scene_.has_camera = have_view_;
        if (!have_view_ && camera_required)
            throw InputError(SourceLoc{name_, 1, 1},
                             "NFF file has no viewpoint: add a 'v' entity (from, at, up, angle, "
                             "hither, resolution)");
        // SPD's suggested intensity for each light and for the ambient term.
        double n = static_cast<double>(scene_.lights.size());
        double intensity = n > 0 ? std::sqrt(n) / (2.0 * n) : 0.5;
        for (Light& l : scene_.lights) l.intensity = intensity;
        scene_.ambient = Color{intensity};
        if (skipped_ > 0 && warnings)
            warnings->push_back(to_string(first_skipped_) + ": warning: skipped " +
                                std::to_string(skipped_) + " degenerate polygon" +
                                (skipped_ == 1 ? "" : "s") + " of zero area" +
                                (skipped_ == 1 ? "" : ", the first here"));
        return std::move(scene_);
    }

private:
    const Token& peek() const { return tokens_.peek(); }
    Token next() { return tokens_.next(); }

    double number(const char* what) {
        const Token t = next();
        if (t.kind != TokenKind::number)
            throw InputError(t.loc, std::string("expected ") + what + ", found " + describe(t));
        if (std::abs(t.number) > limits::kMaxCoordinate)
            throw InputError(t.loc, "number '" + t.text + "' is too large");
        return t.number;
    }
    Vec3 vec3(const char* what) {
        Vec3 v;
        v.x = number(what);
        v.y = number(what);
        v.z = number(what);
        return v;
    }
    int count(const char* what, int lo, int hi) {
        const Token t = peek();
        double v = number(what);
        if (v != std::floor(v) || v < lo || v > hi)
            throw InputError(t.loc, std::string(what) + " must be a whole number from " +
                                        std::to_string(lo) + " to " + std::to_string(hi) +
                                        ", got " + t.text);
        return static_cast<int>(v);
    }
    void keyword(const char* word) {
        const Token t = next();
        if (t.kind != TokenKind::identifier || t.text != word)
            throw InputError(t.loc, std::string("expected '") + word +
                                        "' in the viewpoint, found " + describe(t));
    }
    void add(Shape shape, const SourceLoc& loc) {
        Primitive p;
        p.shape = std::move(shape);
        p.material = material_;
        p.loc = loc;
        scene_.primitives.push_back(std::move(p));
    }

    void statement() {
        const Token t = next();
        if (t.kind != TokenKind::identifier) {
            throw InputError(t.loc,
                             "expected an NFF keyword (v b l f c s p pp), found " + describe(t));
        }
        const std::string& k = t.text;
        SourceLoc loc = t.loc;
        if (k == "v") return view(loc);
        if (k == "b") {
            scene_.image.background = colour("a background colour (R G B)");
            return;
        }
        if (k == "l") return light(loc);
        if (k == "f") return fill(loc);
        if (k == "c") return cone(loc);
        if (k == "s") return sphere(loc);
        if (k == "p") return polygon(loc, false);
        if (k == "pp") return polygon(loc, true);
        std::string msg = "unknown NFF keyword '" + k + "'";
        if (auto s = suggest(k, kKeywords)) msg += "; did you mean '" + *s + "'?";
        throw InputError(loc, msg);
    }

    Color colour(const char* what) {
        Color c;
        for (int k = 0; k < 3; ++k) {
            const Token t = peek();
            c[k] = number(what);
            if (c[k] < 0) throw InputError(t.loc, "colour components must not be negative");
        }
        return c;
    }

    void view(const SourceLoc& loc) {
        if (have_view_) throw InputError(loc, "second viewpoint 'v'; NFF allows one");
        have_view_ = true;
        Camera& cam = scene_.camera;
        cam.projection = Projection::perspective;
        keyword("from");
        cam.eye = vec3("a number (from x y z)");
        keyword("at");
        SourceLoc at_loc = peek().loc;
        cam.look_at = vec3("a number (at x y z)");
        keyword("up");
        SourceLoc up_loc = peek().loc;
        cam.up = vec3("a number (up x y z)");
        keyword("angle");
        SourceLoc angle_loc = peek().loc;
        double angle = number("the field of view in degrees");
        keyword("hither");
        number("the hither distance");  // SPD allows ignoring it; strahl does
        keyword("resolution");
        scene_.image.width = count("the x resolution", 1, limits::kMaxImageSide);
        scene_.image.height = count("the y resolution", 1, limits::kMaxImageSide);
        if (!(angle > 0.0 && angle <= limits::kMaxFov))
            throw InputError(angle_loc, "angle must be greater than 0 and at most 179 degrees");
        // The angle spans the image from edge to edge, as SPD's own POV-Ray export writes it
        // (SPD's 513 corner rays for 512 pixels reach the edges too).
        cam.fov = angle;
        Vec3 dir = cam.look_at - cam.eye;
        if (glm::length(dir) == 0.0) throw InputError(at_loc, "'from' and 'at' are the same point");
        if (glm::length(glm::cross(dir, cam.up)) <=
            kDegenerateRel * glm::length(dir) * glm::length(cam.up))
            throw InputError(up_loc, "'up' is zero or parallel to the view direction");
    }

    void light(const SourceLoc& loc) {
        Light l;
        l.kind = LightKind::point;
        l.loc = loc;
        l.position = vec3("a number (light x y z)");
        // The colour is optional (NFF 2.7+): three more numbers before the next keyword.
        if (peek().kind == TokenKind::number) l.color = colour("a number (light R G B)");
        scene_.lights.push_back(l);
    }

    void fill(const SourceLoc& loc) {
        Material m;
        m.loc = loc;
        m.color = colour("a number (f R G B Kd Ks Shine T ior)");
        auto weight = [&](const char* what) {
            const Token t = peek();
            double v = number(what);
            if (v < 0.0) throw InputError(t.loc, std::string(what) + " must not be negative");
            return v;
        };
        m.diffuse = weight("Kd");
        double ks = weight("Ks");
        m.shininess = std::min(weight("Shine"), limits::kMaxShininess);
        m.transparency = weight("T");
        const Token ior_token = peek();
        double ior = number("ior");
        // SPD: Ks is both the mirror weight and the highlight weight; no Fresnel split.
        m.specular = ks;
        m.reflect = ks;
        m.fresnel = false;
        if (m.transparency > 0.0) {
            if (!(ior > 0.0 && ior <= limits::kMaxIor))
                throw InputError(ior_token.loc,
                                 "ior must be greater than 0 and at most 10 "
                                 "when T > 0, got " +
                                     ior_token.text);
            m.ior = ior;
        }
        m.ambient = kAmbient;
        m.name = "f#" + std::to_string(scene_.materials.size());
        scene_.materials.push_back(m);
        material_ = static_cast<int>(scene_.materials.size()) - 1;
    }

    void cone(const SourceLoc& loc) {
        Vec3 base = vec3("a number (c base x y z r apex x y z r)");
        const Token rb_token = peek();
        double rb = number("the base radius");
        Vec3 apex = vec3("a number (apex x y z)");
        const Token ra_token = peek();
        double ra = number("the apex radius");
        if (rb < 0.0 || ra < 0.0)
            throw InputError(rb < 0.0 ? rb_token.loc : ra_token.loc,
                             "negative radii (cones seen only from inside) are not supported");
        if (rb == 0.0 && ra == 0.0) throw InputError(rb_token.loc, "both radii are zero");
        if (glm::length(apex - base) == 0.0)
            throw InputError(loc, "the base and apex of a cone are the same point");
        if (rb == ra)
            add(make_cylinder(base, apex, rb, CylinderKind::open), loc);
        else
            add(make_cone(base, rb, apex, ra, false), loc);
    }

    void sphere(const SourceLoc& loc) {
        Vec3 c = vec3("a number (s x y z r)");
        const Token r_token = peek();
        double r = number("the radius");
        if (r <= 0.0)
            throw InputError(r_token.loc, r < 0.0 ? "negative radii (spheres seen only from "
                                                    "inside) are not supported"
                                                  : "the radius must be greater than 0");
        add(Sphere{c, r}, loc);
    }

    void polygon(const SourceLoc& loc, bool patch) {
        int n = count("the vertex count", 3, kMaxPolygonVertices);
        std::vector<Vec3> v(static_cast<size_t>(n));
        std::vector<Vec3> normals(patch ? static_cast<size_t>(n) : 0);
        std::optional<SourceLoc> zero_normal;
        for (int i = 0; i < n; ++i) {
            v[static_cast<size_t>(i)] = vec3("a vertex coordinate");
            if (patch) {
                const Token nt = peek();
                Vec3 nv = vec3("a vertex normal");
                const double length = glm::length(nv);
                if (length == 0.0 && !zero_normal) zero_normal = nt.loc;
                normals[static_cast<size_t>(i)] = length > 0.0 ? glm::normalize(nv) : nv;
            }
        }
        // SPD skips what has no area, whatever its normals; one such entity counts once.
        if (!(polygon_area(v) > 0.0)) {
            skip(loc);
            return;
        }
        if (zero_normal) throw InputError(*zero_normal, "vertex normal is zero");
        if (n > 3 && !patch) {
            add(make_polygon(std::move(v)), loc);
            return;
        }
        // A triangle, or a patch (smooth-shaded): triangles cut along the outline's own
        // diagonals, so a concave patch stays the shape it outlines. Slivers of a repeated
        // vertex are left out.
        for (const auto& [a, b, c] : triangulate(v)) {
            Triangle tri;
            tri.v0 = v[static_cast<size_t>(a)];
            tri.v1 = v[static_cast<size_t>(b)];
            tri.v2 = v[static_cast<size_t>(c)];
            if (patch) {
                tri.n0 = normals[static_cast<size_t>(a)];
                tri.n1 = normals[static_cast<size_t>(b)];
                tri.n2 = normals[static_cast<size_t>(c)];
                tri.has_normals = true;
            }
            if (double_area(tri) > 0.0) add(tri, loc);
        }
    }

    void skip(const SourceLoc& loc) {
        if (skipped_++ == 0) first_skipped_ = loc;
    }

    TokenStream tokens_;
    std::string name_;
    std::string_view text_;
    Scene scene_;
    int material_ = 0;
    bool have_view_ = false;
    int skipped_ = 0;
    SourceLoc first_skipped_;
};

}  // namespace

Scene read_nff(std::string_view text, const std::string& name, std::vector<std::string>* warnings,
               bool camera_required) {
    return NffReader(text, name).read(warnings, camera_required);
}

}  // namespace strahl
