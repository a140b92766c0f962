// Mesh file reading and reader dispatch: the only part of src/mesh that touches the disk.
#include "mesh/read_mesh.h"

#include <fmt/format.h>

#include "core/diag.h"
#include "core/file_extension.h"
#include "core/read_file.h"
#include "mesh/mesh_limits.h"
#include "mesh/obj_reader.h"
#include "mesh/off_reader.h"
#include "mesh/ply_reader.h"
#include "mesh/stl_reader.h"

namespace strahl {

namespace {

enum class MeshFormat { obj, stl, ply, off };

MeshFormat format_of(const std::string& name) {
    const std::string ext = lowercase_extension(name);
    if (ext == ".obj") return MeshFormat::obj;
    if (ext == ".stl") return MeshFormat::stl;
    if (ext == ".ply") return MeshFormat::ply;
    if (ext == ".off") return MeshFormat::off;
    std::string what =
        ext.empty() ? "has no extension" : "has the unsupported extension '" + ext + "'";
    throw InputError(SourceLoc{name, 0, 0},
                     "mesh file " + what + " (supported: .obj, .stl, .ply, .off)");
}

/// The whole file. Its size is checked first, so a huge file is refused before it is read.
std::string read_file(const std::string& path) {
    FileContents file = read_whole_file(path, limits::kMaxMeshFileBytes);
    if (file.status == FileContents::Status::too_large)
        throw InputError(SourceLoc{path, 0, 0},
                         fmt::format("mesh file has {} bytes, more than the limit of {}", file.size,
                                     limits::kMaxMeshFileBytes));
    if (file.status == FileContents::Status::failed)
        throw InputError(SourceLoc{path, 0, 0}, "cannot read mesh file: " + file.reason);
    return std::move(file.bytes);
}

}  // namespace

Mesh read_mesh_from_bytes(std::string_view bytes, const std::string& name) {
    MeshFormat format = format_of(name);
    if (bytes.empty()) throw InputError(SourceLoc{name, 0, 0}, "mesh file is empty");
    switch (format) {
        case MeshFormat::obj: return read_obj(bytes, name);
        case MeshFormat::stl: return read_stl(bytes, name);
        case MeshFormat::ply: return read_ply(bytes, name);
        case MeshFormat::off: return read_off(bytes, name);
    }
    return {};
}

Mesh read_mesh(const std::string& path) {
    format_of(path);  // an unknown extension is reported before the file is opened
    return read_mesh_from_bytes(read_file(path), path);
}

}  // namespace strahl
