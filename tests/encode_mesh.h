// Mesh files the tests make: STL (binary and ASCII), PLY, OFF and OBJ, each as the file's
// bytes (for tests that stay in memory), and binary STL written to a file.
#pragma once

#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace strahl {

enum class PlyEncoding { ascii, binary_little_endian, binary_big_endian };

/// Binary STL: positions rounded to float32, facet normals from the winding.
std::string encode_stl_binary(const Mesh& mesh);
/// ASCII STL, every number as the shortest decimal that reads back to the same double.
std::string encode_stl_ascii(const Mesh& mesh);
/// PLY with double coordinates (and nx ny nz if the mesh has normals), int indices.
std::string encode_ply(const Mesh& mesh, PlyEncoding encoding);
/// OFF (NOFF with normals), shortest round-trip decimals.
std::string encode_off(const Mesh& mesh);
/// OBJ, 1-based indices, "f a//a ..." with normals.
std::string encode_obj(const Mesh& mesh);

/// Writes encode_stl_binary(mesh) to `path` (core/file_output.h: the old file stays if the write
/// fails); throws RuntimeFailure if the file cannot be written.
void write_stl_binary(const Mesh& mesh, const std::string& path);

}  // namespace strahl
