// feedsim demo [SCENE.lua]: loads a scene (default: assets/scenes/default.lua) into Bullet and
// prints its summary; `make demo` runs it before the default meal (scripts/scenarios/lunch.lua).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/common.hpp"
#include "commands/commands.hpp"
#include "feedsim/controller.hpp"
#include "feedsim/feeding_motions.hpp"
#include "feedsim/kinematics.hpp"
#include "feedsim/scene_model.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{"demo", "[SCENE.lua]",
                        "Loads a scene (default: assets/scenes/default.lua): the arm model and its meshes, the\n"
                        "table, the plate and the user's head into a Bullet world, and prints a summary: the model,\n"
                        "the bodies, the home pose, and whether the default scoop (along its whole path) and the\n"
                        "mouth are within reach.",
                        {{"allow-io", "", "trusted scene: the files it names (URDF, meshes) from anywhere"}},
                        0, 1};

void printVec(const char* label, const Eigen::Vector3d& v) { std::printf("%s(%.3f, %.3f, %.3f)", label, v.x(), v.y(), v.z()); }

// Spoon frame for a target: forward axis `z_dir`, bowl opening as close to world up as possible.
Eigen::Isometry3d spoonFrame(const Eigen::Vector3d& p, const Eigen::Vector3d& z_dir) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = z_dir.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z);
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();  // straight up or down: any horizontal x
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  T.linear() << x, y, z;
  T.translation() = p;
  return T;
}

}  // namespace

int cmdDemo(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  auto loaded = loadScene(args.positional.empty() ? "" : args.positional[0], {}, args.has("allow-io"));
  if (!loaded) return reportError(loaded.error().message);
  const SceneModel& s = loaded.value()->scene;
  PhysicsWorld& world = *loaded.value()->world;
  const SceneBodies* bodies = &loaded.value()->bodies;

  const RobotModel& m = s.arm;
  const RobotBuildInfo& info = world.robotInfo(bodies->robot);
  std::printf("feedsim demo: scene '%s' (%s)\n\n", s.def.name.c_str(), s.def.source.c_str());
  std::printf("arm      %s from %s: %zu links, %d actuated joints, %.3f kg, %zu meshes\n", m.name.c_str(),
              m.source.c_str(), m.links.size(), m.nq, m.totalMass(), m.meshes.size());
  std::printf("bullet   %d multibody links, %d collision shapes; %d static bodies (table, plate floor, plate, head)\n",
              info.bullet_links, info.collision_shapes, world.staticBodyCount());
  printVec("mount    base at ", s.def.arm.mount.xyz);
  std::printf(" m\n");
  printVec("table    top at ", s.def.table.top.xyz);
  std::printf(", %.2f x %.2f m\n", s.def.table.size.x(), s.def.table.size.y());
  printVec("plate    centre at ", s.def.plate.pose.xyz);
  std::printf(", inner radius %.3f m, rim %.3f m\n", s.def.plate.shape.inner_radius, s.def.plate.shape.rim_height);
  printVec("head     centre at ", s.def.head.pose.xyz);
  printVec(", mouth at ", s.def.mouthPose().translation());
  std::printf("\n");

  const int tip = m.linkIndex("spoon_tip");
  if (tip < 0) {
    std::printf("\n(no spoon_tip frame in this model: reach not checked)\n");
    return kExitOk;
  }
  const Eigen::Isometry3d T_world_tip = world.linkPose(bodies->robot, tip);
  const Eigen::Vector3d plate = s.def.plate.pose.xyz, mouth = s.def.mouthPose().translation();
  printVec("home     spoon tip at ", T_world_tip.translation());
  std::printf(", %.3f m above the plate floor, %.3f m from the mouth\n", T_world_tip.translation().z() - plate.z(),
              (T_world_tip.translation() - mouth).norm());

  // Reach: the default scoop (as `feedsim motion --scoop` runs it, checked along its whole path
  // before anything would move) and the mouth (spoon level, coming from the arm's side).
  const Eigen::Isometry3d T_world_root = s.def.arm.mount.transform();
  ArmController arm(world, bodies->robot, m, T_world_root, controllerDef(s.def));
  ScoopPlan plan;
  plan.at = plate + Eigen::Vector3d(0, 0, plan.scoop.depth + 0.003);
  plan.heading = defaultScoopHeading(plan.at, T_world_root.translation(), mouth);
  auto scoop = planScoop(arm, plan);
  Status scoop_ok = scoop ? arm.run(scoop.value()) : Status(scoop.error());
  std::printf("reach    %-12s %s\n", "scoop", !scoop_ok.ok() ? ("NOT reachable: " + scoop_ok.error().message).c_str() : "reachable");
  Eigen::Vector3d to_mouth = mouth - T_world_root.translation();
  to_mouth.z() = 0;
  if (to_mouth.norm() < 1e-9) to_mouth = -Eigen::Vector3d::UnitX();  // mouth right above the base
  auto q = solveIkMultiStart(m, tip, T_world_root.inverse() * spoonFrame(mouth, to_mouth), s.home);
  std::printf("reach    %-12s %s\n", "mouth", q ? "reachable" : ("NOT reachable: " + q.error().message).c_str());
  const bool all = scoop_ok.ok() && q.ok();
  return all ? kExitOk : kExitFailure;
}

}  // namespace feedsim::cli
