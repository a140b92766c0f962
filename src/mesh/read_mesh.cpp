// Mesh file reading and reader dispatch: the only part of src/mesh that touches the disk.
#include "mesh/read_mesh.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include "core/diag.h"
#include "core/file_extension.h"
#include "mesh/mesh_limits.h"
#include "mesh/obj_reader.h"
#include "mesh/off_reader.h"
#include "mesh/ply_reader.h"
#include "mesh/stl_reader.h"

namespace strahl {

namespace {

namespace fs = std::filesystem;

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

std::string system_reason(int fallback) {
    return std::generic_category().message(errno != 0 ? errno : fallback);
}

/// The whole file. Its size is checked first, so a huge file is refused before it is read.
std::string read_file(const std::string& path) {
    auto fail = [&](const std::string& why) {
        return InputError(SourceLoc{path, 0, 0}, "cannot read mesh file: " + why);
    };
    std::error_code ec;
    fs::file_status status = fs::status(path, ec);
    if (fs::is_directory(status))
        throw fail(std::make_error_code(std::errc::is_a_directory).message());
    // A pipe would block fopen until a writer comes, a device like /dev/zero never ends.
    if (fs::exists(status) && !fs::is_regular_file(status))
        throw fail("not a regular file (a device, pipe or socket)");
    errno = 0;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw fail(system_reason(ENOENT));
    std::uintmax_t size = fs::file_size(path, ec);
    if (ec) throw fail(ec.message());
    if (size > limits::kMaxMeshFileBytes)
        throw InputError(SourceLoc{path, 0, 0},
                         fmt::format("mesh file has {} bytes, more than the limit of {}", size,
                                     limits::kMaxMeshFileBytes));
    std::string bytes(static_cast<std::size_t>(size), '\0');
    std::size_t got = std::fread(bytes.data(), 1, bytes.size(), f.get());
    if (std::ferror(f.get())) throw fail(system_reason(EIO));
    bytes.resize(got);  // the file may have shrunk since its size was taken
    return bytes;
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
