// URDF front-end: reads a URDF file (urdfdom) and its meshes (assimp) into a RobotModel.
// Errors name the file, the line and the element: "x.urdf:42: <joint name=\"elbow\">: ...".
#pragma once

#include <string>

#include "feedsim/error.hpp"
#include "feedsim/mesh_io.hpp"
#include "feedsim/model.hpp"

namespace feedsim {

struct UrdfOptions {
  PackagePaths packages;       // where package:// mesh URIs are searched
  bool load_meshes = true;     // false: mesh elements keep mesh = -1 and no file is read
};

// Loads and checks a URDF file: XML, structure (one root, known parents/children), joint types
// (fixed/revolute/continuous/prismatic), limits, inertias (mass >= 0, inertia positive
// semi-definite and physically valid, movable joints carry mass), geometry and meshes.
Result<RobotModel> loadUrdfFile(const std::string& path, const UrdfOptions& options = {});

// The same from a string; `source` names it in errors and `base_dir` anchors relative mesh paths.
Result<RobotModel> loadUrdfString(const std::string& xml, const std::string& source,
                                  const std::string& base_dir, const UrdfOptions& options = {});

}  // namespace feedsim
