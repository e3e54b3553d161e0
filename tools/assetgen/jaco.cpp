// Our own JACO2 j2n6s300 URDF, written from Kinova's published DH table (feedsim/dh.hpp), with
// our own link meshes (capsules along the DH segments) and the tool (holder, spoon, pusher).
//
// From DH to URDF: DH frame i-1 lies on joint i's axis. We give link i the frame
// F_i = DH_{i-1} * Rz(theta_i), so joint i's origin in F_{i-1} is
// Tz(d_{i-1}) Tx(a_{i-1}) Rx(alpha_{i-1}) Rz(offset_i) and its axis is (0, 0, sign_i); the end
// effector is DH_6 = F_6 * Tz(d_6) Tx(a_6) Rx(alpha_6). The segment from DH origin i-1 (F_i's
// origin) to DH origin i, (a_i, 0, d_i) in F_i, is rigid in link i: it carries link i's body.
#include <cmath>
#include <sstream>

#include "assetgen.hpp"
#include "feedsim/dh.hpp"
#include "feedsim/number_text.hpp"
#include "feedsim/rpy.hpp"
#include "tool_geometry.hpp"

namespace feedsim::assetgen {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// Round-off below 1e-15 (m or rad) is written as 0.
std::string num(double v) { return shortestNumber(std::abs(v) < 1e-15 ? 0.0 : v); }

std::string vec(const Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string origin(const Isometry3d& T) {
  return "<origin xyz=\"" + vec(T.translation()) + "\" rpy=\"" + vec(rpyFromRotation(T.linear())) + "\"/>";
}

Isometry3d dhSegment(const DhJoint& j) {  // Tz(d) Tx(a) Rx(alpha)
  return dhStep(j, 0.0);
}

// A solid piece of a link: a capsule or a closed cylinder between a and b (link frame).
struct Piece {
  Vector3d a, b;
  double radius;
  bool capsule;
};

struct LinkSpec {
  std::string name;
  std::vector<Piece> pieces;
  double mass;  // kg (Kinova's published link masses)
};

// Pose whose z axis runs from a to b, centred between them.
Isometry3d alongSegment(const Vector3d& a, const Vector3d& b) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), (b - a).normalized()).toRotationMatrix();
  T.translation() = 0.5 * (a + b);
  return T;
}

// Mass properties of the pieces as uniform solids (capsule = cylinder + sphere, overlaps ignored).
void massProperties(const LinkSpec& s, Vector3d& com, Matrix3d& inertia) {
  struct Solid { double vol; Isometry3d T; Vector3d moments; };
  std::vector<Solid> solids;
  for (const Piece& p : s.pieces) {
    const double L = (p.b - p.a).norm(), r = p.radius;
    const double vc = M_PI * r * r * L;
    solids.push_back({vc, alongSegment(p.a, p.b),
                      {(3 * r * r + L * L) / 12, (3 * r * r + L * L) / 12, r * r / 2}});
    if (p.capsule) {
      const double vs = 4.0 / 3.0 * M_PI * r * r * r;
      for (const Vector3d& c : {p.a, p.b}) {
        Isometry3d T = Isometry3d::Identity();
        T.translation() = c;
        solids.push_back({vs / 2, T, Vector3d::Constant(0.4 * r * r)});
      }
    }
  }
  double vol = 0.0;
  com.setZero();
  for (const auto& x : solids) {
    vol += x.vol;
    com += x.vol * x.T.translation();
  }
  com /= vol;
  inertia.setZero();
  for (const auto& x : solids) {
    const double m = s.mass * x.vol / vol;
    const Matrix3d R = x.T.linear();
    const Vector3d d = x.T.translation() - com;
    inertia += m * (R * x.moments.asDiagonal() * R.transpose()) +
               m * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
  }
}

std::string inertialXml(double mass, const Vector3d& com, const Matrix3d& I) {
  std::ostringstream s;
  s << "    <inertial>\n      <origin xyz=\"" << vec(com) << "\" rpy=\"0 0 0\"/>\n      <mass value=\"" << num(mass)
    << "\"/>\n      <inertia ixx=\"" << num(I(0, 0)) << "\" ixy=\"" << num(I(0, 1)) << "\" ixz=\"" << num(I(0, 2))
    << "\" iyy=\"" << num(I(1, 1)) << "\" iyz=\"" << num(I(1, 2)) << "\" izz=\"" << num(I(2, 2)) << "\"/>\n    </inertial>\n";
  return s.str();
}

std::string visualXml(const std::string& mesh, const std::string& material) {
  return "    <visual>\n      <geometry><mesh filename=\"" + mesh + "\"/></geometry>\n      <material name=\"" +
         material + "\"/>\n    </visual>\n";
}

std::string collisionXml(const Isometry3d& T, const std::string& geometry) {
  return "    <collision>\n      " + origin(T) + "\n      <geometry>" + geometry + "</geometry>\n    </collision>\n";
}

std::string pieceCollisions(const Piece& p) {
  std::string out = collisionXml(alongSegment(p.a, p.b), "<cylinder radius=\"" + num(p.radius) +
                                                             "\" length=\"" + num((p.b - p.a).norm()) + "\"/>");
  if (p.capsule)
    for (const Vector3d& c : {p.a, p.b}) {
      Isometry3d T = Isometry3d::Identity();
      T.translation() = c;
      out += collisionXml(T, "<sphere radius=\"" + num(p.radius) + "\"/>");
    }
  return out;
}

geom::TriMesh pieceMesh(const LinkSpec& s) {
  geom::TriMesh m;
  m.name = s.name;
  for (const Piece& p : s.pieces)
    geom::append(m, p.capsule ? geom::capsule(p.a, p.b, p.radius, 32, 8) : geom::cylinder(p.a, p.b, p.radius, 32));
  return m;
}

std::string fixedJoint(const std::string& name, const std::string& parent, const std::string& child,
                       const Isometry3d& T) {
  return "  <joint name=\"" + name + "\" type=\"fixed\">\n    <parent link=\"" + parent + "\"/>\n    <child link=\"" +
         child + "\"/>\n    " + origin(T) + "\n  </joint>\n";
}

std::string toolPartXml(const std::string& name, const PartGeometry& g, const std::string& mesh,
                        const std::string& material) {
  std::string out = "  <link name=\"" + name + "\">\n" + visualXml(mesh, material);
  for (const BoxPiece& b : g.collision)
    out += collisionXml(b.pose, "<box size=\"" + vec(2.0 * b.half) + "\"/>");
  out += inertialXml(g.mass, g.com, g.inertia) + "  </link>\n";
  return out;
}

}  // namespace

Status writeJacoAssets(const std::string& root, std::vector<std::string>& written) {
  const std::vector<DhJoint> dh = jaco2j2n6s300Dh();
  const std::string P = "j2n6s300_";
  // Body segments in each link frame F_i (see the top of this file). Radii from the JACO2's
  // actuator sizes; link masses are Kinova's published ones.
  auto seg = [&](int i) { return Vector3d(dh[static_cast<size_t>(i)].a, 0.0, dh[static_cast<size_t>(i)].d); };
  const double base_top = 0.15675;  // height of the base housing (joint 1 actuator top)
  const Vector3d z(0, 0, 1);
  const Vector3d axis2_in_F1 = dhSegment(dh[0]).linear() * z;   // joint 2 axis in F_1
  std::vector<LinkSpec> links = {
      {P + "link_base", {{Vector3d(0, 0, 0), Vector3d(0, 0, base_top), 0.048, false}}, 0.46784},
      {P + "link_1",
       {{Vector3d(0, 0, base_top + 0.003), seg(0), 0.044, false},
        {seg(0) - 0.055 * axis2_in_F1, seg(0) + 0.045 * axis2_in_F1, 0.046, false}},
       0.7477},
      {P + "link_2", {{Vector3d(0, 0, 0), seg(1), 0.040, true}}, 0.99},
      // F_3's z is joint 3's axis: the elbow housing; the forearm runs along joint 4's axis and,
      // being round about it, is carried by link 4.
      {P + "link_3", {{Vector3d(0, 0, -0.05), Vector3d(0, 0, 0.04), 0.042, false}}, 0.6763},
      {P + "link_4", {{Vector3d(0, 0, 0), seg(3), 0.034, true}}, 0.426367},
      {P + "link_5", {{Vector3d(0, 0, 0), seg(4), 0.032, true}}, 0.426367},
      {P + "link_6",
       {{Vector3d(0, 0, 0), 0.55 * seg(5), 0.036, true},
        {0.55 * seg(5), 0.88 * seg(5), 0.026, false}},  // palm, then the fingers closed on the holder
       0.99},
  };

  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n"
       "<!-- feedsim's own Kinova JACO2 j2n6s300 (6 DOF, 60-degree wrist), generated by feedsim-assetgen\n"
       "     (tools/assetgen/jaco.cpp) from Kinova's published DH table; joint names, zero positions,\n"
       "     directions and limits as Kinova's. Meshes are our own. Do not edit: run `make assets`. -->\n"
       "<robot name=\"j2n6s300\">\n"
       "  <material name=\"carbon\"><color rgba=\"0.18 0.19 0.22 1\"/></material>\n"
       "  <material name=\"steel\"><color rgba=\"0.80 0.82 0.85 1\"/></material>\n"
       "  <material name=\"silicone\"><color rgba=\"0.20 0.45 0.85 1\"/></material>\n"
       "  <material name=\"holder\"><color rgba=\"0.95 0.95 0.92 1\"/></material>\n";

  for (size_t i = 0; i < links.size(); ++i) {
    const LinkSpec& s = links[i];
    Vector3d com;
    Matrix3d I;
    massProperties(s, com, I);
    const std::string mesh_rel = "meshes/" + s.name.substr(P.size()) + ".obj";
    if (Status st = writeText(root, "jaco/" + mesh_rel,
                              geom::toObj({pieceMesh(s)}, {"feedsim JACO2 link mesh " + s.name,
                                                           "generated by feedsim-assetgen (tools/assetgen/jaco.cpp)"}),
                              written);
        !st.ok())
      return st;
    u << "  <link name=\"" << s.name << "\">\n" << visualXml(mesh_rel, "carbon");
    for (const Piece& p : s.pieces) u << pieceCollisions(p);
    u << inertialXml(s.mass, com, I) << "  </link>\n";
    if (i == 0) continue;
    // Joint i (1-based): origin Tz(d) Tx(a) Rx(alpha) of DH row i-1 (none for joint 1), then Rz(offset_i).
    const DhJoint& j = dh[i - 1];
    Isometry3d O = i == 1 ? Isometry3d::Identity() : dhSegment(dh[i - 2]);
    O.rotate(Eigen::AngleAxisd(j.offset, z));
    const bool limited = i == 2 || i == 3;
    // Kinova's limits, as the literal numbers of Kinova's own URDF: joint 2 in [47, 313] deg,
    // joint 3 in [19, 341] deg; 36 deg/s (joints 1-3) and 48 deg/s (joints 4-6).
    const double lower[] = {0, 0, 0.8203047484373349, 0.33161255787892263};
    const double upper[] = {0, 0, 5.462880558742252, 5.951572749300664};
    const double effort[] = {0, 40, 80, 40, 20, 20, 20};
    const double velocity = i <= 3 ? 0.6283185307179586 : 0.8377580409572781;
    u << "  <joint name=\"" << P << "joint_" << i << "\" type=\"" << (limited ? "revolute" : "continuous") << "\">\n"
      << "    <parent link=\"" << links[i - 1].name << "\"/>\n    <child link=\"" << s.name << "\"/>\n    " << origin(O)
      << "\n    <axis xyz=\"0 0 " << num(j.sign) << "\"/>\n    <limit effort=\"" << num(effort[i]) << "\" velocity=\""
      << num(velocity) << "\"";
    if (limited) u << " lower=\"" << num(lower[i]) << "\" upper=\"" << num(upper[i]) << "\"";
    u << "/>\n  </joint>\n";
  }
  u << "  <link name=\"" << P << "end_effector\"/>\n"
    << fixedJoint(P + "joint_end_effector", P + "link_6", P + "end_effector", dhSegment(dh[5]));

  // The tool held in the hand: holder, spoon (scooping) and pusher (gathering), with tip frames.
  const ToolGeometry tool = makeTool();
  u << "  <!-- the tool holder and its two mutually orthogonal utensils (tools/assetgen/tool_geometry.hpp) -->\n"
    << toolPartXml("tool_holder", tool.holder, "../utensils/holder.obj", "holder")
    << fixedJoint("tool_holder_joint", P + "end_effector", "tool_holder", tool.T_ee_holder)
    << toolPartXml("spoon", tool.spoon, "../utensils/spoon.obj", "steel")
    << fixedJoint("spoon_joint", "tool_holder", "spoon", tool.T_holder_spoon)
    << "  <link name=\"spoon_tip\"/>\n"
    << fixedJoint("spoon_tip_joint", "spoon", "spoon_tip", tool.T_spoon_tip)
    << toolPartXml("pusher", tool.pusher, "../utensils/pusher.obj", "silicone")
    << fixedJoint("pusher_joint", "tool_holder", "pusher", tool.T_holder_pusher)
    << "  <link name=\"pusher_tip\"/>\n"
    << fixedJoint("pusher_tip_joint", "pusher", "pusher_tip", tool.T_pusher_tip) << "</robot>\n";
  return writeText(root, "jaco/j2n6s300.urdf", u.str(), written);
}

}  // namespace feedsim::assetgen
