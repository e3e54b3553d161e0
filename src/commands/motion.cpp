// feedsim motion [SCENE.lua] --scoop | --regroup: one scoop (eq. 9) or one regroup arc (eqs.
// 10-11) executed headless in Bullet by the Cartesian controller, with a trace CSV.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <tuple>

#include "cli/common.hpp"
#include "commands/commands.hpp"
#include "feedsim/controller.hpp"
#include "feedsim/feeding_motions.hpp"
#include "feedsim/trace.hpp"
#include "feedsim/trace_recorder.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "motion", "[SCENE.lua] (--scoop | --regroup --radius R) [options]",
    "Runs one motion headless in the scene (default: assets/scenes/default.lua). --scoop: the spoon\n"
    "tip goes to --at (world m; default the plate centre, raised by the scoop depth plus 3 mm so\n"
    "that the scoop's lowest point skims the floor), the spoon heading --heading degrees about world z\n"
    "(default: away from the arm base, turned 40 deg away from the user to keep clear of the\n"
    "60-deg wrist's singularity) and pitched as the curve starts (atan 0.6 = 31 deg down),\n"
    "then scoops along eq. 9 until the spoon is level and lifts it straight up. --regroup: the\n"
    "pusher tip goes to the bottom of the plate (towards the user) and follows a half circle of\n"
    "radius R about the plate centre, --direction left or right as the user sees the plate.\n"
    "Exits 1 with the reason, before anything moves, when the motion is out of reach.",
    {{"scoop", "", "run one scoop with the spoon"},
     {"regroup", "", "run one regroup arc with the pusher"},
     {"at", "X,Y,Z", "scoop: start point of the spoon tip; regroup: centre of the arc at the tip's height (world m)"},
     {"heading", "DEG", "scoop direction about world z (deg)"},
     {"speed", "M_S", "forward speed along the curve or arc (m/s; default 0.02 scoop, 0.05 regroup)"},
     {"radius", "R", "regroup: radius of the pusher tip's half circle (m)"},
     {"direction", "left|right", "regroup: which half of the plate (default left)"},
     {"trace", "FILE.csv", "write the trace CSV (one row per 10 ms control tick)"},
     {"allow-io", "", "trusted scene: the files it names (URDF, meshes) from anywhere"}},
    0, 1};

}  // namespace

int cmdMotion(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  const bool scoop = args.has("scoop"), regroup = args.has("regroup");
  if (scoop == regroup) {
    std::cerr << "feedsim motion: give exactly one of --scoop and --regroup (see 'feedsim motion --help')\n";
    return kExitUsage;
  }
  auto loaded = loadScene(args.positional.empty() ? "" : args.positional[0], {}, args.has("allow-io"));
  if (!loaded) return reportError(loaded.error().message);
  LoadedScene& L = *loaded.value();
  const SceneDef& sd = L.scene.def;
  const Eigen::Isometry3d T_world_root = sd.arm.mount.transform();
  ArmController arm(*L.world, L.bodies.robot, L.scene.arm, T_world_root, controllerDef(sd));  // the scene's limits and step
  const Eigen::Vector3d plate = sd.plate.pose.xyz, mouth = sd.mouthPose().translation();
  auto number = [&args](const char* name, size_t n, std::vector<double>& out) -> Status {
    if (!args.has(name)) return {};
    auto v = parseNumberList(name, args.get(name));
    if (!v) return v.error();
    if (v->size() != n) return Error{std::string("--") + name + ": expected " + std::to_string(n) + " number" + (n > 1 ? "s" : "")};
    out = v.value();
    return {};
  };
  std::vector<double> at, speed, heading, radius;
  for (auto [name, n, out] : {std::tuple{"at", 3, &at}, std::tuple{"speed", 1, &speed}, std::tuple{"heading", 1, &heading},
                              std::tuple{"radius", 1, &radius}})
    if (Status s = number(name, static_cast<size_t>(n), *out); !s.ok()) return reportError(s.error().message);
  Result<std::vector<motion::Motion>> motions = Error{""};
  if (scoop) {
    ScoopPlan plan;
    plan.scoop = scoopDef(sd);  // the scene's curve
    if (!speed.empty()) plan.scoop.speed = speed[0];
    plan.at = at.empty() ? Eigen::Vector3d(plate + Eigen::Vector3d(0, 0, plan.scoop.depth + 0.003))
                         : Eigen::Vector3d(at[0], at[1], at[2]);
    plan.heading = heading.empty() ? defaultScoopHeading(plan.at, T_world_root.translation(), mouth)
                                   : Eigen::Vector3d(std::cos(heading[0] * M_PI / 180.0), std::sin(heading[0] * M_PI / 180.0), 0.0);
    motions = planScoop(arm, plan);
  } else {
    if (radius.empty()) {
      std::cerr << "feedsim motion: --regroup needs --radius R (see 'feedsim motion --help')\n";
      return kExitUsage;
    }
    const std::string side = args.get("direction", "left");
    if (side != "left" && side != "right") return reportError("--direction: expected left or right (got '" + side + "')");
    RegroupPlan plan;
    plan.regroup.radius = radius[0];
    if (!speed.empty()) plan.regroup.speed = speed[0];
    plan.regroup.direction = regroupDirection(plate, mouth, side == "left");
    plan.centre = at.empty() ? Eigen::Vector3d(plate + Eigen::Vector3d(0, 0, 0.002)) : Eigen::Vector3d(at[0], at[1], at[2]);
    plan.phi0 = plateBottomAngle(plan.centre, mouth);
    motions = planRegroup(arm, plan);
  }
  if (!motions) return reportError(motions.error().message);

  if (Status s = arm.run(motions.value()); !s.ok()) return reportError(s.error().message);
  std::unique_ptr<TraceRecorder> trace;
  if (args.has("trace")) {
    auto t = TraceRecorder::open(args.get("trace"), L.scene.arm.nq, {"ref_err_m", "ref_err_rad", "cmd_scale"});
    if (!t) return reportError(t.error().message);
    trace = std::move(t.value());
  }
  double total = 0.0;
  for (const auto& m : motions.value()) total += m.duration();
  const double hold = 0.5, limit = 2.0 * total + 10.0;
  double idle = 0.0;
  // Extra trace columns: distance and angle from the reference pose, and the command scale.
  auto extras = [&arm] {
    const Eigen::Isometry3d T = arm.tipPose(), R = arm.referencePose();
    return std::vector<std::string>{shortestNumber((R.translation() - T.translation()).norm()),
                                    shortestNumber(Eigen::AngleAxisd(R.linear().transpose() * T.linear()).angle()),
                                    shortestNumber(arm.lastScale())};
  };
  while (idle < hold) {
    if (trace) trace->write(arm.traceRow(), extras());
    arm.tick();
    if (!arm.busy()) idle += arm.def().control_dt;
    if (arm.time() > limit) return reportError("motion did not finish within " + std::to_string(limit) + " s");
  }
  if (trace) {
    trace->write(arm.traceRow(), extras());
    if (Status s = trace->finish(); !s.ok()) return reportError(s.error().message);
  }
  if (arm.stopReason()) return reportError("motion stopped early: " + *arm.stopReason());
  const Eigen::Vector3d p = arm.tipPose().translation();
  std::printf("%s done in %.2f s of simulated time (", scoop ? "scoop" : "regroup", arm.time());
  for (size_t i = 0; i < motions->size(); ++i)
    std::printf("%s%s %.2f s", i ? ", " : "", (*motions)[i].state.c_str(), (*motions)[i].duration());
  std::printf("); %s tip at (%.4f, %.4f, %.4f) m\n", arm.tool().c_str(), p.x(), p.y(), p.z());
  return kExitOk;
}

}  // namespace feedsim::cli
