// Reading a whole input file: the scene, NFF and mesh readers' one way to the disk.
#pragma once

#include <cstdint>
#include <string>

namespace strahl {

/// What reading a file gave: its bytes, or why not.
struct FileContents {
    enum class Status { read, failed, too_large };
    Status status = Status::failed;
    std::string bytes;        ///< the whole file (Status::read)
    std::string reason;       ///< the system's explanation (Status::failed)
    std::uintmax_t size = 0;  ///< the file's size (Status::too_large)
};

/// The whole file at `path`, refused if it has more than `max_bytes`: a directory, a device, a
/// pipe or a socket fails (a pipe would block the open until a writer comes, a device like
/// /dev/zero never ends), as does a file that cannot be opened or read. The size is checked
/// before anything is read, and again as it is read (the file may grow meanwhile).
FileContents read_whole_file(const std::string& path, std::uintmax_t max_bytes);

}  // namespace strahl
