// A file name's extension in lower case: what every reader and writer picks its format by.
#pragma once

#include <cctype>
#include <filesystem>
#include <string>

namespace strahl {

/// "mesh.OBJ" → ".obj"; "" for a name without one.
inline std::string lowercase_extension(const std::filesystem::path& name) {
    std::string ext = name.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace strahl
