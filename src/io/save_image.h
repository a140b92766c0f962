// How the commands write an image: strahl's own formats (PNG, PPM, PFM) by its own encoders,
// the others through OpenImageIO in the image module (io/image_module.h), which only a command
// writing such a format loads.
#pragma once

#include <string>

#include "core/image.h"

namespace strahl {

/// For an output path already checked (check_output_path): starts loading the image module in
/// the background if the format needs it, so the load overlaps the work before the write.
void prepare_image_output(const std::string& path);

/// Writes the image as write_image (io/image_io.h) does, through the image module only for the
/// formats strahl does not encode itself. Throws RuntimeFailure if the write fails or the
/// module cannot be loaded, InputError for a bad path.
void save_image(const std::string& path, const Image& image);

}  // namespace strahl
