// The executable's way to OpenImageIO, for the formats strahl does not encode itself (JPEG,
// TIFF, BMP, Targa, EXR, Radiance HDR): its ~260 shared libraries take ~0.35 s of CPU and ~115 MiB
// to load, so the executable does not link them. It loads the image module (libstrahl-io.so,
// found by core/module_file.h) on a background thread once the output's format is known to
// need it, and waits for it only when the image is written.
#pragma once

#include <string>

#include "core/image.h"

namespace strahl {

/// Starts loading the image module in the background; later calls do nothing.
void start_loading_image_module();

/// Whether the module was ever started loading (and so sits in the process, or soon will):
/// the process then ends without the normal exit, which would wait for a load in progress and
/// then run the destructors of the libraries it brought (about 8 ms), for nothing.
bool image_module_started();

/// Whether the module is still loading.
bool image_module_loading();

/// Writes the image through the module (see write_image() in io/image_io.h for what it does),
/// waiting for the module first. Throws RuntimeFailure if it cannot be loaded or the write
/// fails, InputError for a bad path.
void write_image_via_module(const std::string& path, const Image& image);

}  // namespace strahl
