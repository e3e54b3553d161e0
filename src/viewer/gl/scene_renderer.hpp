// Draws a Session's scene with OpenGL 3.3: the arm's link visuals (URDF colours), the table,
// the plate and head by region, the food particles (coloured by fate), lit and shaded; bodies
// in contact tinted (contacts with the food left out), the head red for 3 s of simulated time
// after a safety stop; then the overlay lines (overlay.hpp). World frame, m.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "feedsim/error.hpp"
#include "feedsim/session.hpp"
#include "viewer/core/camera.hpp"
#include "viewer/gl/mesh.hpp"
#include "viewer/gl/overlay.hpp"
#include "viewer/gl/shader.hpp"

namespace feedsim::viewer::gl {

class SceneRenderer {
 public:
  // Uploads the scene's meshes and builds the shaders (needs a current GL 3.3 context).
  static Result<std::unique_ptr<SceneRenderer>> create(const SceneModel& scene);
  // Clears the bound framebuffer (width x height px) and draws the session's state now;
  // `contacts`: also contact points and force arrows.
  void draw(const Session& session, const Camera& camera, int width, int height, bool contacts);

 private:
  SceneRenderer() = default;
  struct Part {
    std::string name;       // contact name: link name, "table", "plate/wall", "head/face"
    int link = -1;          // arm link (drawn at its pose) or -1 (static, at T)
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    Eigen::Vector3f rgb;
    Mesh mesh;
  };
  std::vector<Part> parts_;
  Mesh particle_;           // a food particle at the origin
  Program lit_, flat_;
  Lines lines_, grid_;  // the overlay, rebuilt each frame; a floor grid (4 m, 20 cm cells)
  Overlay overlay_;
  std::vector<float> instances_;
};

}  // namespace feedsim::viewer::gl
