// libFuzzer target: strahl's native scene format, lexer → parser → builder, from memory.
#include "fuzz_load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz_load_scene(data, size, "fuzz.scene");
}
