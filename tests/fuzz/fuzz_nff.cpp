// libFuzzer target: the NFF reader (scene/nff_reader.h), from memory. Any outcome but a scene
// or an InputError with a position is a finding.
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
        strahl::load_scene_from_string(text, "fuzz.nff", &warnings, false);
    } catch (const strahl::InputError& e) {
        if (!e.loc().valid()) std::abort();
    }
    return 0;
}
