// libFuzzer target: the NFF reader (scene/nff_reader.h), from memory.
#include "fuzz_load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz_load_scene(data, size, "fuzz.nff");
}
