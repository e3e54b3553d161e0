// The tool-frame trajectory framework declared in feedsim/trajectory.hpp (paper Section II).
//
// Arc lengths are integrated with adaptive Gauss-Kronrod G7/K15: each interval's K15 value is
// accepted when |K15 - G7| is within the interval's share of the tolerance, otherwise it is
// halved. zAtLength inverts lengthTo by Newton's method (dL/dz = sqrt(1 + x'^2 + y'^2) >= 1)
// inside a bisection bracket, which also makes it safe far from the initial guess.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "feedsim/trajectory.hpp"

#include "feedsim/number_text.hpp"

namespace feedsim::motion {
namespace {

// --- Quadrature -------------------------------------------------------------------------------

// Kronrod nodes on [-1, 1] (positive half, descending; the odd entries are the Gauss nodes) and
// the K15 and G7 weights.
constexpr double kNode[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                             0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                             0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                             0.207784955007898467600689403773245, 0.0};
constexpr double kKronrod[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kGauss[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                              0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

constexpr double kRelTol = 1e-13;   // relative tolerance of every integral
constexpr int kMaxDepth = 40;       // halvings at most (intervals of 2^-40 of the whole)
constexpr int kMaxIntervals = 4096; // splits at most per integral (a NaN or wild integrand stops here)

struct Estimate {
  double value;  // K15
  double error;  // |K15 - G7|
};

// G7/K15 on [a, b] (b < a gives the negative integral).
template <typename F>
Estimate gk15(const F& f, double a, double b) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  const double f0 = f(mid);
  double k = kKronrod[7] * f0, g = kGauss[3] * f0;
  for (int i = 0; i < 7; ++i) {
    const double dx = half * kNode[i];
    const double pair = f(mid - dx) + f(mid + dx);
    k += kKronrod[i] * pair;
    if (i % 2 == 1) g += kGauss[i / 2] * pair;
  }
  return {k * half, std::abs((k - g) * half)};
}

template <typename F>
double adapt(const F& f, double a, double b, const Estimate& est, double tol, int depth, int& budget) {
  if (est.error <= tol || !std::isfinite(est.error) || depth >= kMaxDepth || budget <= 0) return est.value;
  --budget;
  const double m = 0.5 * (a + b);
  const Estimate left = gk15(f, a, m), right = gk15(f, m, b);
  return adapt(f, a, m, left, 0.5 * tol, depth + 1, budget) + adapt(f, m, b, right, 0.5 * tol, depth + 1, budget);
}

// Integral of f over [a, b] to kRelTol relative to its (first) estimate.
template <typename F>
double integrate(const F& f, double a, double b) {
  if (a == b) return 0.0;
  const Estimate whole = gk15(f, a, b);
  const double tol = std::max(kRelTol * std::abs(whole.value), std::numeric_limits<double>::min());
  int budget = kMaxIntervals;
  return adapt(f, a, b, whole, tol, 0, budget);
}

// dL/dz of eq. (6) as it should read.
double arcRate(const ToolCurve& c, double z) {
  const double xp = c.x.d1(z), yp = c.y.d1(z);
  return std::sqrt(1.0 + xp * xp + yp * yp);
}

// --- Validation messages ----------------------------------------------------------------------

Status checkSpeed(const std::string& prefix, double v) {
  return checkReal(prefix, "speed", v, v > 0.0 && v <= 0.20, "must be in (0, 0.20] m/s");
}

Status checkPolynomial(const std::string& prefix, const std::string& name, const Polynomial& p) {
  for (size_t i = 0; i < p.a.size(); ++i)
    if (!std::isfinite(p.a[i]))
      return fieldError(prefix, name + ".a[" + std::to_string(i) + "]", "must be finite", shortestNumber(p.a[i]));
  return {};
}

}  // namespace

// --- Eq. (2) ----------------------------------------------------------------------------------

Eigen::Vector3d toBase(const Eigen::Matrix3d& R_base_tool, const Eigen::Vector3d& v_tool) { return R_base_tool * v_tool; }

// --- Eqs. (3)-(5), (8) ------------------------------------------------------------------------

double Polynomial::value(double z) const {
  double s = 0.0;
  for (size_t i = a.size(); i-- > 0;) s = s * z + a[i];
  return s;
}

double Polynomial::d1(double z) const {
  double s = 0.0;
  for (size_t i = a.size(); i-- > 1;) s = s * z + static_cast<double>(i) * a[i];
  return s;
}

double Polynomial::d2(double z) const {
  double s = 0.0;
  for (size_t i = a.size(); i-- > 2;) s = s * z + static_cast<double>(i * (i - 1)) * a[i];
  return s;
}

Polynomial Polynomial::fromCentimetres(const std::vector<double>& a_cm) {
  Polynomial p;
  p.a.reserve(a_cm.size());
  double scale = 0.01;  // 100^(i-1) for i = 0
  for (double c : a_cm) {
    p.a.push_back(c * scale);
    scale *= 100.0;
  }
  return p;
}

double planarAngle(const Polynomial& p, double z) { return std::atan(p.d1(z)); }

double planarAngularRate(const Polynomial& p, double z, double v) {
  const double d1 = p.d1(z);
  const double zdot = v / std::sqrt(1.0 + d1 * d1);  // eq. (8): v cos(atan x')
  return p.d2(z) / (1.0 + d1 * d1) * zdot;
}

// --- Curves -----------------------------------------------------------------------------------

Status validate(const ToolCurve& c, const std::string& prefix) {
  if (Status e = checkPolynomial(prefix, "x", c.x); !e.ok()) return e;
  if (Status e = checkPolynomial(prefix, "y", c.y); !e.ok()) return e;
  return checkReal(prefix, "z_end", c.z_end, c.z_end > 0.0, "must be > 0");
}

double curveLength(const ToolCurve& c) { return lengthTo(c, c.z_end); }

double curveLengthAsPrinted(const ToolCurve& c) {
  return integrate(
      [&c](double z) {
        const double s = c.x.d1(z) + c.y.d1(z);
        return std::sqrt(1.0 + s * s);
      },
      0.0, c.z_end);
}

double lengthTo(const ToolCurve& c, double z) {
  return integrate([&c](double t) { return arcRate(c, t); }, 0.0, z);
}

double zAtLength(const ToolCurve& c, double s) {
  if (s == 0.0) return 0.0;
  // L(z) - L(0) has slope >= 1, so |z| <= |s|: the root lies between 0 and s.
  double lo = std::min(0.0, s), hi = std::max(0.0, s);
  const double L = curveLength(c);
  double z = L > 0.0 && std::isfinite(L) ? std::clamp(s * c.z_end / L, lo, hi) : s;
  for (int it = 0; it < 100; ++it) {
    const double f = lengthTo(c, z) - s;
    if (f == 0.0) return z;
    (f > 0.0 ? hi : lo) = z;
    double next = z - f / arcRate(c, z);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    // A Newton step this small leaves an error of order step^2: far below the 1e-12 m contract.
    if (std::abs(next - z) <= 1e-13 * std::max(1.0, std::abs(z))) return next;
    z = next;
  }
  return z;
}

double graphLength(const std::function<double(double)>& slope, double a, double b) {
  return integrate([&slope](double z) { const double s = slope(z); return std::sqrt(1.0 + s * s); }, a, b);
}

double forwardSpeed(double length, double duration) { return length / duration; }

double zRate(const ToolCurve& c, double z, double v) { return v / arcRate(c, z); }

CurveState curveState(const ToolCurve& c, double z, double v) {
  const double xp = c.x.d1(z), yp = c.y.d1(z);
  const double zdot = zRate(c, z, v);
  const double w_zx = c.x.d2(z) / (1.0 + xp * xp) * zdot;  // about +y
  const double w_zy = c.y.d2(z) / (1.0 + yp * yp) * zdot;  // about -x
  CurveState st;
  st.p = Eigen::Vector3d(c.x.value(z), c.y.value(z), z);
  st.R = (Eigen::AngleAxisd(std::atan(xp), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(-std::atan(yp), Eigen::Vector3d::UnitX()))
             .toRotationMatrix();
  st.v = v * Eigen::Vector3d(xp, yp, 1.0).normalized();
  st.omega = Eigen::Vector3d(-w_zy, w_zx, 0.0);
  return st;
}

// --- Eq. (9): scooping ------------------------------------------------------------------------

Status validate(const ScoopDef& d, const std::string& prefix) {
  if (Status e = checkReal(prefix, "depth", d.depth, d.depth > 0.0, "must be > 0"); !e.ok()) return e;
  if (Status e = checkReal(prefix, "length", d.length, d.length > 0.0, "must be > 0"); !e.ok()) return e;
  if (d.depth > d.length)
    return fieldError(prefix, "depth", "must be <= " + prefix + ".length = " + shortestNumber(d.length), shortestNumber(d.depth));
  if (Status e = checkSpeed(prefix, d.speed); !e.ok()) return e;
  return checkReal(prefix, "lift", d.lift, d.lift >= 0.0, "must be >= 0");
}

ToolCurve scoopCurve(const ScoopDef& d) {
  // y = depth * f(z / length), f(u) = -2.4 u + 1.8 u^2 - 0.4 u^3.
  const double L = d.length;
  ToolCurve c;
  c.y.a = {0.0, -2.4 * d.depth / L, 1.8 * d.depth / (L * L), -0.4 * d.depth / (L * L * L)};
  c.z_end = L;
  return c;
}

// --- Eqs. (10)-(11): regrouping -------------------------------------------------------------

Status validate(const RegroupDef& d, const std::string& prefix) {
  if (Status e = checkReal(prefix, "radius", d.radius, d.radius > 0.0 && d.radius <= 1.0, "must be in (0, 1] m"); !e.ok()) return e;
  if (Status e = checkSpeed(prefix, d.speed); !e.ok()) return e;
  if (d.direction != 1 && d.direction != -1)
    return fieldError(prefix, "direction", "must be +1 or -1", std::to_string(d.direction));
  return {};
}

double regroupDuration(const RegroupDef& d) { return std::numbers::pi * d.radius / d.speed; }

double regroupYawRate(const RegroupDef& d) { return std::numbers::pi / regroupDuration(d); }

}  // namespace feedsim::motion
