// The executable's way to OpenImageIO: its ~270 shared libraries take 0.2-0.4 s to load, so
// strahl loads the image module (libstrahl-io.so, beside the executable) on a background thread,
// at a lower priority than the render, and only waits for it when the image is written.
#pragma once

#include <string>

#include "core/image.h"

namespace strahl {

/// Starts loading the image module in the background; later calls do nothing.
void start_loading_image_module();

/// Whether the module was ever started loading (and so sits in the process, or soon will):
/// the process then ends without the normal exit, which would wait for a load in progress and
/// then run the destructors of the ~260 libraries it brought (about 8 ms), for nothing.
bool image_module_started();

/// Whether the module is still loading.
bool image_module_loading();

/// Writes the image through the module (see write_image() in io/image_io.h for what it does),
/// waiting for the module first. Throws RuntimeFailure if it cannot be loaded or the write
/// fails, InputError for a bad path.
void write_image_via_module(const std::string& path, const Image& image);

}  // namespace strahl
