// The executable's way to OpenImageIO: its ~270 shared libraries take 0.2-0.4 s to load, so
// strahl loads the image module (libstrahl-io.so, beside the executable) on a background thread
// while it parses and renders, and only waits for it when the image is written.
#pragma once

#include <string>

#include "render/image.h"

namespace strahl {

/// Starts loading the image module in the background; later calls do nothing.
void start_loading_image_module();

/// Whether the module is still loading: the process cannot end normally before it has (the
/// dynamic loader finishes first), so main() ends it at once instead.
bool image_module_loading();

/// Writes the image through the module (see write_image() in io/image_io.h for what it does),
/// waiting for the module first. Throws RuntimeFailure if it cannot be loaded or the write
/// fails, InputError for a bad path.
void write_image_via_module(const std::string& path, const Image& image);

}  // namespace strahl
