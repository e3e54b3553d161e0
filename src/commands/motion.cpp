// feedsim motion [SCENE.lua] --scoop | --regroup: one scoop (eq. 9) or one regroup arc (eqs.
// 10-11) executed headless in Bullet by the Cartesian controller, with a trace CSV.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/common.hpp"
#include "commands/commands.hpp"
#include "feedsim/controller.hpp"
#include "feedsim/trace.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "motion", "[SCENE.lua] (--scoop | --regroup --radius R) [options]",
    "Runs one motion headless in the scene (default: assets/scenes/default.lua). --scoop: the spoon\n"
    "tip goes to --at (world m; default the plate centre, raised by the scoop depth plus 3 mm so\n"
    "that the scoop's lowest point skims the floor), the spoon heading --heading degrees about world z\n"
    "(default: away from the arm base, turned 40 deg away from the user to keep clear of the\n"
    "wrist singularity) and pitched as the curve starts (atan 0.6 = 31 deg down),\n"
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
     {"trace", "FILE.csv", "write the trace CSV (one row per 10 ms control tick)"}},
    0, 1};

Eigen::Vector3d horizontal(Eigen::Vector3d v, const Eigen::Vector3d& fallback) {
  v.z() = 0.0;
  return v.norm() < 1e-9 ? fallback : Eigen::Vector3d(v.normalized());
}

// Frame with z along `forward` (horizontal) and y up.
Eigen::Isometry3d levelFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& forward) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ(), z = forward, x = y.cross(z);
  T.linear() << x, y, z;
  T.translation() = origin;
  return T;
}

// Lifting by `height` with the orientation unchanged, from T.
Eigen::Isometry3d raised(Eigen::Isometry3d T, double height) {
  T.translation().z() += height;
  return T;
}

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
  auto loaded = loadScene(args.positional.empty() ? "" : args.positional[0]);
  if (!loaded) return reportError(loaded.error().message);
  LoadedScene& L = *loaded.value();
  const SceneDef& sd = L.scene.def;
  const Eigen::Isometry3d T_world_root = sd.arm.mount.transform();
  ArmController arm(*L.world, L.bodies.robot, L.scene.arm, T_world_root);
  const motion::MotionLimits lim{arm.def().limits.linear_speed, arm.def().limits.angular_speed,
                                 arm.def().limits.linear_accel, arm.def().limits.angular_accel};
  const Eigen::Vector3d plate = sd.plate.pose.xyz, base = T_world_root.translation();
  const double approach_speed = arm.def().limits.linear_speed;
  std::vector<motion::Motion> motions;

  if (scoop) {
    motion::ScoopDef def;
    if (args.has("speed")) {
      auto v = parseNumberList("speed", args.get("speed"));
      if (!v || v->size() != 1) return reportError(v ? "--speed: expected one number" : v.error().message);
      def.speed = v->front();
    }
    if (Status s = motion::validate(def, "--speed/scoop")) return reportError(s->message);
    Eigen::Vector3d at = plate + Eigen::Vector3d(0, 0, def.depth + 0.003);
    if (args.has("at")) {
      auto v = parseNumberList("at", args.get("at"));
      if (!v || v->size() != 3) return reportError(v ? "--at: expected X,Y,Z (3 numbers)" : v.error().message);
      at = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
    }
    // Away from the arm base, turned by 40 deg away from the user: straight away from the base the
    // hand would line up with the forearm (the JACO's wrist singularity, joints 4 and 6 parallel).
    const Eigen::Vector3d radial = horizontal(at - base, Eigen::Vector3d::UnitX());
    const Eigen::Vector3d from_user = horizontal(at - sd.mouthPose().translation(), Eigen::Vector3d::UnitX());
    const Eigen::AngleAxisd turn_ccw(40.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()), turn_cw = turn_ccw.inverse();
    Eigen::Vector3d heading = (turn_ccw * radial).dot(from_user) > (turn_cw * radial).dot(from_user) ? turn_ccw * radial
                                                                                                    : turn_cw * radial;
    if (args.has("heading")) {
      auto v = parseNumberList("heading", args.get("heading"));
      if (!v || v->size() != 1) return reportError(v ? "--heading: expected one number (deg)" : v.error().message);
      const double a = v->front() * M_PI / 180.0;
      heading = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    }
    if (Status s = arm.setTool("spoon")) return reportError(s->message);
    const motion::ToolCurve curve = motion::scoopCurve(def);
    const Eigen::Isometry3d C = levelFrame(at, heading);
    auto scoop_path = std::shared_ptr<const motion::Path>(motion::curvePath(curve, C, Eigen::Matrix3d::Identity()));
    const Eigen::Isometry3d start = scoop_path->at(0.0).T, end = scoop_path->at(scoop_path->length()).T;
    auto approach = arm.planMove("approach", start, approach_speed);
    if (!approach) return reportError(approach.error().message);
    motions.push_back(approach.value());
    motions.push_back(motion::makeMotion("scoop", "spoon", scoop_path, def.speed, lim));
    motions.push_back(motion::makeMotion("lift", "spoon", motion::linePath(end, raised(end, def.lift)), 0.05, lim));
  } else {
    motion::RegroupDef def;
    if (!args.has("radius")) {
      std::cerr << "feedsim motion: --regroup needs --radius R (see 'feedsim motion --help')\n";
      return kExitUsage;
    }
    auto r = parseNumberList("radius", args.get("radius"));
    if (!r || r->size() != 1) return reportError(r ? "--radius: expected one number (m)" : r.error().message);
    def.radius = r->front();
    if (args.has("speed")) {
      auto v = parseNumberList("speed", args.get("speed"));
      if (!v || v->size() != 1) return reportError(v ? "--speed: expected one number" : v.error().message);
      def.speed = v->front();
    }
    const std::string side = args.get("direction", "left");
    if (side != "left" && side != "right") return reportError("--direction: expected left or right (got '" + side + "')");
    // The bottom of the plate is the side towards the user; "left" sweeps the user's left half.
    const Eigen::Vector3d toward_user = horizontal(sd.mouthPose().translation() - plate, -Eigen::Vector3d::UnitX());
    const Eigen::Vector3d users_left = Eigen::Vector3d::UnitZ().cross(-toward_user);
    const Eigen::Vector3d ccw_start_tangent = Eigen::Vector3d::UnitZ().cross(toward_user);
    const int ccw_goes_left = ccw_start_tangent.dot(users_left) > 0.0 ? 1 : -1;
    def.direction = side == "left" ? ccw_goes_left : -ccw_goes_left;
    if (Status s = motion::validate(def, "regroup")) return reportError(s->message);
    if (Status s = arm.setTool("pusher")) return reportError(s->message);
    const double phi0 = std::atan2(toward_user.y(), toward_user.x());
    Eigen::Vector3d centre = plate + Eigen::Vector3d(0, 0, 0.002);  // blade edge 2 mm above the floor
    if (args.has("at")) {
      auto v = parseNumberList("at", args.get("at"));
      if (!v || v->size() != 3) return reportError(v ? "--at: expected X,Y,Z (3 numbers)" : v.error().message);
      centre = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
    }
    auto arc = std::shared_ptr<const motion::Path>(motion::arcPath(centre, def.radius, phi0, def.direction));
    const Eigen::Isometry3d start = arc->at(0.0).T, end = arc->at(arc->length()).T;
    auto above = arm.planMove("approach", raised(start, 0.05), approach_speed);
    if (!above) return reportError(above.error().message);
    motions.push_back(above.value());
    motions.push_back(motion::makeMotion("approach", "pusher", motion::linePath(raised(start, 0.05), start), 0.05, lim));
    auto regroup_motion = motion::makeTimedMotion("regroup", "pusher", arc, motion::regroupDuration(def), lim);
    if (!regroup_motion) return reportError(regroup_motion.error().message);
    motions.push_back(regroup_motion.value());
    motions.push_back(motion::makeMotion("lift", "pusher", motion::linePath(end, raised(end, 0.05)), 0.05, lim));
  }

  if (Status s = arm.run(motions)) return reportError(s->message);
  std::unique_ptr<TraceWriter> trace;
  if (args.has("trace")) {
    auto t = TraceWriter::open(args.get("trace"), L.scene.arm.nq, {"ref_err_m", "ref_err_rad", "cmd_scale"});
    if (!t) return reportError(t.error().message);
    trace = std::move(t.value());
  }
  double total = 0.0;
  for (const auto& m : motions) total += m.duration();
  const double hold = 0.5, limit = 2.0 * total + 10.0;
  double idle = 0.0;
  // Extra trace columns: distance and angle from the reference pose, and the command scale.
  auto extras = [&arm] {
    const Eigen::Isometry3d T = arm.tipPose(), R = arm.referencePose();
    return std::vector<std::string>{traceNumber((R.translation() - T.translation()).norm()),
                                    traceNumber(Eigen::AngleAxisd(R.linear().transpose() * T.linear()).angle()),
                                    traceNumber(arm.lastScale())};
  };
  while (idle < hold) {
    if (trace) trace->write(arm.traceRow(), extras());
    arm.tick();
    if (!arm.busy()) idle += arm.def().control_dt;
    if (arm.time() > limit) return reportError("motion did not finish within " + std::to_string(limit) + " s");
  }
  if (trace) {
    trace->write(arm.traceRow(), extras());
    if (Status s = trace->close()) return reportError(s->message);
  }
  if (arm.stopReason()) return reportError("motion stopped early: " + *arm.stopReason());
  const Eigen::Vector3d p = arm.tipPose().translation();
  std::printf("%s done in %.2f s of simulated time (", scoop ? "scoop" : "regroup", arm.time());
  for (size_t i = 0; i < motions.size(); ++i)
    std::printf("%s%s %.2f s", i ? ", " : "", motions[i].state.c_str(), motions[i].duration());
  std::printf("); %s tip at (%.4f, %.4f, %.4f) m\n", arm.tool().c_str(), p.x(), p.y(), p.z());
  return kExitOk;
}

}  // namespace feedsim::cli
