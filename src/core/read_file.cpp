// Reading a whole input file with its size checked first.
#include "core/read_file.h"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

namespace strahl {

namespace {

std::string system_reason(int fallback) {
    return std::generic_category().message(errno != 0 ? errno : fallback);
}

}  // namespace

FileContents read_whole_file(const std::string& path, std::uintmax_t max_bytes) {
    namespace fs = std::filesystem;
    FileContents out;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (fs::is_directory(status)) {
        out.reason = std::make_error_code(std::errc::is_a_directory).message();
        return out;
    }
    if (fs::exists(status) && !fs::is_regular_file(status)) {
        out.reason = "not a regular file (a device, pipe or socket)";
        return out;
    }
    if (fs::exists(status)) {
        const std::uintmax_t size = fs::file_size(path, ec);
        if (!ec && size > max_bytes) {
            out.status = FileContents::Status::too_large;
            out.size = size;
            return out;
        }
    }
    errno = 0;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) {
        out.reason = system_reason(ENOENT);
        return out;
    }
    char buf[1 << 16];
    size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) {
        out.bytes.append(buf, n);
        if (out.bytes.size() > max_bytes) {
            out.status = FileContents::Status::too_large;
            out.size = out.bytes.size();
            out.bytes.clear();
            return out;
        }
    }
    if (std::ferror(f.get())) {
        out.reason = system_reason(EIO);
        out.bytes.clear();
        return out;
    }
    out.status = FileContents::Status::read;
    return out;
}

}  // namespace strahl
