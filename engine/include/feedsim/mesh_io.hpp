// Mesh files and mesh URIs. Reading uses assimp (OBJ, STL, COLLADA, and the other formats it
// reads); the rest of the engine sees only geom::TriMesh.
#pragma once

#include <string>
#include <vector>

#include "feedsim/error.hpp"
#include "feedsim/geom.hpp"

namespace feedsim {

// Where mesh URIs are looked up: folders given with --package-path, then ROS_PACKAGE_PATH.
struct PackagePaths {
  std::vector<std::string> dirs;   // searched in order; each holds packages or is a package
  bool use_ros_package_path = true;  // also search the ROS_PACKAGE_PATH variable (':'-separated)
};

// The folders of the ROS_PACKAGE_PATH variable, in order (none when it is not set).
std::vector<std::string> rosPackagePath();

// A URI resolved to a file, or the list of paths tried.
struct ResolvedUri {
  std::string path;                 // the existing file, empty when not found
  std::vector<std::string> tried;   // every candidate path tried, in order
};

// Resolves a mesh URI as ROS users expect: "package://NAME/rel" -> DIR/NAME/rel (or DIR/rel when
// DIR itself is named NAME) for each package folder, then any folder named NAME up to 4 levels
// below each package folder (sorted order); "file:///abs" and "file://rel"; plain
// absolute paths; relative paths against `base_dir` (the URDF's folder). Error for other schemes.
Result<ResolvedUri> resolveMeshUri(const std::string& uri, const std::string& base_dir,
                                   const PackagePaths& paths);

// Loads every sub-mesh of a mesh file into one TriMesh with node transforms applied (file units,
// normally metres; COLLADA up-axis is ignored so Z-up files stay as authored, as in ROS).
// Errors name the file: "x.dae: unsupported or unreadable mesh: <assimp's reason>". assimp runs
// in a worker process (forked at the first import, kept for the later ones) under a deadline of
// 5 s + 20 s per MiB: "x.dae: mesh import: did not finish within 5.0 s (stopped)".
Result<geom::TriMesh> loadMeshFile(const std::string& path);

// Loads a mesh file keeping each sub-mesh separate, named after its node or mesh (regions,
// e.g. an OBJ's `o face` / `o mouth`), node transforms applied.
Result<std::vector<geom::TriMesh>> loadMeshRegions(const std::string& path);

}  // namespace feedsim
