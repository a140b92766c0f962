// A main for the fuzz targets without libFuzzer: replays every file of one extension found under
// the folders given, one input at a time, as libFuzzer replays a corpus. The test suite builds
// each target with it (gcc, and under the sanitize preset its sanitizers), so every target keeps
// building and its seeds keep passing without a clang build; tools/fuzz does the fuzzing.
// Usage: TARGET EXT DIR...   (EXT in lower case; any case of it matches.) A finding aborts, as
// under libFuzzer; no input found exits 1.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/file_extension.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> bytes_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s EXT DIR...\n", argv[0]);
        return 2;
    }
    std::string extension = ".";
    extension += argv[1];
    std::vector<fs::path> inputs;
    for (int i = 2; i < argc; ++i)
        for (const auto& entry : fs::recursive_directory_iterator(argv[i]))
            if (entry.is_regular_file() && strahl::lowercase_extension(entry.path()) == extension)
                inputs.push_back(entry.path());
    // Sorted, so a finding is reported at the same input on every run.
    std::sort(inputs.begin(), inputs.end());
    for (const fs::path& input : inputs) {
        // Named first: an abort in the target leaves the culprit as the last line.
        std::fprintf(stderr, "replaying %s\n", input.c_str());
        std::vector<std::uint8_t> data = bytes_of(input);
        LLVMFuzzerTestOneInput(data.data(), data.size());
    }
    std::printf("replayed %zu %s inputs\n", inputs.size(), extension.c_str());
    return inputs.empty() ? 1 : 0;
}
