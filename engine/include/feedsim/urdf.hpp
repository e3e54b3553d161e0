// URDF front-end: reads a URDF file (urdfdom) and its meshes (assimp) into a RobotModel.
// Errors name the file, the line and the element: "x.urdf:42: <joint name=\"elbow\">: ...".
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "feedsim/error.hpp"
#include "feedsim/mesh_io.hpp"
#include "feedsim/model.hpp"

namespace feedsim {

struct UrdfOptions {
  PackagePaths packages;       // where package:// mesh URIs are searched
  bool load_meshes = true;     // false: mesh elements keep mesh = -1 and no file is read
  // Not empty: every mesh file must be, its symbolic links followed, below one of these folders
  // or of ROS_PACKAGE_PATH's (a URDF a scene names without --allow-io; compileScene sets it).
  // Error: "x.urdf:12: <link name=\"a\">: mesh '../../etc/m.stl' leads outside the allowed
  // folders to /etc/m.stl (needs --allow-io)".
  std::vector<std::string> confine_meshes_to;
  // Limits checked before any parser or Bullet sees the file (docs/reliability.md):
  std::size_t max_file_bytes = 16u << 20;  // bytes of URDF text
  int max_xml_depth = 64;                  // nesting of XML elements
  int max_links = 1000;                    // <link> elements
};

// Physical ranges every URDF number is checked against (besides being finite).
inline constexpr double kMaxLinkMass = 1e4;     // kg per link
inline constexpr double kMaxShapeSize = 100.0;  // m: box sizes, radii, lengths, scaled mesh extents
inline constexpr double kMaxMeshScale = 1e3;    // per-axis mesh scale, in (0, kMaxMeshScale]

// Loads and checks a URDF file: size, UTF-8, XML depth, no DOCTYPE, every number finite, structure (one
// root, known parents/children, a tree: no joint from a link to itself, one parent per link, at
// most max_links links), joint types
// (fixed/revolute/continuous/prismatic), limits, inertias (mass >= 0, inertia positive
// semi-definite and physically valid, movable joints carry mass), geometry and meshes.
Result<RobotModel> loadUrdfFile(const std::string& path, const UrdfOptions& options = {});

// The same from a string; `source` names it in errors and `base_dir` anchors relative mesh paths.
Result<RobotModel> loadUrdfString(const std::string& xml, const std::string& source,
                                  const std::string& base_dir, const UrdfOptions& options = {});

}  // namespace feedsim
