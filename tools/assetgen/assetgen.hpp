// feedsim-assetgen: generators for our own assets. Each writer puts its files under `root`
// (normally the project's assets/ folder) and returns the relative paths it wrote.
#pragma once

#include <string>
#include <vector>

#include "feedsim/error.hpp"

namespace feedsim::assetgen {

// Writes `text` to root/rel (creating folders); appends rel to `written`. Fails naming the path.
Status writeText(const std::string& root, const std::string& rel, const std::string& text,
                 std::vector<std::string>& written);

// assets/jaco/: our j2n6s300 URDF from Kinova's DH facts and its link meshes (the URDF also
// describes the tool: holder, spoon, pusher, whose meshes writeSceneAssets writes).
Status writeJacoAssets(const std::string& root, std::vector<std::string>& written);
// assets/plates/, assets/head/, assets/table/, assets/utensils/: plates in three sizes, the user
// head, the table, and the tool's visual meshes.
Status writeSceneAssets(const std::string& root, std::vector<std::string>& written);

}  // namespace feedsim::assetgen
