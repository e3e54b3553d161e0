// The feedsim engine from a program of its own (docs/examples/README.md): loads the default
// scene into a physics world, runs one scoop with the arm's controller, then runs a scenario
// headless and prints its report's summary.
// Usage: scoop_report [SCENARIO.lua]   (default: the data folder's scripts/scenarios/record_points.lua)
#include <cstdio>

#include "feedsim/feedsim.hpp"

using namespace feedsim;

namespace {

// The default scene's default scoop, as `feedsim motion --scoop` runs it; 0 when it ends on its path.
int scoop() {
  auto def = loadSceneFile(defaultScenePath());
  if (!def) return std::fprintf(stderr, "error: %s\n", def.error().message.c_str()), 1;
  auto scene = compileScene(def.value());
  if (!scene) return std::fprintf(stderr, "error: %s\n", scene.error().message.c_str()), 1;
  const SceneDef& sd = scene.value().def;
  PhysicsWorld world;
  auto bodies = populateWorld(scene.value(), world);
  if (!bodies) return std::fprintf(stderr, "error: %s\n", bodies.error().message.c_str()), 1;
  const Eigen::Isometry3d T_world_root = sd.arm.mount.transform();
  ArmController arm(world, bodies.value().robot, scene.value().arm, T_world_root, controllerDef(sd));
  ScoopPlan plan;
  plan.at = sd.plate.pose.xyz + Eigen::Vector3d(0, 0, plan.scoop.depth + 0.003);
  plan.heading = defaultScoopHeading(plan.at, T_world_root.translation(), sd.mouthPose().translation());
  auto motions = planScoop(arm, plan);
  if (!motions) return std::fprintf(stderr, "error: %s\n", motions.error().message.c_str()), 1;
  if (Status s = arm.run(motions.value()); !s.ok()) return std::fprintf(stderr, "error: %s\n", s.error().message.c_str()), 1;
  while (arm.busy() && arm.time() < 60.0) arm.tick();
  if (arm.busy() || arm.stopReason())
    return std::fprintf(stderr, "error: the scoop did not end: %s\n", arm.stopReason().value_or("still moving after 60 s").c_str()), 1;
  const Eigen::Vector3d p = arm.tipPose().translation();
  std::printf("scene %s: scoop done in %.2f s, spoon tip at (%.3f, %.3f, %.3f) m\n", sd.name.c_str(), arm.time(), p.x(), p.y(),
              p.z());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (scoop() != 0) return 1;
  const std::string scenario = argc > 1 ? argv[1] : dataPath("scripts/scenarios/record_points.lua");
  const RunResult r = runScenario(scenario);
  std::printf("%s: %d steps, %d cycles, %zu events, %.1f s simulated in %.1f s\n", r.source.c_str(), r.steps, r.cycles,
              r.events.size(), r.sim_time, r.wall_time);
  for (const auto& e : r.expectations) std::printf("  expect %s: %s\n", e.name.c_str(), e.ok ? "met" : e.detail.c_str());
  for (const auto& e : r.errors) std::fprintf(stderr, "error: %s\n", e.c_str());
  std::printf("trace sha256 %s\n", r.trace_sha256.c_str());
  return r.ok() ? 0 : 1;
}
