// OFF, Geomview's Object File Format: an optional "OFF" keyword (with the C, N and ST
// prefixes), the counts "vertices faces edges", one vertex per line, then one face per line as
// "n i0 ... i(n-1)" with an optional colour; '#' comments anywhere.
#pragma once

#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace strahl {

/// Reads positions, normals (NOFF) and faces (fans); colours and texture coordinates are
/// checked to be numbers and dropped. Binary OFF and the 4D/nD variants are refused.
Mesh read_off(std::string_view bytes, const std::string& name);

}  // namespace strahl
