// Plate calibration by circle fitting (paper Section III.A.3): the user records three or more
// points on the inner plate edge; a least-squares circle through them gives the plate centre and
// inner radius. Points are in the world frame (m); the circle lies in the best-fit plane of the
// points (usually horizontal). Algebraic (Kasa) fit, refined by Gauss-Newton on the geometric
// distance. Deterministic: the same points give the same bits.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "feedsim/error.hpp"

namespace feedsim {

// A fitted circle in 3D.
struct CircleFit {
  Eigen::Vector3d centre;  // circle centre in the world (m), in the points' best-fit plane
  double radius;           // circle radius (m), > 0
  Eigen::Vector3d normal;  // unit normal of the best-fit plane (world), oriented with z >= 0
  double rms_error;        // RMS 3D distance from the points to the fitted circle (m)
};

// Refusal threshold for nearly collinear points: the smallest in-plane singular value of the
// centred points over the largest. 0.05 is three points spread over about 20 degrees of arc.
inline constexpr double kCircleFitMinAspect = 0.05;

// Fits a circle to >= 3 edge points (world, m). Refuses, with a message saying what to do:
// fewer than 3 points, non-finite points, points spanning less than `min_spread` (m, largest
// distance between two points), nearly collinear points (see kCircleFitMinAspect).
Result<CircleFit> fitCircle(const std::vector<Eigen::Vector3d>& points, double min_spread = 0.01);

}  // namespace feedsim
