// Formatting of source positions and diagnostics.
#include "core/diag.h"

namespace strahl {

std::string line_col(const SourceLoc& loc) {
    return std::to_string(loc.line) + ":" + std::to_string(loc.col);
}

std::string to_string(const SourceLoc& loc) {
    if (!loc.valid()) return loc.file;
    return loc.file + ":" + line_col(loc);
}

std::string InputError::diagnostic() const {
    std::string where = to_string(loc_);
    return (where.empty() ? std::string("strahl") : where) + ": error: " + what();
}

}  // namespace strahl
