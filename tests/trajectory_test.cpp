// The tool-frame trajectory framework (feedsim/trajectory.hpp, paper Section II): eq. (9)'s
// conditions, angular rates against finite differences along the path, curve lengths against
// closed forms, eq. (2), eqs. (7), (10)-(11), the curve state and the validation messages.
// Measured errors are printed as "[measured] ..." lines.
#include <gtest/gtest.h>

#include "test_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "feedsim/motion.hpp"
#include "feedsim/trajectory.hpp"

namespace feedsim::motion {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Eq. (9) as printed, coefficients a0..a3 in cm.
const std::vector<double> kEq9Cm = {0.0, -0.6, 0.225, -0.025};

ToolCurve xCurve(std::vector<double> a, double z_end) {
  ToolCurve c;
  c.x.a = std::move(a);
  c.z_end = z_end;
  return c;
}

ToolCurve yCurve(std::vector<double> a, double z_end) {
  ToolCurve c;
  c.y.a = std::move(a);
  c.z_end = z_end;
  return c;
}

// Arc length of x = z^2 / 2 from 0 to z.
double parabolaLength(double z) { return 0.5 * (z * std::sqrt(1.0 + z * z) + std::asinh(z)); }

// Rotation vector (axis * angle) of R.
Eigen::Vector3d logRotation(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

// Central finite-difference angular velocity of R(z(t)) in C, z(t) = zAtLength(v t).
Eigen::Vector3d omegaFromRotations(const ToolCurve& c, double t, double v, double h) {
  const Eigen::Matrix3d Rp = curveState(c, zAtLength(c, v * (t + h)), v).R;
  const Eigen::Matrix3d Rm = curveState(c, zAtLength(c, v * (t - h)), v).R;
  return logRotation(Rp * Rm.transpose()) / (2.0 * h);
}

// --- Eq. (9) -------------------------------------------------------------------------------

TEST(Scoop, Eq9Conditions) {
  const ToolCurve c = scoopCurve();
  const Polynomial& y = c.y;
  EXPECT_DOUBLE_EQ(c.z_end, 0.02);
  EXPECT_TRUE(c.x.a.empty() || std::all_of(c.x.a.begin(), c.x.a.end(), [](double a) { return a == 0.0; }));
  EXPECT_EQ(y.value(0.0), 0.0);                // y(0) = 0
  EXPECT_NEAR(y.value(0.02), -0.005, 1e-15);   // y(2 cm) = -0.5 cm
  EXPECT_NEAR(y.d1(0.02), 0.0, 1e-12);         // minimum at 2 cm: y' = 0 ...
  EXPECT_GT(y.d2(0.02), 0.0);                  // ... and y'' > 0
  EXPECT_NEAR(y.d1(0.0), -0.6, 1e-12);         // dy/dz(0) = -0.6 < 0
  // y' < 0 on [0, 2 cm): the tip goes down monotonically.
  double prev = y.value(0.0);
  for (int k = 1; k < 2000; ++k) {
    const double z = 0.02 * k / 2000.0;
    EXPECT_LT(y.d1(z), 0.0) << "z = " << z;
    EXPECT_LT(y.value(z), prev) << "z = " << z;
    prev = y.value(z);
  }
}

TEST(Scoop, DefaultCoefficientsAreEq9InMetres) {
  const Polynomial eq9 = Polynomial::fromCentimetres(kEq9Cm);
  const ToolCurve c = scoopCurve();
  ASSERT_EQ(c.y.a.size(), eq9.a.size());
  for (size_t i = 0; i < eq9.a.size(); ++i)
    EXPECT_NEAR(c.y.a[i], eq9.a[i], 1e-12 * std::max(1.0, std::abs(eq9.a[i]))) << "a[" << i << "]";
  EXPECT_NEAR(eq9.a[1], -0.6, 1e-15);
  EXPECT_NEAR(eq9.a[2], 22.5, 1e-12);    // 0.225 / cm
  EXPECT_NEAR(eq9.a[3], -250.0, 1e-10);  // -0.025 / cm^2
}

TEST(Scoop, ScaledDefinitionKeepsTheShape) {
  ScoopDef d;
  d.depth = 0.008;
  d.length = 0.03;
  const ToolCurve c = scoopCurve(d);
  EXPECT_DOUBLE_EQ(c.z_end, 0.03);
  EXPECT_NEAR(c.y.value(0.03), -0.008, 1e-15);
  EXPECT_NEAR(c.y.d1(0.03), 0.0, 1e-12);
  EXPECT_GT(c.y.d2(0.03), 0.0);
  EXPECT_NEAR(c.y.d1(0.0), -2.4 * 0.008 / 0.03, 1e-12);
}

TEST(Polynomial, FromCentimetresMapsMetresToMetres) {
  const Polynomial p = Polynomial::fromCentimetres(kEq9Cm);
  EXPECT_NEAR(p.value(0.02), -0.005, 1e-15);  // y(0.02 m) = -0.005 m
  // Against the printed polynomial evaluated in cm, over the range.
  for (int k = 0; k <= 20; ++k) {
    const double z_cm = 0.1 * k;
    const double y_cm = -0.025 * z_cm * z_cm * z_cm + 0.225 * z_cm * z_cm - 0.6 * z_cm;
    EXPECT_NEAR(p.value(z_cm / 100.0), y_cm / 100.0, 1e-15) << z_cm << " cm";
    const double dy = -0.075 * z_cm * z_cm + 0.45 * z_cm - 0.6;  // slope: dimensionless
    EXPECT_NEAR(p.d1(z_cm / 100.0), dy, 1e-13) << z_cm << " cm";
    const double d2_cm = -0.15 * z_cm + 0.45;  // 1/cm
    EXPECT_NEAR(p.d2(z_cm / 100.0), d2_cm * 100.0, 1e-10) << z_cm << " cm";
  }
  // A constant term is a length too.
  EXPECT_NEAR(Polynomial::fromCentimetres({2.0}).value(5.0), 0.02, 1e-17);
  EXPECT_EQ(Polynomial{}.value(3.0), 0.0);  // empty = zero polynomial
  EXPECT_EQ(Polynomial{}.d1(3.0), 0.0);
  EXPECT_EQ(Polynomial{}.d2(3.0), 0.0);
}

// --- Eqs. (4), (5), (8): angle and rate along the path --------------------------------------

// d theta / dt by central differences of theta(z(t)), z(t) = zAtLength(v t); max |error| over t.
double planarRateError(const ToolCurve& c, const Polynomial& p, double v, double h) {
  const double T = curveLength(c) / v;
  double worst = 0.0;
  for (int k = 1; k < 40; ++k) {
    const double t = T * k / 40.0;
    const double fd = (planarAngle(p, zAtLength(c, v * (t + h))) - planarAngle(p, zAtLength(c, v * (t - h)))) / (2 * h);
    const double omega = planarAngularRate(p, zAtLength(c, v * t), v);
    worst = std::max(worst, std::abs(omega - fd));
  }
  return worst;
}

TEST(PlanarRate, MatchesTheFiniteDifferenceOfTheAngleAlongTheScoop) {
  const ToolCurve c = scoopCurve();
  const double err = planarRateError(c, c.y, 0.02, 1e-4);
  std::printf("[measured] scoop: |omega - d theta/dt (FD)| max %.3g rad/s\n", err);
  EXPECT_LT(err, 1e-6);
  EXPECT_NEAR(planarAngle(c.y, 0.0), -std::atan(0.6), 1e-15);
  EXPECT_NEAR(planarAngle(c.y, 0.02), 0.0, 1e-12);  // horizontal at the end
}

TEST(PlanarRate, MatchesTheFiniteDifferenceForACurveInZX) {
  const ToolCurve c = xCurve({0.0, 0.3, 20.0, -400.0}, 0.05);
  const double err = planarRateError(c, c.x, 0.05, 1e-4);
  std::printf("[measured] ZX cubic: |omega - d theta/dt (FD)| max %.3g rad/s\n", err);
  EXPECT_LT(err, 1e-6);
}

TEST(PlanarRate, PrintedEq5WithZdotInTheDenominatorIsNotTheRate) {
  const ToolCurve c = scoopCurve();
  const double v = 0.02, z = 0.01;
  const double d1 = c.y.d1(z), zdot = v / std::sqrt(1 + d1 * d1);
  const double printed = c.y.d2(z) / ((1 + d1 * d1) * zdot);
  EXPECT_GT(std::abs(printed - planarAngularRate(c.y, z, v)), 1.0);  // rad/s: not even the units agree
  EXPECT_NEAR(planarAngularRate(c.y, z, v), c.y.d2(z) / (1 + d1 * d1) * zdot, 1e-15);
}

TEST(PlanarRate, ZRateIsVCosTheta) {
  const ToolCurve c = scoopCurve();
  for (double z : {0.0, 0.005, 0.013, 0.02})
    EXPECT_NEAR(zRate(c, z, 0.02), 0.02 * std::cos(planarAngle(c.y, z)), 1e-17) << z;
}

// --- Eq. (6): curve length ------------------------------------------------------------------

TEST(CurveLength, StraightLineInOnePlane) {
  const double a1 = 0.75, z_end = 0.04;
  const double exact = z_end * std::sqrt(1 + a1 * a1);  // 0.05 m
  for (const ToolCurve& c : {xCurve({0.0, a1}, z_end), yCurve({0.01, a1}, z_end)}) {
    const double err = std::abs(curveLength(c) - exact);
    std::printf("[measured] line x = %.2f z: length error %.3g m\n", a1, err);
    EXPECT_LT(err, 1e-9);
    EXPECT_NEAR(curveLengthAsPrinted(c), exact, 1e-9);
  }
}

TEST(CurveLength, LineInBothPlanesDiffersFromThePrintedFormula) {
  const double a = 0.3, b = 0.4, z_end = 0.1;
  ToolCurve c;
  c.x.a = {0.0, a};
  c.y.a = {0.0, b};
  c.z_end = z_end;
  const double exact = z_end * std::sqrt(1 + a * a + b * b);
  const double printed = z_end * std::sqrt(1 + (a + b) * (a + b));
  std::printf("[measured] line in both planes: length error %.3g m, printed eq. 6 error %.3g m\n",
              std::abs(curveLength(c) - exact), std::abs(curveLengthAsPrinted(c) - printed));
  EXPECT_NEAR(curveLength(c), exact, 1e-9);
  EXPECT_NEAR(curveLengthAsPrinted(c), printed, 1e-9);
  EXPECT_GT(std::abs(printed - exact), 1e-3);  // 0.1221 vs 0.1118 m: eq. (6) as printed is wrong in 3D
}

TEST(CurveLength, ParabolaHasTheClosedFormLength) {
  // x = z^2 / 2: L(z) = [z sqrt(1 + z^2) + asinh z] / 2.
  double worst = 0.0;
  for (double z_end : {0.02, 0.5, 1.0, 3.0}) {
    const ToolCurve c = xCurve({0.0, 0.0, 0.5}, z_end);
    worst = std::max(worst, std::abs(curveLength(c) - parabolaLength(z_end)));
    EXPECT_NEAR(curveLength(c), parabolaLength(z_end), 1e-9) << z_end;
    EXPECT_NEAR(curveLengthAsPrinted(c), parabolaLength(z_end), 1e-9) << z_end;
    EXPECT_NEAR(lengthTo(c, 0.3 * z_end), parabolaLength(0.3 * z_end), 1e-9) << z_end;
    const ToolCurve cy = yCurve({0.0, 0.0, 0.5}, z_end);  // the same curve in ZY
    EXPECT_NEAR(curveLength(cy), parabolaLength(z_end), 1e-9) << z_end;
  }
  std::printf("[measured] parabola x = z^2/2: length error max %.3g m\n", worst);
}

TEST(CurveLength, OnePlaneCurvesAgreeWithThePrintedFormula) {
  for (const ToolCurve& c : {scoopCurve(), xCurve({0.0, 0.3, 20.0, -400.0}, 0.05)}) {
    EXPECT_NEAR(curveLength(c), curveLengthAsPrinted(c), 1e-14);
    EXPECT_GT(curveLength(c), c.z_end);
    EXPECT_NEAR(lengthTo(c, c.z_end), curveLength(c), 1e-16);
  }
  EXPECT_EQ(lengthTo(scoopCurve(), 0.0), 0.0);
}

TEST(CurveLength, ZAtLengthInvertsLengthTo) {
  const ToolCurve c = scoopCurve();
  const double L = curveLength(c);
  double worst = 0.0, worst_parabola = 0.0;
  for (int k = 0; k <= 50; ++k) {
    const double z = zAtLength(c, L * k / 50.0);
    worst = std::max(worst, std::abs(lengthTo(c, z) - L * k / 50.0));
  }
  EXPECT_NEAR(zAtLength(c, L), c.z_end, 1e-12);
  const ToolCurve p = xCurve({0.0, 0.0, 0.5}, 2.0);
  for (int k = 1; k <= 20; ++k) {
    const double z = 0.1 * k;
    worst_parabola = std::max(worst_parabola, std::abs(zAtLength(p, parabolaLength(z)) - z));
  }
  std::printf("[measured] zAtLength: |L(z(s)) - s| max %.3g m (scoop); |z(s) - z| max %.3g m (parabola)\n", worst,
              worst_parabola);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_parabola, 1e-12);
}

// --- Eqs. (2), (7), (10), (11) --------------------------------------------------------------

TEST(ToBase, RotatesToolVectorsIntoTheBase) {
  const Eigen::Matrix3d Rz90 = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(toBase(Rz90, Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_TRUE(toBase(Rz90, Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  // The tool's forward axis is the third column of R_base_tool.
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_TRUE(toBase(R, Eigen::Vector3d::UnitZ()).isApprox(R.col(2), 1e-15));
  const Eigen::Vector3d v(0.01, -0.02, 0.03);
  EXPECT_NEAR(toBase(R, v).norm(), v.norm(), 1e-17);
  EXPECT_TRUE(toBase(R.transpose(), toBase(R, v)).isApprox(v, 1e-14));
}

TEST(ForwardSpeed, IsLengthOverDuration) {
  EXPECT_DOUBLE_EQ(forwardSpeed(0.05, 2.5), 0.02);
  const ToolCurve c = scoopCurve();
  EXPECT_NEAR(forwardSpeed(curveLength(c), 1.0) * 1.0, curveLength(c), 1e-17);
}

TEST(Regroup, DurationAndYawRate) {
  RegroupDef d;
  d.radius = 0.10;
  d.speed = 0.05;
  EXPECT_NEAR(regroupDuration(d), 2 * kPi, 1e-12);  // 6.2832 s
  EXPECT_NEAR(regroupYawRate(d), 0.5, 1e-12);       // rad/s = v / R
  const RegroupDef def;
  EXPECT_NEAR(regroupYawRate(def), def.speed / def.radius, 1e-12);
  EXPECT_NEAR(regroupYawRate(def) * regroupDuration(def), kPi, 1e-12);  // turns by pi
}

// --- Curve state ------------------------------------------------------------------------------

void expectRotation(const Eigen::Matrix3d& R) {
  EXPECT_TRUE((R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-14));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
}

TEST(CurveState, OnePlaneFrameFollowsTheTangent) {
  const double v = 0.02;
  for (const ToolCurve& c : {scoopCurve(), xCurve({0.0, 0.3, 20.0, -400.0}, 0.05)}) {
    for (int k = 0; k <= 20; ++k) {
      const double z = c.z_end * k / 20.0;
      const CurveState st = curveState(c, z, v);
      const Eigen::Vector3d tangent = Eigen::Vector3d(c.x.d1(z), c.y.d1(z), 1.0).normalized();
      expectRotation(st.R);
      EXPECT_TRUE(st.R.col(2).isApprox(tangent, 1e-14)) << z;
      EXPECT_TRUE(st.p.isApprox(Eigen::Vector3d(c.x.value(z), c.y.value(z), z), 1e-15)) << z;
      EXPECT_TRUE(st.v.isApprox(v * tangent, 1e-14)) << z;
      EXPECT_NEAR(st.v.norm(), v, 1e-17);
    }
  }
  // The scoop starts pitched nose-down (tool z has y < 0 in C) and ends level.
  const ToolCurve s = scoopCurve();
  EXPECT_NEAR(curveState(s, 0.0, v).R.col(2).y(), -0.6 / std::sqrt(1.36), 1e-15);
  EXPECT_TRUE(curveState(s, s.z_end, v).R.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(CurveState, OnePlaneOmegaIsTheAngularVelocityOfR) {
  const double v = 0.02, h = 1e-4;
  double worst = 0.0;
  for (const ToolCurve& c : {scoopCurve(), xCurve({0.0, 0.3, 20.0, -400.0}, 0.05)}) {
    const double T = curveLength(c) / v;
    for (int k = 1; k < 40; ++k) {
      const double t = T * k / 40.0;
      const Eigen::Vector3d fd = omegaFromRotations(c, t, v, h);
      const Eigen::Vector3d omega = curveState(c, zAtLength(c, v * t), v).omega;
      worst = std::max(worst, (omega - fd).norm());
      EXPECT_LT((omega - fd).norm(), 1e-6) << "t = " << t << " omega " << omega.transpose() << " fd " << fd.transpose();
    }
  }
  std::printf("[measured] one-plane curves: |omega - omega_FD(R)| max %.3g rad/s\n", worst);
  // The scoop turns the tool about -x (nose up) at the paper's planar rate.
  const ToolCurve s = scoopCurve();
  const CurveState st = curveState(s, 0.01, v);
  EXPECT_NEAR(st.omega.x(), -planarAngularRate(s.y, 0.01, v), 1e-15);
  EXPECT_LT(st.omega.x(), 0.0);
  EXPECT_EQ(st.omega.y(), 0.0);
  EXPECT_EQ(st.omega.z(), 0.0);
}

TEST(CurveState, ThreeDimensionalOmegaIsTheSumOfThePlanarRates) {
  ToolCurve c = scoopCurve();
  c.x.a = {0.0, 0.5, 10.0};  // also turning in ZX
  const double v = 0.03, h = 1e-4;
  double worst_exact = 0.0, worst_paper = 0.0;
  const double T = curveLength(c) / v;
  for (int k = 1; k < 40; ++k) {
    const double t = T * k / 40.0, z = zAtLength(c, v * t);
    const CurveState st = curveState(c, z, v);
    const double zdot = zRate(c, z, v);
    const double xp = c.x.d1(z), yp = c.y.d1(z);
    EXPECT_NEAR(zdot, v / std::sqrt(1 + xp * xp + yp * yp), 1e-17);
    const double w_zx = c.x.d2(z) / (1 + xp * xp) * zdot, w_zy = c.y.d2(z) / (1 + yp * yp) * zdot;
    EXPECT_TRUE(st.omega.isApprox(Eigen::Vector3d(-w_zy, w_zx, 0.0), 1e-14)) << z;
    EXPECT_TRUE(st.v.isApprox(v * Eigen::Vector3d(xp, yp, 1.0).normalized(), 1e-14)) << z;
    expectRotation(st.R);
    // R = Ry(theta) Rx(-phi) turns at theta' y + Ry(theta) (-phi' x); the paper's sum drops the
    // Ry(theta) on the second term, a difference of |phi'| 2 |sin(theta / 2)| (second order).
    const double theta = std::atan(xp);
    const Eigen::Vector3d exact =
        Eigen::Vector3d(0, w_zx, 0) + Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) * Eigen::Vector3d(-w_zy, 0, 0);
    const Eigen::Vector3d fd = omegaFromRotations(c, t, v, h);
    worst_exact = std::max(worst_exact, (fd - exact).norm());
    worst_paper = std::max(worst_paper, (fd - st.omega).norm());
    EXPECT_LT((fd - exact).norm(), 1e-6) << z;
    EXPECT_LE((fd - st.omega).norm(), std::abs(w_zy) * 2 * std::abs(std::sin(theta / 2)) + 1e-6) << z;
  }
  std::printf("[measured] 3D curve: |omega_FD(R) - exact rate of R| max %.3g rad/s; |omega_FD(R) - paper's sum| max "
              "%.3g rad/s\n",
              worst_exact, worst_paper);
}

// --- Validation -------------------------------------------------------------------------------

std::string message(const Status& s) { return !s.ok() ? s.error().message : "(ok)"; }

TEST(Validate, DefaultsAreValid) {
  EXPECT_TRUE(feedsim::test::ok(validate(ScoopDef{})));
  EXPECT_TRUE(feedsim::test::ok(validate(RegroupDef{})));
  EXPECT_TRUE(feedsim::test::ok(validate(scoopCurve())));
}

TEST(Validate, ScoopMessagesNameTheField) {
  const double nan = std::nan("");
  struct Case {
    ScoopDef d;
    const char* expected;
  };
  auto with = [](auto set) {
    ScoopDef d;
    set(d);
    return d;
  };
  const Case cases[] = {
      {with([](ScoopDef& d) { d.depth = -0.001; }), "scoop.depth must be > 0 (got -0.001)"},
      {with([](ScoopDef& d) { d.depth = 0.0; }), "scoop.depth must be > 0 (got 0)"},
      {with([&](ScoopDef& d) { d.depth = nan; }), "scoop.depth must be finite (got nan)"},
      {with([](ScoopDef& d) { d.length = 0.0; }), "scoop.length must be > 0 (got 0)"},
      {with([](ScoopDef& d) { d.length = kInf; }), "scoop.length must be finite (got inf)"},
      {with([](ScoopDef& d) { d.depth = 0.03; }), "scoop.depth must be <= scoop.length = 0.02 (got 0.03)"},
      {with([](ScoopDef& d) { d.speed = 0.0; }), "scoop.speed must be in (0, 0.20] m/s (got 0)"},
      {with([](ScoopDef& d) { d.speed = 0.25; }), "scoop.speed must be in (0, 0.20] m/s (got 0.25)"},
      {with([](ScoopDef& d) { d.lift = -0.01; }), "scoop.lift must be >= 0 (got -0.01)"},
      {with([&](ScoopDef& d) { d.lift = nan; }), "scoop.lift must be finite (got nan)"},
  };
  for (const Case& c : cases) EXPECT_EQ(message(validate(c.d)), c.expected);
  ScoopDef edge;
  edge.depth = edge.length;  // depth / length = 1 is allowed
  edge.speed = 0.20;
  edge.lift = 0.0;
  EXPECT_TRUE(feedsim::test::ok(validate(edge))) << message(validate(edge));
  EXPECT_EQ(message(validate(with([](ScoopDef& d) { d.depth = -1; }), "scene.scoop")),
            "scene.scoop.depth must be > 0 (got -1)");
}

TEST(Validate, RegroupMessagesNameTheField) {
  RegroupDef d;
  d.radius = 0.0;
  EXPECT_EQ(message(validate(d)), "regroup.radius must be in (0, 1] m (got 0)");
  d.radius = 1e308;  // was a "-nan mm" error from the planner
  EXPECT_EQ(message(validate(d)), "regroup.radius must be in (0, 1] m (got 1e+308)");
  d = {};
  d.speed = 0.3;
  EXPECT_EQ(message(validate(d)), "regroup.speed must be in (0, 0.20] m/s (got 0.3)");
  d = {};
  d.speed = -0.05;
  EXPECT_EQ(message(validate(d)), "regroup.speed must be in (0, 0.20] m/s (got -0.05)");
  d = {};
  d.direction = 0;
  EXPECT_EQ(message(validate(d)), "regroup.direction must be +1 or -1 (got 0)");
  d.direction = -1;
  EXPECT_TRUE(feedsim::test::ok(validate(d)));
}

TEST(Validate, CurveMessagesNameTheField) {
  ToolCurve c = scoopCurve();
  c.z_end = 0.0;
  EXPECT_EQ(message(validate(c)), "curve.z_end must be > 0 (got 0)");
  c.z_end = -1.0;
  EXPECT_EQ(message(validate(c, "scoop.curve")), "scoop.curve.z_end must be > 0 (got -1)");
  c.z_end = kInf;
  EXPECT_EQ(message(validate(c)), "curve.z_end must be finite (got inf)");
  c = scoopCurve();
  c.y.a[2] = std::nan("");
  EXPECT_EQ(message(validate(c)), "curve.y.a[2] must be finite (got nan)");
  c = scoopCurve();
  c.x.a = {0.0, kInf};
  EXPECT_EQ(message(validate(c)), "curve.x.a[1] must be finite (got inf)");
}

// Eq. (6)'s integrator on a circle arc, a curve no polynomial is: x(z) = R - sqrt(R^2 - z^2) has
// slope z / sqrt(R^2 - z^2), and its length from 0 to z is R asin(z / R).
TEST(Trajectory, ArcLengthOfACircleArc) {
  for (double R : {0.01, 0.105, 2.0}) {
    const double zend = R * std::sin(1.2);  // 1.2 rad of arc, away from the vertical tangent
    const double L = graphLength([R](double z) { return z / std::sqrt(R * R - z * z); }, 0.0, zend);
    EXPECT_NEAR(L, 1.2 * R, 1e-9 * std::max(1.0, R)) << "R = " << R;
  }
  // The regroup's half circle (eq. 10): its path is pi R long.
  const auto arc = arcPath(Eigen::Vector3d::Zero(), 0.07, 0.0, +1);
  EXPECT_NEAR(arc->length(), M_PI * 0.07, 1e-15);
  double polyline = 0.0;  // chords of 10^4 samples: short by pi R dphi^2 / 24, below 1e-9 m
  for (int k = 0; k < 10000; ++k)
    polyline += (arc->at(arc->length() * (k + 1) / 1e4).T.translation() - arc->at(arc->length() * k / 1e4).T.translation()).norm();
  EXPECT_NEAR(polyline, M_PI * 0.07, 1e-9);
}

}  // namespace
}  // namespace feedsim::motion
