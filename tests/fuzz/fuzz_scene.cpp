// libFuzzer target: strahl's native scene format, lexer → parser → builder, from memory.
// Any outcome but a loaded scene or an InputError with a position is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/diag.h"
#include "scene/load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> warnings;
    try {
        // No camera required, so inputs without one still reach the builder's later checks.
        strahl::load_scene_from_string(text, "fuzz.scene", &warnings, false);
    } catch (const strahl::InputError& e) {
        // Includes resolve against the working folder, which tools/fuzz keeps empty, so every
        // error is in this text and must say where.
        if (!e.loc().valid()) std::abort();
    }
    return 0;
}
