// The plain Scene every part of strahl consumes: image settings, one camera, lights, materials
// and primitives, linked by integer ids. Built by the scene builder (or by tests, in code);
// read by the renderer, volume mode and the ray explainer.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/diag.h"
#include "core/math.h"
#include "core/zeroed_pages.h"
#include "geometry/shape.h"
#include "mesh/mesh.h"

namespace strahl {

struct ImageSettings {
    int width = 640;
    int height = 480;
    int samples = 1;    ///< samples per pixel; see render/sampling.h for the pattern
    int max_depth = 5;  ///< the camera ray is depth 1; a ray at max_depth spawns no more rays
    Color background{0.0};
    /// Secondary rays whose weight in the pixel falls below this are not traced. 0 (the
    /// default) traces every ray to max_depth, as the SPD rules require.
    double cutoff = 0.0;
};

enum class Projection { perspective, orthographic };

struct Camera {
    Projection projection = Projection::perspective;
    Vec3 eye{0.0, 0.0, -5.0};
    Vec3 look_at{0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double fov = 45.0;         ///< perspective: vertical field of view in degrees
    double view_width = 10.0;  ///< orthographic: width of the view in scene units
};

enum class LightKind { point, directional };

struct Light {
    LightKind kind = LightKind::point;
    Vec3 position{0.0};              ///< point lights
    Vec3 direction{0.0, -1.0, 0.0};  ///< directional lights: unit, the way the light travels
    Color color{1.0};
    double intensity = 1.0;
    std::string name;  ///< optional label from the scene file ("" if none)
    SourceLoc loc;

    Color radiance() const { return color * intensity; }
};

/// A solid 3D checkerboard: cubes of side `size` alternating between two colours.
struct Checker {
    Color even{1.0};
    Color odd{0.0};
    double size = 1.0;
};

/// Whitted material. The weights need not sum to one. Shading rules: docs/rendering.md.
struct Material {
    std::string name;
    Color color{0.8};
    double ambient = 1.0;       ///< fraction of the scene's ambient light reflected
    double diffuse = 0.9;       ///< Lambert weight
    double specular = 0.0;      ///< Phong highlight weight
    double shininess = 32.0;    ///< Phong exponent
    double reflect = 0.0;       ///< mirror reflection weight
    double transparency = 0.0;  ///< refraction weight (Fresnel-split with reflection)
    double ior = 1.5;           ///< index of refraction, against vacuum outside
    /// Split the transparent share between reflection and refraction by Schlick's Fresnel
    /// term (the default). Off (NFF): reflect and transparency are the fixed weights.
    bool fresnel = true;
    std::optional<Checker> checker;
    SourceLoc loc;
};

struct Primitive {
    Shape shape;
    int material = 0;  ///< index into Scene::materials
    std::string name;  ///< optional label from the scene file ("" if none)
    SourceLoc loc;     ///< where the shape was defined
};

/// The scene's primitives: a large NFF database has millions.
using Primitives = BigArray<Primitive>;

/// A mesh placed in the scene: one primitive (a TriangleMesh shape), and the mesh itself (in
/// world coordinates, welded or not as the file was), kept for volume mode's checks: the
/// divergence theorem and the open or inconsistent edges.
struct MeshInfo {
    std::string name;
    std::string file;
    SourceLoc loc;
    size_t primitive = 0;  ///< index into Scene::primitives
    Mesh mesh;
};

struct Scene {
    std::string source;  ///< the file it came from
    ImageSettings image;
    Camera camera;
    bool has_camera =
        true;  ///< false: the file gave none (fine for volume mode), `camera` is a default
    Color ambient{0.0};  ///< ambient light, colour times intensity
    std::vector<Light> lights;
    std::vector<Material> materials;  ///< materials[0] is the default material
    Primitives primitives;
    std::vector<MeshInfo> meshes;
};

/// The neutral grey material shapes get when they name none.
Material default_material();

}  // namespace strahl
