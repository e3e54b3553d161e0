// Time to load a scene from nothing: the scene file (loadSceneFile), the arm's URDF and meshes,
// the plate and the head (compileScene), and the world built from them (populateWorld: Bullet
// bodies and convex hulls). Wall-clock ms.
#pragma once

#include <string>

#include "feedsim/error.hpp"

namespace feedsim::bench {

struct LoadTime {
  double scene_ms = 0.0;    // the scene file
  double compile_ms = 0.0;  // model, meshes, plate, head
  double world_ms = 0.0;    // the physics world
  double total() const { return scene_ms + compile_ms + world_ms; }
};
// Loads `scene` (default: the default scene) once, timing each part.
Result<LoadTime> timeLoad(const std::string& scene = "");

}  // namespace feedsim::bench
