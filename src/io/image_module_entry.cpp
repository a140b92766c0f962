// The entry point of the image module (libstrahl-io.so), the one symbol the executable looks up.
#include <cstdio>
#include <cstring>

#include "core/diag.h"
#include "io/image_io.h"

/// Writes `image` to `path`; 0 on success, else the message in `error` (1 runtime failure,
/// 2 bad input), so no C++ exception crosses the module boundary.
extern "C" __attribute__((visibility("default"))) int strahl_io_write_image(
    const char* path, const strahl::Image* image, char* error, std::size_t error_size) {
    auto report = [&](const char* what, int code) {
        std::snprintf(error, error_size, "%s", what);
        return code;
    };
    try {
        strahl::write_image(path, *image);
        return 0;
    } catch (const strahl::InputError& e) {
        return report(e.what(), 2);
    } catch (const std::exception& e) {
        return report(e.what(), 1);
    }
}
