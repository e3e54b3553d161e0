// Orbit camera and the named cameras.
#include "viewer/core/camera.hpp"

#include <algorithm>
#include <cmath>

namespace feedsim::viewer {
namespace {
constexpr double kMaxPitch = 89.5 * M_PI / 180.0;
}

Camera Camera::lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double fov_y) {
  Camera c;
  c.target = target;
  c.fov_y = fov_y;
  const Eigen::Vector3d d = target - eye;
  c.distance = std::max(0.05, d.norm());
  c.yaw = std::atan2(d.y(), d.x());
  c.pitch = std::clamp(std::atan2(d.z(), std::hypot(d.x(), d.y())), -kMaxPitch, kMaxPitch);
  return c;
}

Eigen::Vector3d Camera::forward() const {
  return {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
}

Eigen::Vector3d Camera::eye() const { return target - distance * forward(); }

Eigen::Matrix4f Camera::view() const {
  const Eigen::Vector3d f = forward();
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  const Eigen::Vector3d e = eye();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m.cast<float>();
}

Eigen::Matrix4f Camera::projection(double aspect) const {
  const double n = 0.01, f = 20.0, t = 1.0 / std::tan(fov_y / 2);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2 * f * n / (n - f);
  p(3, 2) = -1;
  return p.cast<float>();
}

void Camera::orbit(double dx, double dy) {
  const double k = 0.3 * M_PI / 180.0;
  yaw -= dx * k;
  pitch = std::clamp(pitch - dy * k, -kMaxPitch, kMaxPitch);
}

void Camera::pan(double dx, double dy, double height) {
  const Eigen::Vector3d f = forward();
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  const double m_per_px = 2 * distance * std::tan(fov_y / 2) / std::max(1.0, height);
  target += (-dx * s + dy * u) * m_per_px;
}

void Camera::zoom(double steps) { distance = std::clamp(distance * std::pow(0.9, steps), 0.05, 15.0); }

std::optional<Camera> namedCamera(const std::string& name, const SceneDef& scene) {
  const Eigen::Vector3d plate = scene.plate.pose.xyz;
  const Eigen::Vector3d head = scene.head.pose.xyz;
  const Eigen::Vector3d mount = scene.arm.mount.xyz;
  if (name == "side") {
    const Eigen::Vector3d target = (plate + head + mount) / 3.0 + Eigen::Vector3d(0.05, 0, 0.05);
    return Camera::lookAt(target + Eigen::Vector3d(0.2, -1.3, 0.3), target);
  }
  if (name == "top") {
    // straight down over the plate; the eye a hair behind (-x) so that +x is up the picture
    return Camera::lookAt(plate + Eigen::Vector3d(-0.001, 0, 0.42), plate);
  }
  if (name == "user") {
    const Eigen::Isometry3d T_head = scene.head.pose.transform();
    const Eigen::Vector3d eyes = T_head * Eigen::Vector3d(0.14, 0.0, 0.04);  // in front of the face
    return Camera::lookAt(eyes, plate + Eigen::Vector3d(0.0, 0.0, 0.05), 1.0);
  }
  return std::nullopt;
}

}  // namespace feedsim::viewer
