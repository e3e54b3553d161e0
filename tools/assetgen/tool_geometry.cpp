// The default tool declared in tool_geometry.hpp: holder, spoon (bowl of thin boxes that leaves a
// real cavity) and pusher, with mass properties computed from the collision boxes.
#include "tool_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace feedsim::assetgen {
namespace {

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// Axis-aligned box piece centred at (x, y, z) of the link frame.
BoxPiece alignedBox(const Eigen::Vector3d& half, double x, double y, double z) {
  return {half, translation(x, y, z)};
}

// Mass, centre of mass and inertia of uniform-density boxes of total `mass` (kg): each box gets
// mass in proportion to its volume; inertias are summed about the common com (parallel axes).
void setMassFromBoxes(PartGeometry& part, double mass) {
  double total_volume = 0.0;
  for (const auto& b : part.collision) total_volume += 8.0 * b.half.prod();
  part.mass = mass;
  part.com = Eigen::Vector3d::Zero();
  part.inertia = Eigen::Matrix3d::Zero();
  if (total_volume <= 0.0) return;
  for (const auto& b : part.collision) part.com += mass * (8.0 * b.half.prod() / total_volume) * b.pose.translation();
  part.com /= mass;
  for (const auto& b : part.collision) {
    const double m = mass * 8.0 * b.half.prod() / total_volume;
    const Eigen::Vector3d h2 = b.half.cwiseProduct(b.half);
    const Eigen::Matrix3d local =
        Eigen::Vector3d(h2.y() + h2.z(), h2.x() + h2.z(), h2.x() + h2.y()).asDiagonal() * (m / 3.0);
    const Eigen::Matrix3d R = b.pose.linear();
    const Eigen::Vector3d d = b.pose.translation() - part.com;
    part.inertia += R * local * R.transpose() + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  part.inertia = 0.5 * (part.inertia + part.inertia.transpose());
}

// The bowl's inner polygon corner i on the rim (top = true) or on the cavity floor, spoon frame.
// Corners sit on ellipses at angles pi/2 + pi/N + 2 pi i / N, so a flat edge faces +z (the front).
Eigen::Vector3d bowlCorner(const ToolDims& d, int i, bool top) {
  const int n = d.bowl_slabs;
  const double phi = 0.5 * std::numbers::pi + std::numbers::pi / n + 2.0 * std::numbers::pi * i / n;
  const double s = top ? 1.0 : 1.0 / d.bowl_flare;
  const double y = top ? d.bowl_rim_y : d.bowl_rim_y - d.bowl_depth;
  return {s * d.bowl_half_width * std::cos(phi), y, d.bowl_centre_z + s * d.bowl_half_length * std::sin(phi)};
}

// Side-wall slab i: a thin box whose inner face contains the planar trapezoid between corners i
// and i+1 (floor edge and rim edge) and which extends `bowl_wall` outwards from it.
BoxPiece wallSlab(const ToolDims& d, int i) {
  const Eigen::Vector3d p0 = bowlCorner(d, i, false), p1 = bowlCorner(d, i + 1, false);
  const Eigen::Vector3d q0 = bowlCorner(d, i, true), q1 = bowlCorner(d, i + 1, true);
  Eigen::Vector3d u = (p1 - p0).normalized();
  const Eigen::Vector3d w = q0 - p0;
  const Eigen::Vector3d v = (w - w.dot(u) * u).normalized();  // up the wall, in its plane
  Eigen::Vector3d n = u.cross(v);
  const Eigen::Vector3d radial(0.5 * (p0 + p1).x(), 0.0, 0.5 * (p0 + p1).z() - d.bowl_centre_z);
  if (n.dot(radial) < 0.0) {  // make n point out of the bowl, keeping (u, v, n) right-handed
    u = -u;
    n = -n;
  }
  double lo = 0.0, hi = 0.0;  // extent along u covering both the floor edge and the rim edge
  for (const Eigen::Vector3d& c : {p0, p1, q0, q1}) {
    lo = std::min(lo, (c - p0).dot(u));
    hi = std::max(hi, (c - p0).dot(u));
  }
  constexpr double kOverlap = 2e-4;  // slabs overlap a little along u so their seams are closed
  lo -= kOverlap;
  hi += kOverlap;
  const double height = w.dot(v);
  BoxPiece b;
  b.half = Eigen::Vector3d(0.5 * (hi - lo), 0.5 * height, 0.5 * d.bowl_wall);
  b.pose = Eigen::Isometry3d::Identity();
  b.pose.linear().col(0) = u;
  b.pose.linear().col(1) = v;
  b.pose.linear().col(2) = n;
  b.pose.translation() = p0 + 0.5 * (lo + hi) * u + 0.5 * height * v + 0.5 * d.bowl_wall * n;
  return b;
}

// Half extents {x, z} of the bottom plate about the bowl centre: the cavity floor polygon grown by
// the wall thickness, and far enough to cover the slabs' lower corners (which stick out along the
// floor edges), so that the plate's front edge is the bowl's foremost low point.
Eigen::Vector2d bottomPlateHalf(const ToolDims& d, const std::vector<BoxPiece>& slabs) {
  Eigen::Vector2d h = Eigen::Vector2d::Zero();
  for (int i = 0; i < d.bowl_slabs; ++i) {
    const Eigen::Vector3d c = bowlCorner(d, i, false);
    h = h.cwiseMax(Eigen::Vector2d(std::abs(c.x()) + d.bowl_wall, std::abs(c.z() - d.bowl_centre_z) + d.bowl_wall));
  }
  const double floor = d.bowl_rim_y - d.bowl_depth;
  for (const BoxPiece& b : slabs) {
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d c = b.pose * Eigen::Vector3d((i & 1) ? b.half.x() : -b.half.x(),
                                                         (i & 2) ? b.half.y() : -b.half.y(),
                                                         (i & 4) ? b.half.z() : -b.half.z());
      if (c.y() < floor) h = h.cwiseMax(Eigen::Vector2d(std::abs(c.x()), std::abs(c.z() - d.bowl_centre_z)));
    }
  }
  return h;
}

// Visual bowl: a thin-walled solid (flat cavity floor, straight flared walls, flat rim) matching
// the boxes: inner surface through the polygon corners; the flat underside is the ellipse
// inscribed in the bottom plate (half extents `under_half` {x, z}), so it ends at the spoon tip.
geom::TriMesh bowlVisual(const ToolDims& d, const Eigen::Vector2d& under_half) {
  const double ax = d.bowl_half_width, az = d.bowl_half_length, s = d.bowl_flare;
  const double bx = ax / s, bz = az / s, t = d.bowl_wall;
  const double rim = d.bowl_rim_y, floor = rim - d.bowl_depth, under = floor - d.bowl_bottom;
  std::vector<geom::LatheRing> p;
  p.push_back({0.0, 0.0, under});
  for (int k = 1; k <= 3; ++k) p.push_back({under_half.x() * k / 3.0, under_half.y() * k / 3.0, under});
  p.push_back({ax + t, az + t, rim});
  p.push_back({ax, az, rim});
  for (int k = 3; k >= 1; --k) p.push_back({bx * k / 3.0, bz * k / 3.0, floor});
  p.push_back({0.0, 0.0, floor});
  // Local frame: z' = spoon +y (the opening), x' = spoon x, y' = spoon -z (right-handed).
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  T.translation() = Eigen::Vector3d(0.0, 0.0, d.bowl_centre_z);
  return geom::transformed(geom::lathe(p, 48), T);
}

PartGeometry makeHolder(const ToolDims& d) {
  PartGeometry part;
  part.visual = geom::cylinder({0, 0, d.handle_z0}, {0, 0, d.handle_z1}, d.handle_radius, 32);
  const Eigen::Vector3d adapter_half(d.adapter_half_xy, d.adapter_half_xy, 0.5 * (d.adapter_z1 - d.handle_z1));
  const double adapter_z = 0.5 * (d.handle_z1 + d.adapter_z1);
  geom::append(part.visual, geom::box(adapter_half, translation(0, 0, adapter_z)));
  part.visual.name = "holder";
  // The round handle collides as the square of equal cross-section area (half side r sqrt(pi)/2).
  const double hs = 0.5 * d.handle_radius * std::sqrt(std::numbers::pi);
  part.collision.push_back(
      alignedBox({hs, hs, 0.5 * (d.handle_z1 - d.handle_z0)}, 0, 0, 0.5 * (d.handle_z0 + d.handle_z1)));
  part.collision.push_back(alignedBox(adapter_half, 0, 0, adapter_z));
  setMassFromBoxes(part, d.holder_mass);
  return part;
}

struct Spoon {
  PartGeometry part;    // the spoon link
  Eigen::Vector3d tip;  // spoon_tip origin in the spoon frame (m)
  Eigen::Matrix3d tip_axes;  // spoon_tip axes in the spoon frame: the bowl's
};

}  // namespace

Eigen::Isometry3d spoonNeck(const ToolDims& d) {
  Eigen::Isometry3d N = translation(0, 0, d.shaft_length);
  N.rotate(Eigen::AngleAxisd(-d.neck_angle_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX()));
  N.translate(Eigen::Vector3d(0, 0, -d.shaft_length));
  return N;
}

namespace {

Spoon makeSpoon(const ToolDims& d) {
  Spoon spoon;
  PartGeometry& part = spoon.part;
  const Eigen::Vector3d shaft_half(0.5 * d.shaft_width, 0.5 * d.shaft_thickness, 0.5 * d.shaft_length);
  std::vector<BoxPiece> slabs;
  for (int i = 0; i < d.bowl_slabs; ++i) slabs.push_back(wallSlab(d, i));
  const Eigen::Vector2d bh = bottomPlateHalf(d, slabs);
  const double floor = d.bowl_rim_y - d.bowl_depth;
  // The bowl is built straight along the shaft, then bent at the neck.
  const Eigen::Isometry3d N = spoonNeck(d);
  part.collision.push_back(alignedBox(shaft_half, 0, 0, 0.5 * d.shaft_length));
  part.collision.push_back(
      alignedBox({bh.x(), 0.5 * d.bowl_bottom, bh.y()}, 0, floor - 0.5 * d.bowl_bottom, d.bowl_centre_z));
  part.collision.insert(part.collision.end(), slabs.begin(), slabs.end());
  for (size_t i = 1; i < part.collision.size(); ++i) part.collision[i].pose = N * part.collision[i].pose;
  part.visual = geom::box(shaft_half, translation(0, 0, 0.5 * d.shaft_length));
  geom::append(part.visual, geom::transformed(bowlVisual(d, bh), N));
  part.visual.name = "spoon";
  setMassFromBoxes(part, d.spoon_mass);
  spoon.tip = N * Eigen::Vector3d(0.0, floor - d.bowl_bottom, d.bowl_centre_z + bh.y());  // front edge, underside
  spoon.tip_axes = N.linear();
  return spoon;
}

PartGeometry makePusher(const ToolDims& d) {
  PartGeometry part;
  const Eigen::Vector3d stem_half(0.5 * d.stem_thickness, 0.5 * d.stem_width, 0.5 * d.stem_length);
  const Eigen::Vector3d blade_half(0.5 * d.blade_thickness, 0.5 * d.blade_width, 0.5 * d.blade_length);
  part.collision.push_back(alignedBox(stem_half, 0, 0, 0.5 * d.stem_length));
  part.collision.push_back(alignedBox(blade_half, 0, 0, d.stem_length + 0.5 * d.blade_length));
  for (const auto& b : part.collision) geom::append(part.visual, geom::box(b.half, b.pose));
  part.visual.name = "pusher";
  setMassFromBoxes(part, d.pusher_mass);
  return part;
}

}  // namespace

ToolGeometry makeTool() {
  const ToolDims d;
  ToolGeometry tool;
  tool.holder = makeHolder(d);
  const Spoon spoon = makeSpoon(d);
  tool.spoon = spoon.part;
  tool.pusher = makePusher(d);
  tool.T_ee_holder = Eigen::Isometry3d::Identity();
  tool.T_holder_spoon = translation(0, d.spoon_root_y, d.spoon_root_z);
  tool.T_holder_spoon.linear() << 0, 1, 0, 0, 0, 1, 1, 0, 0;  // columns: x = z_h, y = x_h, z = y_h
  tool.T_spoon_tip = translation(spoon.tip.x(), spoon.tip.y(), spoon.tip.z());
  tool.T_spoon_tip.linear() = spoon.tip_axes;
  tool.T_holder_pusher = translation(0, 0, d.adapter_z1);  // axes as the holder
  tool.T_pusher_tip = translation(0, 0, d.stem_length + d.blade_length);
  return tool;
}

}  // namespace feedsim::assetgen
