// Temporary file, sync, rename: see file_output.h.
#include "core/file_output.h"

#include <fcntl.h>
#include <fmt/core.h>
#include <sys/stat.h>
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

fs::path resolve_output(const fs::path& path) {
    // Linux follows at most 40 links in a path (ELOOP).
    fs::path file = path;
    for (int hops = 0; hops <= 40; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(file, ec)) return file;
        fs::path to = fs::read_symlink(file, ec);
        if (ec) throw RuntimeFailure(ec.message());
        file = to.is_absolute() ? to : file.parent_path() / to;
    }
    throw RuntimeFailure(std::strerror(ELOOP));
}

std::string cannot_create_beside(const fs::path& target) {
    const fs::path probe = temporary_path(target);
    // No O_EXCL: a file of this name is a leftover of this process id, which the write would
    // replace anyway.
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
    if (fd < 0) return system_reason();
    ::close(fd);
    ::unlink(probe.c_str());
    return std::string();
}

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
    // The read, write and execute bits only: set-user-id and the like are not handed on to
    // new contents.
    struct stat old;
    if (::stat(target.c_str(), &old) == 0 && ::chmod(temp.c_str(), old.st_mode & 0777) != 0)
        throw RuntimeFailure(system_reason());
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) throw RuntimeFailure(ec.message());
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
    fs::path target, temp;
    try {
        target = resolve_output(path);
        temp = temporary_path(target);
        write_durably(temp, bytes);
        replace_with(temp, target);
    } catch (const RuntimeFailure& e) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw RuntimeFailure(fmt::format("cannot write '{}': {}", path, e.what()));
    }
}

}  // namespace strahl
