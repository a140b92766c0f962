// Writing a file so that a failure at any point leaves the old file as it was and no temporary
// file: the bytes go to a temporary name beside the target, are synced to the disk and renamed.
// The target keeps what a write in place would keep: it stays behind its symbolic links, and an
// existing file keeps its permission bits.
// The image writer (io/image_io.cpp) and the mesh writers share it.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace strahl {

/// The file that writing `path` replaces: the end of its chain of symbolic links, so that a
/// link is written through (as `>` in a shell does) rather than replaced by a file; `path` if it
/// is no link. Throws RuntimeFailure for a chain longer than the system follows.
std::filesystem::path resolve_output(const std::filesystem::path& path);

/// Why no file can be made beside `target` (the temporary file of a write), or "" if one can:
/// tried by making that file and removing it at once. A folder's mode does not stop root, and
/// some folders (a read-only mount, /proc) refuse new files to anyone; the attempt sees both.
std::string cannot_create_beside(const std::filesystem::path& target);

/// The temporary name for `target`: beside it (so the rename cannot cross file systems), hidden,
/// tagged with the process id, and with the target's extension (an encoder may pick its format
/// by it).
std::filesystem::path temporary_path(const std::filesystem::path& target);

/// For a file written by someone else (an encoder that writes its own files) to the temporary
/// name: syncs it to the disk; false (errno set) if that fails.
bool sync_file(const std::filesystem::path& path);

/// Renames the finished temporary file onto `target`, giving it the permission bits of the
/// file it replaces, if there is one; throws RuntimeFailure with the system's reason (the
/// caller removes the temporary file).
void replace_with(const std::filesystem::path& temp, const std::filesystem::path& target);

/// `bytes` become the file `path` (through its symbolic links), or it stays as it was: written
/// to the temporary name with every step checked, synced and renamed. Throws RuntimeFailure "cannot
/// write '<path>': <reason>".
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace strahl
