// Finding a module beside the executable or in the installation's module folder.
#include "core/module_file.h"

#include <filesystem>
#include <system_error>

namespace strahl {

std::string module_file(const std::string& name) {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return name;
    const std::filesystem::path beside = exe.parent_path() / name;
    if (std::filesystem::exists(beside, ec)) return beside.string();
    return (exe.parent_path() / kInstalledModuleDir / name).lexically_normal().string();
}

}  // namespace strahl
