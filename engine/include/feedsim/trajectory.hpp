// The paper's tool-frame trajectory framework (Section II, eqs. 1-11) as pure functions.
// Units: SI (m, rad, s) unless a name says otherwise (eq. 9 is printed in centimetres).
// Frames: a curve lives in its start frame C, fixed when the motion starts: z forward, x(z) in
// the C ZX plane, y(z) in the C ZY plane. C is the tool frame at the start only if x'(0) = y'(0)
// = 0; the tool's orientation in C is curveState(c, z, v).R (the scoop starts with y'(0) = -0.6:
// pitched atan(0.6) = 31 deg nose-down in a level C). See docs/motion.md for the equation map.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "feedsim/error.hpp"

namespace feedsim::motion {

// Eq. (2): a tool-frame vector v_tool (velocity, angular velocity) in the base frame: R * v_tool.
Eigen::Vector3d toBase(const Eigen::Matrix3d& R_base_tool, const Eigen::Vector3d& v_tool);

// Eq. (3): x(z) = sum_i a[i] z^i, z in m, x in m (a[i] in m^(1-i)). Empty = the zero polynomial.
struct Polynomial {
  std::vector<double> a;
  double value(double z) const;  // x(z) (m)
  double d1(double z) const;     // dx/dz
  double d2(double z) const;     // d2x/dz2 (1/m)
  // The polynomial whose values and argument are in metres, from coefficients printed for
  // x[cm] = sum a_cm[i] z[cm]^i: a[i] = a_cm[i] * 100^(i-1).
  static Polynomial fromCentimetres(const std::vector<double>& a_cm);
};

// Eq. (4): orientation about the plane's normal, theta = atan(dx/dz) (rad).
double planarAngle(const Polynomial& p, double z);
// Eqs. (5) and (8), with the derivative written correctly: omega = x'' / (1 + x'^2) * zdot,
// zdot = v cos(theta), for a one-plane curve at forward speed v (m/s). rad/s. (The printed
// eq. 5 puts zdot in the denominator.)
double planarAngularRate(const Polynomial& p, double z, double v);

// A tool-frame curve of one or two perpendicular planar polynomials, for z in [0, z_end].
struct ToolCurve {
  Polynomial x;        // x(z) in the ZX plane (turns the tool about +y)
  Polynomial y;        // y(z) in the ZY plane (turns the tool about -x)
  double z_end = 0.0;  // end of the curve along z (m), > 0
};

// Checks coefficients are finite and z_end > 0; message names the field ("curve.z_end ...").
Status validate(const ToolCurve& c, const std::string& prefix = "curve");

// Eq. (6) as it should read: L = integral_0^z_end sqrt(1 + x'^2 + y'^2) dz (m), numerically
// (adaptive Gauss-Kronrod, relative tolerance 1e-13).
double curveLength(const ToolCurve& c);
// Eq. (6) for any planar graph x(z) given its slope dx/dz: integral_a^b sqrt(1 + slope^2) dz (m),
// with the same integrator (used to check it on curves that are not polynomials, e.g. circles).
double graphLength(const std::function<double(double)>& slope, double a, double b);
// Eq. (6) as printed: integral of sqrt(1 + (x' + y')^2); equal to curveLength for one plane.
double curveLengthAsPrinted(const ToolCurve& c);
// Arc length from 0 to z (m).
double lengthTo(const ToolCurve& c, double z);
// z at arc length s in [0, curveLength(c)] (inverse of lengthTo; Newton, to 1e-12 m).
double zAtLength(const ToolCurve& c, double s);
// Eq. (7): forward speed for a motion of length L (m) lasting t (s): v = L / t (m/s).
double forwardSpeed(double length, double duration);
// dz/dt for forward speed v along the curve: v / sqrt(1 + x'^2 + y'^2) (= v cos(theta) for one plane).
double zRate(const ToolCurve& c, double z, double v);

// The state of a tool moving along a curve at forward speed v, in the start frame C.
struct CurveState {
  Eigen::Vector3d p;      // tool origin (m): (x(z), y(z), z)
  Eigen::Matrix3d R;      // tool orientation R_C_tool (its z axis is the unit tangent for one-plane curves)
  Eigen::Vector3d v;      // linear velocity (m/s), = v * tangent
  Eigen::Vector3d omega;  // angular velocity (rad/s) in C: the two planar rates added (paper, 3D)
};
// Orientation: R = Ry(atan x') * Rx(-atan y'): the exact tangent frame for one plane; for two
// planes it agrees with the paper's added angular velocities to first order. Angular velocity
// (in C): the two planar rates added, each from the planar formula with the 3D zdot:
// omega = -omega_ZY * x_C + omega_ZX * y_C.
CurveState curveState(const ToolCurve& c, double z, double v);

// Eq. (9): the scoop, y(z) = -0.025 z^3 + 0.225 z^2 - 0.6 z in cm, tool ZY plane, z forward:
// y(0) = 0, y(2 cm) = -0.5 cm, minimum at 2 cm, dy/dz(0) = -0.6. ScoopDef scales it.
struct ScoopDef {
  double depth = 0.005;   // how far the tip goes down (m): y(length) = -depth, > 0
  double length = 0.02;   // how far it goes forward (m); the utensil is horizontal there, > 0
  double speed = 0.02;    // forward speed along the curve (m/s), in (0, 0.20]
  double lift = 0.05;     // straight lift after the curve, orientation unchanged (m), >= 0
};
// Checks every field; message names it ("scoop.depth must be > 0 (got -1)"); depth/length <= 1.
Status validate(const ScoopDef& d, const std::string& prefix = "scoop");
// The scoop curve: y(z) = depth * f(z / length), f(u) = -2.4 u + 1.8 u^2 - 0.4 u^3 (eq. 9 for
// the defaults), z_end = length (where dy/dz = 0: the motion is interrupted there).
ToolCurve scoopCurve(const ScoopDef& d = {});

// Eqs. (10)-(11): regrouping along the inner edge of half a plate.
struct RegroupDef {
  double radius = 0.105;   // plate inner radius R (m), in (0, 1]
  double speed = 0.05;     // tip speed v along the edge (m/s), in (0, 0.20]
  int direction = +1;      // +1: counter-clockwise seen from above, -1: clockwise (regroupDirection() maps the user's left/right)
};
Status validate(const RegroupDef& d, const std::string& prefix = "regroup");
// t = pi R / v (s).
double regroupDuration(const RegroupDef& d);
// omega = pi / t (rad/s), the yaw rate that turns the tool by pi over the half circle.
double regroupYawRate(const RegroupDef& d);

}  // namespace feedsim::motion
