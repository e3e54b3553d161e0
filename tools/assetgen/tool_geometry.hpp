// The tool the arm holds: a holder (handle + adapter) carrying two mutually orthogonal utensils,
// a spoon for scooping and a flat pusher for gathering food on the plate. As on the paper's JACO
// (Section V): the JACO turns easily only about its roll axis (the hand's axis, joint 6), so
// both motions are rolls. The pusher sticks out along the hand's axis: pointing it down, the
// regroup's yaw (eq. 11) is a roll. The spoon sticks out across the hand's axis: with the hand
// held horizontal, across the scoop's heading, the scoop's pitch (eq. 5) is a roll.
//
// Frames (right-handed, metres):
//   EE      the arm's end-effector frame: origin between the JACO fingertips, +z out of the hand
//           along its approach axis.
//   holder  = EE (T_ee_holder is the identity). The handle is a cylinder about z from z = -0.03 to
//           +0.05 (held in the fingers); the adapter block spans z = 0.05 .. 0.07.
//   pusher  at holder (0, 0, 0.07) (the adapter's top), axes as the holder: z out along the pusher,
//           x the blade normal (the pushing direction), y across the blade. A stem runs along +z,
//           then the blade (0.03 along z, 0.05 along y, 0.002 thick in x).
//   pusher_tip in the pusher frame, axes = pusher axes: the centre of the blade's far edge (the
//           edge that touches the plate floor).
//   spoon   at holder (0, 0.015, 0.06) (the adapter's +y face), axes: z = holder +y (out along the
//           shaft), x = holder z (the hand's axis), y = holder x. The shaft runs along +z, then a
//           neck bent by neck_angle_deg towards +y, then the bowl, which opens towards +y (scoop
//           with +y up). The bend lets the bowl lie level on the plate floor while the shaft, the
//           holder and the hand rise beside and behind it, over the plate's rim (spoonNeck()
//           gives the bowl's frame).
//   spoon_tip  in the spoon frame, axes = the bowl's (spoonNeck(): z forward along the bowl, y its
//           opening): the middle of the front edge of the bowl's underside, i.e. the point that
//           touches the plate first when the bowl is pitched nose-down by up to ~55 deg with its
//           opening upwards. "The utensil is horizontal" means this frame's z is.
// Utensil heads are low enough for a plate rim of 0.035 m: bowl 0.012 m deep overall, blade
// 0.03 m high (along pusher z).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "feedsim/geom.hpp"

namespace feedsim::assetgen {

// The chosen dimensions of the default tool (m, kg), each in the frame named; makeTool() uses these.
struct ToolDims {
  double handle_radius = 0.013;       // handle cylinder radius (m)
  double handle_z0 = -0.03;           // handle bottom, holder z (m)
  double handle_z1 = 0.05;            // handle top = adapter bottom, holder z (m)
  double adapter_z1 = 0.07;           // adapter top = pusher frame origin, holder z (m)
  double adapter_half_xy = 0.015;     // adapter block half width in x and y (m)
  double shaft_length = 0.10;         // spoon shaft, spoon z from 0 (m)
  double shaft_width = 0.012;         // spoon shaft width along x (m)
  double shaft_thickness = 0.003;     // spoon shaft thickness along y, centred on y = 0 (m)
  double neck_angle_deg = 45.0;       // bend between the shaft and the bowl at the shaft's end (deg)
  double bowl_centre_z = 0.124;       // bowl centre along the spoon before the bend, spoon z (m)
  double bowl_rim_y = 0.0015;         // plane of the bowl's rim (top of the walls), spoon y (m)
  double bowl_half_width = 0.016;     // inner rim semi-axis along x (m)
  double bowl_half_length = 0.0235;   // inner rim semi-axis along z (m)
  double bowl_depth = 0.0105;         // inner depth: rim plane to the cavity floor (m)
  double bowl_flare = 1.7;            // inner rim size / cavity floor size (> 1: walls lean out)
  double bowl_wall = 0.0015;          // side-wall slab thickness (m)
  double bowl_bottom = 0.0015;        // bottom plate thickness (m)
  int bowl_slabs = 12;                // side-wall slabs around the bowl (even, 8..12)
  double spoon_root_y = 0.015;        // spoon frame origin, holder y (m): the adapter's +y face
  double spoon_root_z = 0.06;         // spoon frame origin, holder z (m): the adapter's middle
  double stem_length = 0.05;          // stem, pusher z from 0 (m)
  double stem_width = 0.008;          // stem size along pusher y (m)
  double stem_thickness = 0.004;      // stem size along x (m)
  double blade_length = 0.03;         // blade size along pusher z, after the stem (m)
  double blade_width = 0.05;          // blade size along pusher y (= holder y), centred (m)
  double blade_thickness = 0.002;     // blade size along x (the blade normal) (m)
  double holder_mass = 0.06;          // kg
  double spoon_mass = 0.03;           // kg
  double pusher_mass = 0.02;          // kg
};

// A collision box: half extents (m) and its pose in the link frame.
struct BoxPiece {
  Eigen::Vector3d half;       // half extents along the box axes (m)
  Eigen::Isometry3d pose;     // box centre and axes in the link frame
};

// One rigid link of the tool: visual mesh, collision boxes and mass properties (from the boxes).
struct PartGeometry {
  geom::TriMesh visual;              // visual mesh in the link frame (m)
  std::vector<BoxPiece> collision;   // convex collision pieces (boxes) in the link frame
  double mass = 0.0;                 // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // centre of mass in the link frame (m)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // about com, link-frame axes (kg m^2)
};

// The whole tool: three links and the fixed transforms between them (see the frames above).
struct ToolGeometry {
  PartGeometry holder, spoon, pusher;  // the three links
  Eigen::Isometry3d T_ee_holder;       // holder link frame in the arm's end-effector frame
  Eigen::Isometry3d T_holder_spoon;    // spoon link frame in the holder frame
  Eigen::Isometry3d T_spoon_tip;       // spoon_tip frame in the spoon frame
  Eigen::Isometry3d T_holder_pusher;   // pusher link frame in the holder frame
  Eigen::Isometry3d T_pusher_tip;      // pusher_tip frame in the pusher frame
};

// The default tool: ToolDims{} built as described above (mass properties from uniform-density boxes).
ToolGeometry makeTool();
// The neck bend: maps the bowl as built straight along the shaft (bowl_centre_z, bowl_rim_y, ...)
// to its place in the spoon frame, a rotation by -neck_angle_deg about x through the shaft's end.
Eigen::Isometry3d spoonNeck(const ToolDims& d);

}  // namespace feedsim::assetgen
