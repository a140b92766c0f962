// What the two scene-format fuzz targets share: the bytes loaded from memory as a scene file
// named `name` (its extension picks the reader). Any outcome but a scene or an InputError
// that says where is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/diag.h"
#include "scene/load.h"

inline int fuzz_load_scene(const std::uint8_t* data, std::size_t size, const char* name) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> warnings;
    try {
        // No camera required, so inputs without one still reach the builder's later checks.
        strahl::load_scene_from_string(text, name, &warnings, false);
    } catch (const strahl::InputError& e) {
        // Includes resolve against the working folder, which tools/fuzz keeps empty, so every
        // error is in this text and must say where.
        if (!e.loc().valid()) std::abort();
    }
    return 0;
}
