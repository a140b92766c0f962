// Formatting of source positions and diagnostics.
#include "core/diag.h"

#include <mutex>
#include <unordered_set>

namespace strahl {

const std::string FileName::kNoName;

FileName::FileName(std::string_view name) : name_(&kNoName) {
    if (name.empty()) return;
    // A node-based set: its strings never move, so the addresses handed out stay valid. Neither
    // it nor its lock is ever destroyed, for positions made or held during static destruction.
    static auto* mutex = new std::mutex;
    static auto* names = new std::unordered_set<std::string>;
    std::string key(name);
    const std::lock_guard<std::mutex> lock(*mutex);
    name_ = &*names->insert(std::move(key)).first;
}

std::string line_col(const SourceLoc& loc) {
    return std::to_string(loc.line) + ":" + std::to_string(loc.col);
}

std::string to_string(const SourceLoc& loc) {
    if (!loc.valid()) return loc.file.str();
    return loc.file.str() + ":" + line_col(loc);
}

std::string InputError::diagnostic() const {
    std::string where = to_string(loc_);
    return (where.empty() ? std::string("strahl") : where) + ": error: " + what();
}

}  // namespace strahl
