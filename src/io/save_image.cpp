// Own formats here, the rest through the image module.
#include "io/save_image.h"

#include "io/image_formats.h"
#include "io/image_module.h"
#include "io/own_formats.h"

namespace strahl {

void prepare_image_output(const std::string& path) {
    const FormatInfo* format = find_format(path);
    if (format && !is_own_format(*format)) start_loading_image_module();
}

void save_image(const std::string& path, const Image& image) {
    check_output_format(path);
    const FormatInfo& format = *find_format(path);
    if (is_own_format(format))
        write_own_format(path, format, image);
    else
        write_image_via_module(path, image);
}

}  // namespace strahl
