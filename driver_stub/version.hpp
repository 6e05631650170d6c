// The version and git commit the build embedded (cmake/VerVersion.cmake; "unknown" commit for a
// build from a source tree without .git). Linked from the ver_version library.
#pragma once

#include <string_view>

namespace ver {

/// The project version of CMakeLists.txt ("0.1.0").
std::string_view build_version();

/// The short git commit of the source tree at build time, "-dirty" appended when tracked files
/// had changes; "unknown" without git.
std::string_view build_commit();

}  // namespace ver
