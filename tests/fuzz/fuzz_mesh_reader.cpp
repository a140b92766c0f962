// libFuzzer target for one mesh reader, chosen by STRAHL_FUZZ_MESH_NAME's extension (the build
// makes fuzz_obj, fuzz_stl, fuzz_ply and fuzz_off from this file). Any outcome but a mesh or
// an InputError is a finding; a mesh read must hold only valid indices and finite positions.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/diag.h"
#include "mesh/read_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        strahl::Mesh mesh = strahl::read_mesh_from_bytes(bytes, STRAHL_FUZZ_MESH_NAME);
        // Later stages index positions without checks: the reader is the gate.
        for (const auto& p : mesh.positions)
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) std::abort();
        for (const auto& t : mesh.triangles)
            for (std::int32_t i : t)
                if (i < 0 || static_cast<std::size_t>(i) >= mesh.positions.size()) std::abort();
        if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) std::abort();
    } catch (const strahl::InputError&) {
    }
    return 0;
}
