// Whether a file stays inside the folders it may be read from (private to the engine): the check
// behind checkConfinedPath (scene.hpp) and the URDF loader's confined meshes (UrdfOptions).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace feedsim::io {

// `file` (absolute or relative to the working folder) with its symbolic links followed, when it
// is not below any of `folders` (theirs followed too); nullopt when it is below one, or when
// `folders` is empty.
std::optional<std::string> outsideFolders(const std::string& file, const std::vector<std::string>& folders);

}  // namespace feedsim::io
