// Paths, profiles and motions (feedsim/motion.hpp).
#include <algorithm>
#include <cmath>

#include "feedsim/motion.hpp"

namespace feedsim::motion {
namespace {

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

class LinePath : public Path {
 public:
  LinePath(const Eigen::Isometry3d& T0, const Eigen::Isometry3d& T1)
      : T0_(T0), q0_(T0.linear()), q1_(T1.linear()), dp_(T1.translation() - T0.translation()),
        dw_(T0.linear() * rotationVector(T0.linear().transpose() * T1.linear())) {}
  PathPoint at(double u) const override {
    u = std::clamp(u, 0.0, 1.0);
    PathPoint pt;
    pt.T.linear() = q0_.slerp(u, q1_).toRotationMatrix();
    pt.T.translation() = T0_.translation() + u * dp_;
    pt.dp = dp_;
    pt.dw = dw_;  // slerp turns at a constant rate about a fixed world axis
    return pt;
  }
  double length() const override { return 1.0; }

 private:
  Eigen::Isometry3d T0_;
  Eigen::Quaterniond q0_, q1_;
  Eigen::Vector3d dp_, dw_;
};

class LoweredPath : public Path {
 public:
  LoweredPath(std::shared_ptr<const Path> p, double dz) : p_(std::move(p)), dz_(dz) {}
  PathPoint at(double u) const override {
    PathPoint pt = p_->at(u);
    pt.T.translation().z() -= dz_;
    return pt;
  }
  double length() const override { return p_->length(); }

 private:
  std::shared_ptr<const Path> p_;
  double dz_;
};

class CurvePath : public Path {
 public:
  CurvePath(const ToolCurve& c, const Eigen::Isometry3d& T_world_C, const Eigen::Matrix3d& R_tangent_tip)
      : c_(c), T_(T_world_C), R_tt_(R_tangent_tip), L_(curveLength(c)) {}
  PathPoint at(double s) const override {
    s = std::clamp(s, 0.0, L_);
    const double z = zAtLength(c_, s);
    const CurveState st = curveState(c_, z, 1.0);  // unit forward speed: derivatives per metre of arc
    PathPoint pt;
    pt.T.linear() = T_.linear() * st.R * R_tt_;
    pt.T.translation() = T_ * st.p;
    pt.dp = T_.linear() * st.v;
    // The exact rate of R = Ry(theta) Rx(-phi): theta' y + Ry(theta) (-phi' x). For one-plane
    // curves this is the paper's planar rate (st.omega); for two planes the paper's sum of the
    // planar rates holds only to first order, and the tracked reference must be consistent.
    const double dx = c_.x.d1(z), dy = c_.y.d1(z), dz_ds = 1.0 / std::sqrt(1.0 + dx * dx + dy * dy);
    const double dtheta = c_.x.d2(z) / (1.0 + dx * dx) * dz_ds, dphi = c_.y.d2(z) / (1.0 + dy * dy) * dz_ds;
    const Eigen::Matrix3d Ry = Eigen::AngleAxisd(std::atan(dx), Eigen::Vector3d::UnitY()).toRotationMatrix();
    pt.dw = T_.linear() * (dtheta * Eigen::Vector3d::UnitY() - dphi * (Ry * Eigen::Vector3d::UnitX()));
    return pt;
  }
  double length() const override { return L_; }

 private:
  ToolCurve c_;
  Eigen::Isometry3d T_;
  Eigen::Matrix3d R_tt_;
  double L_;
};

class ArcPath : public Path {
 public:
  ArcPath(const Eigen::Vector3d& centre, double R, double phi0, int dir, double blade_angle)
      : c_(centre), R_(R), phi0_(phi0), dir_(dir >= 0 ? 1.0 : -1.0),
        yaw_(Eigen::AngleAxisd(dir_ * blade_angle, Eigen::Vector3d::UnitZ()).toRotationMatrix()) {}
  PathPoint at(double s) const override {
    s = std::clamp(s, 0.0, length());
    const double phi = phi0_ + dir_ * s / R_;
    const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0.0);
    const Eigen::Vector3d tangent = dir_ * Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0.0);
    PathPoint pt;
    pt.T.translation() = c_ + R_ * radial;
    pt.T.linear().col(2) = -Eigen::Vector3d::UnitZ();    // z: down (the pusher points at the floor)
    pt.T.linear().col(1) = -radial;                      // y: towards the centre (tool and hand over the plate)
    pt.T.linear().col(0) = pt.T.linear().col(1).cross(pt.T.linear().col(2));  // x = y x z: the blade normal, along the motion's line
    pt.T.linear() = yaw_ * pt.T.linear();                // the blade's outer end ahead by blade_angle
    pt.dp = tangent;
    pt.dw = Eigen::Vector3d(0.0, 0.0, dir_ / R_);        // eq. (11): omega = v / R = pi / t
    return pt;
  }
  double length() const override { return M_PI * R_; }  // eq. (10): t = pi R / v

 private:
  Eigen::Vector3d c_;
  double R_, phi0_, dir_;
  Eigen::Matrix3d yaw_;
};

}  // namespace

std::unique_ptr<Path> linePath(const Eigen::Isometry3d& T0, const Eigen::Isometry3d& T1) {
  return std::make_unique<LinePath>(T0, T1);
}

std::unique_ptr<Path> curvePath(const ToolCurve& curve, const Eigen::Isometry3d& T_world_C,
                                const Eigen::Matrix3d& R_tangent_tip) {
  return std::make_unique<CurvePath>(curve, T_world_C, R_tangent_tip);
}

std::unique_ptr<Path> arcPath(const Eigen::Vector3d& centre, double radius, double phi0, int direction,
                              double blade_angle) {
  return std::make_unique<ArcPath>(centre, radius, phi0, direction, blade_angle);
}

std::unique_ptr<Path> loweredPath(std::shared_ptr<const Path> path, double dz) {
  return std::make_unique<LoweredPath>(std::move(path), dz);
}

double Profile::duration() const {
  if (U <= 0.0) return 0.0;
  const double ta = vmax / amax;
  if (amax * ta * ta >= U) return 2.0 * std::sqrt(U / amax);  // triangular: never reaches vmax
  return 2.0 * ta + (U - amax * ta * ta) / vmax;
}

double Profile::u(double t) const {
  const double T = duration();
  if (t <= 0.0 || U <= 0.0) return 0.0;
  if (t >= T) return U;
  const double vpeak = std::min(vmax, std::sqrt(U * amax)), ta = vpeak / amax;
  if (t < ta) return 0.5 * amax * t * t;
  if (t > T - ta) return U - 0.5 * amax * (T - t) * (T - t);
  return 0.5 * amax * ta * ta + vpeak * (t - ta);
}

double Profile::du(double t) const {
  const double T = duration();
  if (t <= 0.0 || t >= T || U <= 0.0) return 0.0;
  const double vpeak = std::min(vmax, std::sqrt(U * amax)), ta = vpeak / amax;
  if (t < ta) return amax * t;
  if (t > T - ta) return amax * (T - t);
  return vpeak;
}

void Motion::reference(double t, Eigen::Isometry3d& T, Eigen::Vector3d& v, Eigen::Vector3d& w) const {
  const PathPoint pt = path->at(profile.u(t));
  const double du = profile.du(t);
  T = pt.T;
  v = pt.dp * du;
  w = pt.dw * du;
}

Motion makeMotion(std::string state, std::string tool, std::shared_ptr<const Path> path, double speed,
                  const MotionLimits& lim) {
  // Largest |dp/du| and |dw/du| along the path (sampled densely; the paths are smooth).
  double dp = 0.0, dw = 0.0;
  const double U = path->length();
  for (int k = 0; k <= 200; ++k) {
    const PathPoint pt = path->at(U * k / 200.0);
    dp = std::max(dp, pt.dp.norm());
    dw = std::max(dw, pt.dw.norm());
  }
  constexpr double kShare = kMotionLimitShare;
  const double v = std::min(speed, kShare * lim.linear_speed);
  double vmax = 1e9, amax = 1e9;
  if (dp > 1e-12) {
    vmax = std::min(vmax, v / dp);
    amax = std::min(amax, kShare * lim.linear_accel / dp);
  }
  if (dw > 1e-12) {
    vmax = std::min(vmax, kShare * lim.angular_speed / dw);
    amax = std::min(amax, kShare * lim.angular_accel / dw);
  }
  if (dp <= 1e-12 && dw <= 1e-12) vmax = amax = 1.0;  // a path that does not move
  Motion m;
  m.state = std::move(state);
  m.tool = std::move(tool);
  m.path = std::move(path);
  m.profile = Profile{U, vmax, amax};
  m.peak_linear_speed = std::min(vmax, std::sqrt(U * amax)) * dp;
  m.peak_angular_speed = std::min(vmax, std::sqrt(U * amax)) * dw;
  return m;
}

Result<Motion> makeTimedMotion(std::string state, std::string tool, std::shared_ptr<const Path> path, double duration,
                               const MotionLimits& lim) {
  // The fastest motion the limits allow tells the acceleration in u and the largest speed.
  Motion m = makeMotion(state, tool, path, 1e9, lim);
  const double U = m.profile.U, a = m.profile.amax, T = duration;
  if (!(T > 0.0)) return Error{"motion '" + state + "': duration must be > 0"};
  // U = v (T - v / a)  =>  v = (a T - sqrt(a^2 T^2 - 4 a U)) / 2 (the slower root).
  const double disc = a * a * T * T - 4.0 * a * U;
  if (disc < 0.0 || m.duration() > T)
    return Error{"motion '" + state + "' cannot last " + std::to_string(T) + " s within the speed and acceleration limits (it needs at least " +
                 std::to_string(m.duration()) + " s)"};
  const double v = 0.5 * (a * T - std::sqrt(disc));
  m.profile.vmax = v;
  double dpmax = 0.0, dwmax = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const PathPoint pt = path->at(U * k / 200.0);
    dpmax = std::max(dpmax, pt.dp.norm());
    dwmax = std::max(dwmax, pt.dw.norm());
  }
  m.peak_linear_speed = v * dpmax;
  m.peak_angular_speed = v * dwmax;
  return m;
}

}  // namespace feedsim::motion
