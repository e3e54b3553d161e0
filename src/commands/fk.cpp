// feedsim fk MODEL.urdf --q ...: pose of a link relative to another, read from the Bullet multibody.
#include <cstdio>
#include <iostream>

#include "cli/common.hpp"
#include "cli/json.hpp"
#include "commands/commands.hpp"
#include "feedsim/physics.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "fk", "MODEL.urdf --q q1,q2,...,qn [--link NAME] [--relative-to NAME] [--package-path DIR]... [--json]",
    "Sets the actuated joints (rad or m; the n joints on the chain from the root to --link, root\n"
    "first, or all actuated joints of the model in URDF document order) on the Bullet multibody and\n"
    "prints the pose of --link (default: the last link in the URDF) relative to --relative-to\n"
    "(default: the root link): position in metres, unit quaternion x y z w (w >= 0).",
    {{"q", "LIST", "comma-separated joint positions; repeat for several poses (one output line each)", true},
     {"link", "NAME", "link whose pose is printed (default: last link)"},
     {"relative-to", "NAME", "frame the pose is expressed in (default: root link)"},
     packagePathOption(),
     {"json", "", "print {\"position\":[x,y,z],\"quaternion\":[x,y,z,w]}"}},
    1, 1};

std::string names(const RobotModel& m, const std::vector<int>& joints) {
  std::string s;
  for (int j : joints) s += (s.empty() ? "" : ", ") + m.joints[static_cast<size_t>(j)].name;
  return s;
}

}  // namespace

int cmdFk(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  if (!args.has("q")) {
    std::cerr << "feedsim fk: missing --q (see 'feedsim fk --help')\n";
    return kExitUsage;
  }
  auto loaded = loadModel(args.positional[0], args);
  if (!loaded) return reportError(loaded.error().message);
  const RobotModel& m = loaded.value();

  // Default --link: the last <link> in the document, i.e. the last link the parser met.
  std::string link_name = args.get("link");
  int link = link_name.empty() ? -1 : m.linkIndex(link_name);
  if (link_name.empty()) {
    int best = 0;
    for (size_t i = 0; i < m.links.size(); ++i)
      if (m.links[i].line >= m.links[static_cast<size_t>(best)].line) best = static_cast<int>(i);
    link = best;
  }
  if (link < 0) return reportError("--link: no link named '" + link_name + "' in " + m.source);
  const std::string rel_name = args.get("relative-to");
  const int rel = rel_name.empty() ? 0 : m.linkIndex(rel_name);
  if (rel < 0) return reportError("--relative-to: no link named '" + rel_name + "' in " + m.source);

  const std::vector<int> chain = m.chainJoints(link);
  PhysicsWorld world;
  auto robot = world.addRobot(m, Eigen::Isometry3d::Identity());
  if (!robot) return reportError(robot.error().message);

  // Check every --q before printing anything, so a bad one leaves no partial output.
  std::vector<Eigen::VectorXd> qs;
  for (const std::string& text : args.all("q")) {
    auto values = parseNumberList("q", text);
    if (!values) return reportError(values.error().message);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
    const size_t n = values->size();
    if (n == chain.size()) {
      for (size_t k = 0; k < n; ++k) q[m.joints[static_cast<size_t>(chain[k])].q_index] = (*values)[k];
    } else if (n == static_cast<size_t>(m.nq)) {
      for (size_t k = 0; k < n; ++k) q[static_cast<Eigen::Index>(k)] = (*values)[k];
    } else {
      std::string expected = std::to_string(chain.size()) + " (the actuated joints from the root to '" +
                             m.links[static_cast<size_t>(link)].name + "': " + names(m, chain) + ")";
      if (static_cast<int>(chain.size()) != m.nq) expected += " or " + std::to_string(m.nq) + " (all actuated joints)";
      return reportError("--q: got " + std::to_string(n) + " values; expected " + expected);
    }
    qs.push_back(q);
  }
  for (const Eigen::VectorXd& q : qs) {
    world.setJointPositions(robot.value(), q);
    const Eigen::Isometry3d T = world.linkPose(robot.value(), rel).inverse() * world.linkPose(robot.value(), link);
    Eigen::Quaterniond quat(T.linear());
    quat.normalize();
    if (quat.w() < 0) quat.coeffs() = -quat.coeffs();
    quat.coeffs() += Eigen::Vector4d::Zero();  // folds -0 to 0
    const Eigen::Vector3d p = T.translation() + Eigen::Vector3d::Zero();  // + 0 folds -0 to 0
    if (args.has("json")) {
      std::cout << Json::object()
                       .set("link", m.links[static_cast<size_t>(link)].name)
                       .set("relative_to", m.links[static_cast<size_t>(rel)].name)
                       .set("position", Json::numbers(p.data(), p.data() + 3))
                       .set("quaternion", Json::numbers(quat.coeffs().data(), quat.coeffs().data() + 4))
                       .dump(-1)
                << "\n";
    } else {
      std::printf("%s relative to %s\nposition   (m)  %.9f %.9f %.9f\nquaternion xyzw %.9f %.9f %.9f %.9f\n",
                  m.links[static_cast<size_t>(link)].name.c_str(), m.links[static_cast<size_t>(rel)].name.c_str(),
                  p.x(), p.y(), p.z(), quat.x(), quat.y(), quat.z(), quat.w());
    }
  }
  return kExitOk;
}

}  // namespace feedsim::cli
