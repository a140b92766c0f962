// Temporary file, sync, rename: see file_output.h.
#include "core/file_output.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/diag.h"

namespace strahl {

namespace fs = std::filesystem;

namespace {

std::string system_reason() {
    return std::strerror(errno != 0 ? errno : EIO);
}

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

/// Writes `bytes` to `path` and syncs them to the disk; throws RuntimeFailure with the reason.
void write_durably(const fs::path& path, std::string_view bytes) {
    errno = 0;
    File f(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!f) throw RuntimeFailure(system_reason());
    if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() ||
        std::fflush(f.get()) != 0 || ::fsync(::fileno(f.get())) != 0)
        throw RuntimeFailure(system_reason());
    if (std::fclose(f.release()) != 0) throw RuntimeFailure(system_reason());
}

}  // namespace

fs::path temporary_path(const fs::path& target) {
    std::string name = fmt::format(".{}.strahl-tmp-{}{}", target.stem().string(),
                                   static_cast<long>(getpid()), target.extension().string());
    return target.parent_path() / name;
}

bool sync_file(const fs::path& path) {
    File f(std::fopen(path.c_str(), "rb"), &std::fclose);
    return f && ::fsync(::fileno(f.get())) == 0;
}

void replace_with(const fs::path& temp, const fs::path& target) {
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) throw RuntimeFailure(ec.message());
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
    const fs::path target(path);
    const fs::path temp = temporary_path(target);
    try {
        write_durably(temp, bytes);
        replace_with(temp, target);
    } catch (const RuntimeFailure& e) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw RuntimeFailure(fmt::format("cannot write '{}': {}", path, e.what()));
    }
}

}  // namespace strahl
