// Where strahl's own modules (the image file module, the window module) are: found relative to
// the executable, so a build tree and an installation each use their own.
#pragma once

#include <string>

namespace strahl {

/// The folder of the modules relative to the executable's in an installation (bin/strahl,
/// lib/strahl/); the build installs them there (src/CMakeLists.txt).
inline constexpr const char* kInstalledModuleDir = "../lib/strahl";

/// The module `name` beside the executable (a build tree: build/<preset>/), or else in
/// kInstalledModuleDir from it. Where neither holds it, the installed path, for the loader's
/// error to name; where the executable cannot be found, `name` alone (the loader's search).
std::string module_file(const std::string& name);

}  // namespace strahl
