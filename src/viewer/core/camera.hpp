// The viewer's orbit camera (z up): a target point, yaw about z, pitch above the horizon and a
// distance; mouse orbit, pan and zoom; and the named cameras of a scene (side, top, user).
// World frame, m, rad. Matrices are OpenGL's (column-major, right-handed, clip z in [-1, 1]).
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "feedsim/scene.hpp"

namespace feedsim::viewer {

struct Camera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double yaw = 0.0;         // rad about +z; 0 looks along +x
  double pitch = 0.0;       // rad; negative looks down, within +-89.5 deg
  double distance = 1.0;    // m from the eye to the target, >= 0.05
  double fov_y = 0.75;      // rad, vertical field of view

  // A camera at `eye` looking at `target`.
  static Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double fov_y = 0.75);
  Eigen::Vector3d forward() const;  // unit vector from the eye to the target
  Eigen::Vector3d eye() const;
  Eigen::Matrix4f view() const;                        // world -> eye
  Eigen::Matrix4f projection(double aspect) const;     // eye -> clip; near 0.01 m, far 20 m
  // Mouse gestures, in pixels of a window `height` pixels high: orbit turns by 0.3 deg a pixel,
  // pan moves the target with the point under the mouse, zoom scales the distance by 0.9 per step.
  void orbit(double dx, double dy);
  void pan(double dx, double dy, double height);
  void zoom(double steps);
};

// The scene's named camera: "side" (from the user's right, the arm, plate and head in view),
// "top" (over the plate, looking down, +x up the picture), "user" (from the user's eyes to the
// plate); nullopt for another name.
std::optional<Camera> namedCamera(const std::string& name, const SceneDef& scene);

}  // namespace feedsim::viewer
