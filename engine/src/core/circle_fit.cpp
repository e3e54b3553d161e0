// Least-squares circle through plate edge points: best-fit plane (SVD), Kasa algebraic fit in
// that plane, then Gauss-Newton on the geometric distance.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "feedsim/circle_fit.hpp"

namespace feedsim {

namespace {

const char* kCollinear = "the edge points are nearly collinear: record points further apart around the plate";

std::string millimetres(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g mm", metres * 1000.0);
  return buf;
}

// Sum of squared geometric residuals |q_i - a| - r.
double cost(const Eigen::MatrixX2d& q, const Eigen::Vector2d& a, double r) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    const double e = (q.row(i).transpose() - a).norm() - r;
    s += e * e;
  }
  return s;
}

// Kasa: x^2 + y^2 + D x + E y + F = 0 in the least-squares sense -> centre (-D/2, -E/2).
bool kasa(const Eigen::MatrixX2d& q, Eigen::Vector2d& a, double& r) {
  const Eigen::Index n = q.rows();
  Eigen::MatrixX3d M(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    M(i, 0) = q(i, 0);
    M(i, 1) = q(i, 1);
    M(i, 2) = 1.0;
    b(i) = -(q(i, 0) * q(i, 0) + q(i, 1) * q(i, 1));
  }
  const Eigen::Vector3d def = M.colPivHouseholderQr().solve(b);
  a = Eigen::Vector2d(-0.5 * def(0), -0.5 * def(1));
  const double r2 = a.squaredNorm() - def(2);
  if (!(r2 > 0.0) || !std::isfinite(r2)) return false;
  r = std::sqrt(r2);
  return true;
}

// Gauss-Newton on the geometric distance, with step halving so the cost never increases.
void refine(const Eigen::MatrixX2d& q, Eigen::Vector2d& a, double& r) {
  const Eigen::Index n = q.rows();
  double c = cost(q, a, r);
  for (int iter = 0; iter < 50; ++iter) {
    Eigen::MatrixX3d J(n, 3);
    Eigen::VectorXd e(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector2d d = q.row(i).transpose() - a;
      const double dist = d.norm();
      const Eigen::Vector2d dir = dist > 0.0 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d::Zero();
      J(i, 0) = -dir.x();
      J(i, 1) = -dir.y();
      J(i, 2) = -1.0;
      e(i) = dist - r;
    }
    Eigen::Vector3d step = J.colPivHouseholderQr().solve(-e);
    if (!step.allFinite()) return;
    bool improved = false;
    for (int halving = 0; halving < 20 && !improved; ++halving, step *= 0.5) {
      const Eigen::Vector2d a1 = a + step.head<2>();
      const double r1 = r + step(2);
      const double c1 = cost(q, a1, r1);
      if (r1 > 0.0 && c1 < c) a = a1, r = r1, c = c1, improved = true;
    }
    if (!improved || step.norm() <= 1e-15 * (1.0 + r)) return;
  }
}

}  // namespace

Result<CircleFit> fitCircle(const std::vector<Eigen::Vector3d>& points, double min_spread) {
  if (!(min_spread >= 0.0) || !std::isfinite(min_spread))
    return Error{"min_spread must be a finite distance >= 0 (got " + std::to_string(min_spread) + ")"};
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  if (n < 3) return Error{"3 edge points are needed to fit the plate (got " + std::to_string(n) + ")"};
  for (Eigen::Index i = 0; i < n; ++i)
    if (!points[static_cast<std::size_t>(i)].allFinite())
      return Error{"edge point " + std::to_string(i + 1) + " is not a finite position"};

  double spread = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) spread = std::max(spread, (points[i] - points[j]).norm());
  if (spread < min_spread)
    return Error{"the edge points span only " + millimetres(spread) + " (at least " + millimetres(min_spread) +
                 " needed): record points further apart around the plate"};
  if (!(spread > 0.0)) return Error{kCollinear};

  // Best-fit plane: centred points scaled by the spread (well-conditioned), then SVD.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(n);
  Eigen::MatrixX3d A(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) A.row(i) = (points[static_cast<std::size_t>(i)] - centroid).transpose() / spread;
  const Eigen::JacobiSVD<Eigen::MatrixX3d> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s(1) > kCircleFitMinAspect * s(0))) return Error{kCollinear};
  const Eigen::Vector3d u = svd.matrixV().col(0).normalized();
  Eigen::Vector3d normal = u.cross(svd.matrixV().col(1)).normalized();
  if (normal.z() < 0.0 || (normal.z() == 0.0 && (normal.y() < 0.0 || (normal.y() == 0.0 && normal.x() < 0.0))))
    normal = -normal;
  const Eigen::Vector3d v = normal.cross(u);

  Eigen::MatrixX2d q(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) q.row(i) << A.row(i).dot(u), A.row(i).dot(v);
  Eigen::Vector2d a;
  double r = 0.0;
  if (!kasa(q, a, r)) return Error{kCollinear};
  refine(q, a, r);

  CircleFit fit;
  fit.centre = centroid + spread * (a.x() * u + a.y() * v);
  fit.radius = spread * r;
  fit.normal = normal;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = A.row(i).dot(normal);
    const double e = (q.row(i).transpose() - a).norm() - r;
    sum += h * h + e * e;
  }
  fit.rms_error = spread * std::sqrt(sum / static_cast<double>(n));
  if (!fit.centre.allFinite() || !std::isfinite(fit.radius)) return Error{kCollinear};
  return fit;
}

}  // namespace feedsim
