// feedsim check MODEL.urdf: load everything into Bullet and print the link tree, joints, meshes.
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>

#include "cli/common.hpp"
#include "cli/json.hpp"
#include "commands/commands.hpp"
#include "feedsim/physics.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "check", "MODEL.urdf [--package-path DIR]... [--json]",
    "Loads a URDF and its meshes into a Bullet multibody and prints the link tree, each joint's\n"
    "type, axis and limits, each mesh with its vertex count, and the total mass.",
    {packagePathOption(), {"json", "", "print one JSON object instead of text"}},
    1, 1};

Json limitOrNull(const Joint& j, double v) { return j.limited ? Json(v) : Json(); }

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

Json toJson(const RobotModel& m, const RobotBuildInfo& info) {
  Json links = Json::array();
  for (const Link& l : m.links) {
    const std::string parent = l.parent_joint < 0 ? "" : m.links[static_cast<size_t>(m.joints[static_cast<size_t>(l.parent_joint)].parent_link)].name;
    links.push(Json::object()
                   .set("name", l.name)
                   .set("parent", l.parent_joint < 0 ? Json() : Json(parent))
                   .set("mass", l.inertial.mass)
                   .set("visuals", static_cast<int>(l.visuals.size()))
                   .set("collisions", static_cast<int>(l.collisions.size())));
  }
  Json joints = Json::array();
  for (const Joint& j : m.joints) {
    joints.push(Json::object()
                    .set("name", j.name)
                    .set("type", toString(j.type))
                    .set("parent", m.links[static_cast<size_t>(j.parent_link)].name)
                    .set("child", m.links[static_cast<size_t>(j.child_link)].name)
                    .set("axis", Json::numbers(j.axis.data(), j.axis.data() + 3))
                    .set("lower", limitOrNull(j, j.lower))
                    .set("upper", limitOrNull(j, j.upper))
                    .set("velocity", j.velocity)
                    .set("effort", j.effort)
                    .set("q_index", j.q_index));
  }
  Json meshes = Json::array();
  for (const MeshAsset& a : m.meshes)
    meshes.push(Json::object()
                    .set("uri", a.uri)
                    .set("path", a.path)
                    .set("vertices", static_cast<int>(a.mesh.vertices.size()))
                    .set("triangles", static_cast<int>(a.mesh.triangles.size())));
  return Json::object()
      .set("robot", m.name)
      .set("source", m.source)
      .set("links", links)
      .set("joints", joints)
      .set("actuated_joints", m.nq)
      .set("meshes", meshes)
      .set("meshes_loaded", static_cast<int>(m.meshes.size()))
      .set("total_mass", m.totalMass())
      .set("bullet", Json::object()
                         .set("multibody_links", info.bullet_links)
                         .set("collision_shapes", info.collision_shapes)
                         .set("hull_vertices", info.hull_vertices));
}

void printText(const RobotModel& m, const RobotBuildInfo& info, std::ostream& os) {
  os << "robot " << m.name << "  (" << m.source << ")\n";
  os << m.links.size() << " links, " << m.joints.size() << " joints (" << m.nq << " actuated), total mass "
     << fmt(m.totalMass()) << " kg\n\nlink tree:\n";
  std::function<void(int, const std::string&)> tree = [&](int l, const std::string& indent) {
    const Link& link = m.links[static_cast<size_t>(l)];
    os << indent << link.name;
    if (link.parent_joint >= 0) {
      const Joint& j = m.joints[static_cast<size_t>(link.parent_joint)];
      os << "  <- " << j.name << " (" << toString(j.type) << ")";
    }
    os << "\n";
    for (int cj : link.child_joints) tree(m.joints[static_cast<size_t>(cj)].child_link, indent + "  ");
  };
  tree(0, "  ");
  os << "\njoints:\n";
  for (const Joint& j : m.joints) {
    os << "  " << j.name << ": " << toString(j.type) << ", " << m.links[static_cast<size_t>(j.parent_link)].name
       << " -> " << m.links[static_cast<size_t>(j.child_link)].name;
    if (j.type != JointType::Fixed) {
      os << ", axis (" << fmt(j.axis.x()) << " " << fmt(j.axis.y()) << " " << fmt(j.axis.z()) << ")";
      if (j.limited) os << ", limits [" << fmt(j.lower) << ", " << fmt(j.upper) << "]";
      else os << ", no position limits";
      os << ", velocity " << fmt(j.velocity) << ", effort " << fmt(j.effort) << ", q[" << j.q_index << "]";
    }
    os << "\n";
  }
  os << "\nmeshes (" << m.meshes.size() << " loaded):\n";
  for (const MeshAsset& a : m.meshes)
    os << "  " << a.uri << ": " << a.mesh.vertices.size() << " vertices, " << a.mesh.triangles.size()
       << " triangles  (" << a.path << ")\n";
  os << "\nbullet: " << info.bullet_links << " multibody links, " << info.collision_shapes
     << " collision shapes, " << info.hull_vertices << " convex-hull vertices\n";
}

}  // namespace

int cmdCheck(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  auto model = loadModel(args.positional[0], args);
  if (!model) return reportError(model.error().message);
  PhysicsWorld world;
  auto robot = world.addRobot(model.value(), Eigen::Isometry3d::Identity());
  if (!robot) return reportError(robot.error().message);
  const RobotBuildInfo& info = world.robotInfo(robot.value());
  if (args.has("json")) std::cout << toJson(model.value(), info).dump() << "\n";
  else printText(model.value(), info, std::cout);
  return kExitOk;
}

}  // namespace feedsim::cli
