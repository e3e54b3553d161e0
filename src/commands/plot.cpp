// feedsim plot scoop --svg FILE.svg [--trace FILE.csv]: the paper's Fig. 1 (the eq. 9 scoop
// polynomial y(z), in cm) as SVG, optionally with an executed trace overlaid in the scoop's start
// frame C, and the trace's largest deviation from y(z) printed in mm.
//
// Frame C of a scoop (a maximal run of consecutive `scoop` rows): origin at the tip position of
// its first row, z = that row's tool z axis projected on the horizontal plane, y = world up,
// x = y × z. A point p_world is plotted at (z_C, y_C) of p_C = R_world_C^T (p_world - origin).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>

#include <Eigen/Geometry>

#include "cli/chart.hpp"
#include "cli/common.hpp"
#include "cli/csv_table.hpp"
#include "cli/svg.hpp"
#include "commands/commands.hpp"
#include "feedsim/atomic_file.hpp"
#include "feedsim/trajectory.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "plot", "KIND --svg FILE.svg [--trace FILE.csv]",
    "Writes a plot as SVG. KIND is 'scoop' (below), 'sweep' (a sweep's heat map), 'headings' (the scoop\n"
    "headings the arm can plan over the plate), or, from run reports,\n"
    "traces and table1.json (docs/plots.md), 'bites', 'food', 'forces', 'joints' or 'table1'; each has\n"
    "its own --help: `feedsim plot bites --help`.\n"
    "'scoop': the eq. (9) scoop polynomial y(z) for z in [0, 2] cm\n"
    "(the paper's Fig. 1), with the point where the utensil is horizontal marked. With --trace, the\n"
    "trace's scoop rows (and the lift after them, dashed) are drawn in the scoop's start frame C:\n"
    "origin at the first scoop row's tip, z = its tool z axis made horizontal, y = world up; and\n"
    "the largest |y_C - y(z_C)| over the scoop rows is printed in mm.",
    {{"svg", "FILE.svg", "where to write the plot"},
     {"trace", "FILE.csv", "executed trace to overlay (columns by name: state, tip_x..tip_z, tip_qx..tip_qw)"}},
    1, 1};

constexpr const char* kKinds = "scoop, sweep, bites, food, forces, joints, table1, headings";
constexpr const char* kStateScoop = "scoop";
constexpr const char* kStateLift = "lift";

// --- Trace ------------------------------------------------------------------------------------

struct TracePoint {
  int line = 0;           // line in the file (1-based)
  std::string state;
  Eigen::Vector3d p;      // tip position, world (m)
  Eigen::Quaterniond q;   // tip orientation, world
};

// Reads the rows of a trace CSV: the columns are found by name in the header row.
Result<std::vector<TracePoint>> readTrace(const std::string& path) {
  auto table = CsvTable::read(path);
  if (!table) return table.error();
  const CsvTable& t = table.value();
  const char* needed[] = {"state", "tip_x", "tip_y", "tip_z", "tip_qx", "tip_qy", "tip_qz", "tip_qw"};
  size_t col[8];
  for (int k = 0; k < 8; ++k) {
    auto c = t.column(needed[k]);
    if (!c) return c.error();
    col[k] = *c;
  }
  std::vector<TracePoint> rows;
  for (size_t i = 0; i < t.rows(); ++i) {
    double v[7];
    for (int k = 0; k < 7; ++k) {
      auto x = t.number(i, col[k + 1]);
      if (!x) return x.error();
      v[k] = *x;
    }
    TracePoint r;
    r.line = t.line(i);
    r.state = t.text(i, col[0]);
    r.p = Eigen::Vector3d(v[0], v[1], v[2]);
    r.q = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);  // (w, x, y, z)
    if (r.q.norm() < 1e-9) return fail(path, r.line, "tip quaternion (tip_qx..tip_qw) has zero norm");
    r.q.normalize();
    rows.push_back(r);
  }
  return rows;
}

// One scoop of the trace in its own start frame C: (z_C, y_C) in m.
struct Scoop {
  std::vector<Eigen::Vector2d> scoop, lift;
};

// The start frame C of a scoop whose first row is `r`, as T_world_C.
Result<Eigen::Isometry3d> startFrame(const std::string& path, const TracePoint& r) {
  Eigen::Vector3d z = r.q * Eigen::Vector3d::UnitZ();
  z.z() = 0.0;
  if (z.norm() < 1e-9)
    return fail(path, r.line, "the tool's z axis is vertical at the first scoop row: the scoop has no heading");
  z.normalize();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ(), x = y.cross(z);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, y, z;
  T.translation() = r.p;
  return T;
}

// Splits the trace into scoops: each maximal run of `scoop` rows with the `lift` rows right after it.
Result<std::vector<Scoop>> scoops(const std::string& path, const std::vector<TracePoint>& rows) {
  std::vector<Scoop> out;
  Eigen::Isometry3d T_C_world = Eigen::Isometry3d::Identity();
  std::string prev;
  bool attached = false;  // the current row continues a scoop (scoop or lift after it)
  for (const TracePoint& r : rows) {
    if (r.state == kStateScoop) {
      if (prev != kStateScoop) {
        auto T = startFrame(path, r);
        if (!T) return T.error();
        T_C_world = T->inverse();
        out.emplace_back();
      }
      const Eigen::Vector3d p = T_C_world * r.p;
      out.back().scoop.emplace_back(p.z(), p.y());
      attached = true;
    } else if (r.state == kStateLift && attached) {
      const Eigen::Vector3d p = T_C_world * r.p;
      out.back().lift.emplace_back(p.z(), p.y());
    } else {
      attached = false;
    }
    prev = r.state;
  }
  if (out.empty()) {
    std::set<std::string> states;
    for (const TracePoint& r : rows) states.insert(r.state);
    std::string list;
    for (const std::string& s : states) list += (list.empty() ? "" : ", ") + s;
    return fail(path, std::string("no '") + kStateScoop + "' rows" + (list.empty() ? " (no data rows)" : " (states: " + list + ")"));
  }
  return out;
}

// --- Plot -------------------------------------------------------------------------------------

const SvgStyle kCurveStyle{"#1f5fbf", "none", 2.0, "", ""};
const SvgStyle kScoopStyle{"#d9480f", "none", 1.5, "", "plot-area"};
const SvgStyle kLiftStyle{"#2b8a3e", "none", 1.5, "6 4", "plot-area"};

std::string plotSvg(const motion::ToolCurve& curve, const std::vector<Scoop>& trace) {
  constexpr double W = 760, H = 460, left = 80, right = 30, top = 56, bottom = 64;
  constexpr double cm = 100.0;
  constexpr int kSamples = 400;

  // Ranges (cm): the curve and the scoop rows; lift rows may leave the area (clipped).
  double zlo = 0.0, zhi = curve.z_end * cm, ylo = 0.0, yhi = 0.0;
  std::vector<std::pair<double, double>> curve_cm;
  for (int k = 0; k <= kSamples; ++k) {
    const double z = curve.z_end * k / kSamples, y = curve.y.value(z);
    curve_cm.emplace_back(z * cm, y * cm);
    ylo = std::min(ylo, y * cm);
    yhi = std::max(yhi, y * cm);
  }
  for (const Scoop& s : trace)
    for (const Eigen::Vector2d& p : s.scoop) {
      zlo = std::min(zlo, p.x() * cm), zhi = std::max(zhi, p.x() * cm);
      ylo = std::min(ylo, p.y() * cm), yhi = std::max(yhi, p.y() * cm);
    }
  Svg svg(W, H);
  svg.rect(0, 0, W, H, {"none", "white", 0.0, "", ""});
  PanelDef def;
  def.left = left, def.top = top, def.width = W - left - right, def.height = H - top - bottom;
  def.x_lo = zlo, def.x_hi = zhi, def.y_lo = ylo, def.y_hi = yhi;
  def.x_label = "z (cm)", def.y_label = "y (cm)", def.clip = "plot-area";
  const Panel panel = drawPanel(svg, def);
  const Axis &ax = panel.x, &ay = panel.y;
  svg.text(0.5 * W, 28, "Fig. 1: scooping trajectory, eq. (9): y(z) = -0.025 z^3 + 0.225 z^2 - 0.6 z (cm)",
           {15.0, "middle", 0.0, "black"});

  svg.polyline(panel.toPx(curve_cm), kCurveStyle);
  for (const Scoop& s : trace) {
    std::vector<std::pair<double, double>> sc, li;
    for (const Eigen::Vector2d& p : s.scoop) sc.emplace_back(p.x() * cm, p.y() * cm);
    if (!s.lift.empty()) li.push_back(sc.back());
    for (const Eigen::Vector2d& p : s.lift) li.emplace_back(p.x() * cm, p.y() * cm);
    svg.polyline(panel.toPx(sc), kScoopStyle);
    if (!li.empty()) svg.polyline(panel.toPx(li), kLiftStyle);
  }

  // The end of the curve: dy/dz = 0, the utensil is horizontal and the scoop stops.
  const double ze = curve.z_end * cm, ye = curve.y.value(curve.z_end) * cm;
  const double mx = ax.map(ze), my = ay.map(ye);
  svg.line(mx - 3, my - 4, mx - 14, my - 44, {"#555555", "none", 0.8, "", ""});  // leader, clear of the curve
  svg.circle(mx, my, 4.5, {"black", "#f2c500", 1.0, "", ""});
  char mark[96];
  std::snprintf(mark, sizeof mark, "z = %.3g cm, y = %.3g cm", ze, ye);
  svg.text(mx - 16, my - 62, "utensil horizontal", {11.0, "end", 0.0, "black"});
  svg.text(mx - 16, my - 48, mark, {11.0, "end", 0.0, "black"});

  // Legend (top right inside the plot area).
  std::vector<LegendEntry> entries{{kCurveStyle, "eq. (9) y(z)"}};
  if (!trace.empty()) entries.push_back({kScoopStyle, "trace: scoop"});
  bool any_lift = false;
  for (const Scoop& s : trace) any_lift = any_lift || !s.lift.empty();
  if (any_lift) entries.push_back({kLiftStyle, "trace: lift"});
  drawLegend(svg, W - right - 8, top + 6, 150, entries);
  return svg.str();
}

}  // namespace

int cmdPlot(int argc, const char* const* argv, int first) {
  using Kind = int (*)(int, const char* const*, int);
  const std::pair<const char*, Kind> kinds[] = {{"sweep", cmdPlotSweep},   {"bites", cmdPlotBites},   {"food", cmdPlotFood},
                                                {"forces", cmdPlotForces}, {"joints", cmdPlotJoints}, {"table1", cmdPlotTable1},
                                                {"headings", cmdPlotHeadings}};
  for (const auto& [name, command] : kinds)
    if (first < argc && std::string(argv[first]) == name) return command(argc, argv, first + 1);
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  const std::string kind = args.positional[0];
  if (kind != "scoop") {
    std::cerr << "feedsim plot: unknown plot kind '" << kind << "' (kinds: " << kKinds
              << "; see 'feedsim plot --help')\n";
    return kExitUsage;
  }
  if (!args.has("svg") || args.get("svg").empty()) {
    std::cerr << "feedsim plot: missing --svg FILE.svg (see 'feedsim plot --help')\n";
    return kExitUsage;
  }

  const motion::ToolCurve curve = motion::scoopCurve();
  std::vector<Scoop> trace;
  size_t rows = 0;
  double max_dev = 0.0;  // m
  if (args.has("trace")) {
    const std::string path = args.get("trace");
    auto points = readTrace(path);
    if (!points) return reportError(points.error().message);
    auto found = scoops(path, points.value());
    if (!found) return reportError(found.error().message);
    trace = std::move(found.value());
    for (const Scoop& s : trace)
      for (const Eigen::Vector2d& p : s.scoop) {
        max_dev = std::max(max_dev, std::abs(p.y() - curve.y.value(p.x())));
        ++rows;
      }
  }

  const std::string out = args.get("svg");
  if (Status s = writeFileAtomically(out, plotSvg(curve, trace), "the SVG file"); !s.ok()) return reportError(s.error().message);
  std::printf("wrote %s\n", out.c_str());
  if (args.has("trace")) {
    std::printf("trace: %zu scoop rows%s, max deviation from y(z) %.3f mm\n", rows,
                trace.size() > 1 ? (" (" + std::to_string(trace.size()) + " scoops)").c_str() : "", max_dev * 1000.0);
  }
  return kExitOk;
}

}  // namespace feedsim::cli
