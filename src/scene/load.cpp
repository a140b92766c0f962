// File reading and reader dispatch for scenes; the only part of src/scene that touches the disk.
#include "scene/load.h"

#include <fmt/core.h>

#include <filesystem>
#include <optional>
#include <system_error>

#include "core/file_extension.h"
#include "core/limits.h"
#include "core/read_file.h"
#include "mesh/read_mesh.h"
#include "scene/builder.h"
#include "scene/mesh_import.h"
#include "scene/nff_reader.h"
#include "scene/parser.h"

namespace strahl {

namespace {

namespace fs = std::filesystem;

constexpr const char* kSupported = ".scene, .nff, or a mesh: .obj, .stl, .ply, .off";

enum class Format { native, nff };

/// The whole file, or nothing with `reason` set to the system's explanation.
std::optional<std::string> read_file(const std::string& path, std::string& reason) {
    FileContents file = read_whole_file(path, limits::kMaxSceneFileBytes);
    switch (file.status) {
        case FileContents::Status::read: return std::move(file.bytes);
        case FileContents::Status::too_large:
            reason = fmt::format("larger than the limit of {} bytes", limits::kMaxSceneFileBytes);
            return std::nullopt;
        case FileContents::Status::failed: break;
    }
    reason = file.reason;
    return std::nullopt;
}

/// The reader a file's extension asks for (case-insensitive).
Format check_extension(const std::string& path, bool allow_none) {
    const std::string ext = lowercase_extension(path);
    if (ext == ".scene" || (allow_none && ext.empty())) return Format::native;
    if (ext == ".nff") return Format::nff;
    std::string what =
        ext.empty() ? "has no extension" : "has the unsupported extension '" + ext + "'";
    throw InputError(SourceLoc{path, 0, 0},
                     "scene file '" + path + "' " + what + " (supported: " + kSupported + ")");
}

syntax::File read_include(const std::string& path, const SourceLoc& include_loc) {
    std::string reason;
    std::optional<std::string> text = read_file(path, reason);
    if (!text) {
        throw InputError(include_loc, "cannot open included file '" + path + "': " + reason);
    }
    return parse_text(*text, path);
}

/// A mesh a scene file names: checked to be a file first, so that a missing one is reported at
/// its name in the scene.
Mesh read_scene_mesh(const std::string& path, const SourceLoc& file_loc) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw InputError(file_loc, "cannot open mesh file '" + path + "': " +
                                       (fs::exists(path, ec) ? "not a regular file"
                                                             : "No such file or directory"));
    return read_mesh(path);
}

Scene build(Format format, std::string_view text, const std::string& name,
            std::vector<std::string>* warnings, bool camera_required, int threads = 1) {
    Scene scene = format == Format::nff ? read_nff(text, name, warnings, camera_required)
                                        : build_scene(parse_text(text, name), read_include,
                                                      read_scene_mesh, warnings, threads);
    if (camera_required && !scene.has_camera)
        throw InputError(SourceLoc{name, 1, 1},
                         "scene has no camera: add a 'perspective { ... }' or "
                         "'orthographic { ... }' statement");
    return scene;
}

}  // namespace

Scene load_scene(const std::string& path, std::vector<std::string>* warnings, bool camera_required,
                 int threads) {
    if (is_mesh_file(path)) return scene_from_mesh_file(path, threads);
    Format format = check_extension(path, false);
    std::string reason;
    std::optional<std::string> text = read_file(path, reason);
    if (!text) {
        throw InputError(SourceLoc{path, 0, 0}, "cannot open scene file '" + path + "': " + reason);
    }
    return build(format, *text, path, warnings, camera_required, threads);
}

Scene load_scene_from_string(std::string_view text, const std::string& name,
                             std::vector<std::string>* warnings, bool camera_required) {
    return build(check_extension(name, true), text, name, warnings, camera_required);
}

}  // namespace strahl
