// feedsim plot headings [SCENE.lua] --svg FILE (docs/motion.md §3.4): which scoop headings the
// arm can plan from home, at start points over the plate (its centre and rings about it), as a
// polar rose at each point: the straight approach, through another configuration, or refused.
// Planning only (planScoop checks the approach, the scoop and the lift whole), so it is quick and
// deterministic: the same scene, the same bytes.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/common.hpp"
#include "cli/svg.hpp"
#include "commands/commands.hpp"
#include "commands/plot_output.hpp"
#include "feedsim/controller.hpp"
#include "feedsim/feeding_motions.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "plot headings", "[SCENE.lua] --svg FILE.svg [options]",
    "Draws which scoop headings the arm can plan from its home pose, at start points over the plate:\n"
    "its centre and --spokes points on each ring of --rings (m from the centre), each a polar rose of\n"
    "headings every --step degrees about world z: green the straight approach, blue through another\n"
    "configuration of the arm (docs/motion.md §3.4), grey refused. The start points are the spoon\n"
    "tip's, the scoop depth plus 3 mm above the plate centre (as `feedsim motion --scoop`). Prints\n"
    "the same as a table. Planning only: nothing is simulated.",
    {{"svg", "FILE.svg", "where to write the map"},
     {"step", "DEG", "heading step (default 15; 360 divided by it a whole number)"},
     {"rings", "R,...", "ring radii about the plate centre (m; default 0.04,0.08)"},
     {"spokes", "N", "points on each ring (default 8)"},
     {"allow-io", "", "trusted scene: the files it names (URDF, meshes) from anywhere"}},
    0, 1};

enum class Way { Straight, Other, Refused };

struct StartPoint {
  Eigen::Vector3d at;
  std::vector<Way> ways;  // one per heading
};

const char* wayColour(Way w) { return w == Way::Straight ? "#2ca02c" : w == Way::Other ? "#1f77b4" : "#dddddd"; }
char wayLetter(Way w) { return w == Way::Straight ? 'S' : w == Way::Other ? 'J' : '.'; }

std::string mapSvg(const std::vector<StartPoint>& points, const Eigen::Vector3d& centre, double plate_radius, double step_deg,
                   double rose_radius, const Eigen::Vector3d& base, const Eigen::Vector3d& mouth) {
  constexpr double kW = 640, kH = 740, kTop = 60;
  const double extent = plate_radius + 0.03;            // m from the centre to the map's edge
  const double scale = (kW - 40) / (2.0 * extent);      // px per m
  // Top view: world x to the right, world y up.
  auto px = [&](const Eigen::Vector3d& p) {
    return std::pair<double, double>{kW / 2 + scale * (p.x() - centre.x()), kTop + (kW - 40) / 2 + 20 - scale * (p.y() - centre.y())};
  };
  Svg svg(kW, kH);
  svg.text(kW / 2, 24, "scoop headings the arm can plan from home, by start point", {15.0, "middle", 0.0, "black"});
  svg.text(kW / 2, 44, "plate inner radius " + std::to_string(static_cast<int>(std::lround(plate_radius * 1000))) +
                           " mm; heading about world z, x to the right, y up", {11.0, "middle", 0.0, "#444444"});
  const auto [cx, cy] = px(centre);
  svg.circle(cx, cy, scale * plate_radius, {"#888888", "none", 1.5, "", "", 1.0});
  // Which way the arm's base and the user are.
  auto arrow = [&](const Eigen::Vector3d& to, const std::string& label) {
    Eigen::Vector3d d = to - centre;
    d.z() = 0.0;
    if (d.norm() < 1e-9) return;
    d.normalize();
    const auto [x0, y0] = px(centre + d * (plate_radius + 0.004));
    const auto [x1, y1] = px(centre + d * (plate_radius + 0.022));
    svg.line(x0, y0, x1, y1, {"#555555", "none", 2.0, "", "", 1.0});
    const auto [xt, yt] = px(centre + d * (plate_radius + 0.027));
    svg.text(xt, yt + 4, label, {11.0, "middle", 0.0, "#555555"});
  };
  arrow(base, "arm base");
  arrow(mouth, "mouth");
  const double half = 0.5 * step_deg * M_PI / 180.0;
  for (const StartPoint& p : points) {
    const auto [x, y] = px(p.at);
    const double r = scale * rose_radius;
    for (size_t k = 0; k < p.ways.size(); ++k) {
      const double h = -M_PI + static_cast<double>(k) * step_deg * M_PI / 180.0;
      std::vector<std::pair<double, double>> wedge{{x, y}};
      for (int i = 0; i <= 6; ++i) {
        const double a = h - half + 2.0 * half * i / 6.0;
        wedge.emplace_back(x + r * std::cos(a), y - r * std::sin(a));
      }
      wedge.emplace_back(x, y);
      svg.polyline(wedge, {"white", wayColour(p.ways[k]), 0.5, "", "", 1.0});
    }
    svg.circle(x, y, 1.5, {"black", "black", 1.0, "", "", 1.0});
  }
  // Legend.
  const double ly = kH - 18;
  const std::pair<Way, const char*> legend[] = {
      {Way::Straight, "the straight approach"}, {Way::Other, "through another configuration"}, {Way::Refused, "refused"}};
  double lx = 40;
  for (const auto& [w, text] : legend) {
    svg.rect(lx, ly - 10, 14, 14, {"#666666", wayColour(w), 0.5, "", "", 1.0});
    svg.text(lx + 20, ly + 2, text, {12.0, "start", 0.0, "black"});
    lx += 200;
  }
  return svg.str();
}

}  // namespace

int cmdPlotHeadings(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  const std::vector<std::string> inputs = args.positional;
  if (auto stop = preparePlot("plot headings", args, inputs)) return *stop;
  double step = 15.0;
  if (args.has("step")) {
    auto s = parseNumberList("step", args.get("step"));
    if (!s) return reportError(s.error().message);
    if (s->size() != 1 || !(s->front() >= 1.0 && s->front() <= 90.0) || std::abs(360.0 / s->front() - std::round(360.0 / s->front())) > 1e-9)
      return reportError("--step: expected one number of degrees in [1, 90] that 360 is a whole multiple of (got '" + args.get("step") + "')");
    step = s->front();
  }
  std::vector<double> rings{0.04, 0.08};
  if (args.has("rings")) {
    auto r = parseNumberList("rings", args.get("rings"));
    if (!r) return reportError(r.error().message);
    for (double v : r.value())
      if (!(v > 0.0 && v < 0.5)) return reportError("--rings: each radius in (0, 0.5) m (got " + std::to_string(v) + ")");
    rings = r.value();
  }
  int spokes = 8;
  if (args.has("spokes")) {
    auto n = parseWholeNumber("spokes", args.get("spokes"), 1, 64);
    if (!n) return reportError(n.error().message);
    spokes = n.value();
  }
  auto loaded = loadScene(args.positional.empty() ? "" : args.positional[0], {}, args.has("allow-io"));
  if (!loaded) return reportError(loaded.error().message);
  LoadedScene& L = *loaded.value();
  const SceneDef& sd = L.scene.def;
  ArmController arm(*L.world, L.bodies.robot, L.scene.arm, sd.arm.mount.transform(), controllerDef(sd));
  ScoopPlan defaults;
  defaults.scoop = scoopDef(sd);  // the scene's curve
  const Eigen::Vector3d centre = sd.plate.pose.xyz + Eigen::Vector3d(0, 0, defaults.scoop.depth + 0.003);
  std::vector<StartPoint> points{{centre, {}}};
  for (double r : rings)
    for (int k = 0; k < spokes; ++k) {
      const double a = 2.0 * M_PI * k / spokes;
      points.push_back({centre + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), {}});
    }
  const int headings = static_cast<int>(std::lround(360.0 / step));
  int straight = 0, other = 0;
  for (StartPoint& p : points) {
    for (int k = 0; k < headings; ++k) {
      const double h = (-180.0 + k * step) * M_PI / 180.0;
      ScoopPlan plan = defaults;
      plan.at = p.at;
      plan.heading = Eigen::Vector3d(std::cos(h), std::sin(h), 0.0);
      const auto motions = planScoop(arm, plan);  // from home: the arm has not moved
      Way w = Way::Refused;
      if (motions) {
        int approaches = 0;
        for (const motion::Motion& m : motions.value()) approaches += m.state == "approach";
        w = approaches > 1 ? Way::Other : Way::Straight;
      }
      straight += w == Way::Straight;
      other += w == Way::Other;
      p.ways.push_back(w);
    }
  }
  std::printf("scoop headings from home (S the straight approach, J through another configuration, . refused), -180 to %g deg by %g:\n",
              180.0 - step, step);
  for (const StartPoint& p : points) {
    std::string row;
    for (Way w : p.ways) row += wayLetter(w);
    std::printf("  (%.3f, %.3f) %s\n", p.at.x(), p.at.y(), row.c_str());
  }
  const size_t total = points.size() * static_cast<size_t>(headings);
  const std::string note = std::to_string(straight) + " straight, " + std::to_string(other) + " through another configuration, " +
                           std::to_string(total - straight - other) + " refused of " + std::to_string(total) + " (" +
                           std::to_string(points.size()) + " points x " + std::to_string(headings) + " headings)";
  const double rose = 0.45 * std::min(rings.empty() ? 0.04 : rings.front(), rings.size() > 1 ? rings[1] - rings[0] : 0.04);
  return writePlot(args, mapSvg(points, centre, sd.plate.shape.inner_radius, step, rose, sd.arm.mount.xyz, sd.mouthPose().translation()), note);
}

}  // namespace feedsim::cli
