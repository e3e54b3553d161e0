// feedsim plot scoop --svg FILE.svg [--trace FILE.csv]: the paper's Fig. 1 (the eq. 9 scoop
// polynomial y(z), in cm) as SVG, optionally with an executed trace overlaid in the scoop's start
// frame C, and the trace's largest deviation from y(z) printed in mm.
//
// Frame C of a scoop (a maximal run of consecutive `scoop` rows): origin at the tip position of
// its first row, z = that row's tool z axis projected on the horizontal plane, y = world up,
// x = y × z. A point p_world is plotted at (z_C, y_C) of p_C = R_world_C^T (p_world - origin).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Geometry>

#include "cli/common.hpp"
#include "cli/svg.hpp"
#include "commands/commands.hpp"
#include "feedsim/atomic_file.hpp"
#include "feedsim/trajectory.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "plot", "KIND --svg FILE.svg [--trace FILE.csv]",
    "Writes a plot as SVG. KIND is 'scoop' or 'sweep' (a sweep's heat map: `feedsim plot sweep --help`).\n"
    "'scoop': the eq. (9) scoop polynomial y(z) for z in [0, 2] cm\n"
    "(the paper's Fig. 1), with the point where the utensil is horizontal marked. With --trace, the\n"
    "trace's scoop rows (and the lift after them, dashed) are drawn in the scoop's start frame C:\n"
    "origin at the first scoop row's tip, z = its tool z axis made horizontal, y = world up; and\n"
    "the largest |y_C - y(z_C)| over the scoop rows is printed in mm.",
    {{"svg", "FILE.svg", "where to write the plot"},
     {"trace", "FILE.csv", "executed trace to overlay (columns by name: state, tip_x..tip_z, tip_qx..tip_qw)"}},
    1, 1};

constexpr const char* kKinds = "scoop, sweep";
constexpr const char* kStateScoop = "scoop";
constexpr const char* kStateLift = "lift";

// --- Trace ------------------------------------------------------------------------------------

struct TracePoint {
  int line = 0;           // line in the file (1-based)
  std::string state;
  Eigen::Vector3d p;      // tip position, world (m)
  Eigen::Quaterniond q;   // tip orientation, world
};

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(trim(item));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Result<double> parseNumber(const std::string& file, int line, const std::string& column, const std::string& text) {
  const char* b = text.c_str();
  char* e = nullptr;
  errno = 0;
  const double v = std::strtod(b, &e);
  if (text.empty() || e == b || *e != '\0' || errno == ERANGE || !std::isfinite(v))
    return fail(file, line, "column '" + column + "': '" + text + "' is not a number");
  return v;
}

// Reads the rows of a trace CSV: the columns are found by name in the header row.
Result<std::vector<TracePoint>> readTrace(const std::string& path) {
  std::ifstream in(path);
  if (!in) return fail(path, "cannot open the trace file");
  std::string text;
  int line_no = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, text)) {
    ++line_no;
    if (!trim(text).empty()) header = splitCsv(text);
  }
  if (header.empty()) return fail(path, "empty trace: no header row");
  const int header_line = line_no;

  const char* needed[] = {"state", "tip_x", "tip_y", "tip_z", "tip_qx", "tip_qy", "tip_qz", "tip_qw"};
  std::map<std::string, size_t> col;
  for (const char* name : needed) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) return fail(path, header_line, std::string("missing column '") + name + "' in the header");
    col[name] = static_cast<size_t>(it - header.begin());
  }

  std::vector<TracePoint> rows;
  while (std::getline(in, text)) {
    ++line_no;
    if (trim(text).empty()) continue;
    const std::vector<std::string> f = splitCsv(text);
    if (f.size() < header.size())
      return fail(path, line_no, std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
    double v[7];
    for (int k = 0; k < 7; ++k) {
      const std::string name = needed[k + 1];
      auto x = parseNumber(path, line_no, name, f[col[name]]);
      if (!x) return x.error();
      v[k] = *x;
    }
    TracePoint r;
    r.line = line_no;
    r.state = f[col["state"]];
    r.p = Eigen::Vector3d(v[0], v[1], v[2]);
    r.q = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);  // (w, x, y, z)
    if (r.q.norm() < 1e-9) return fail(path, line_no, "tip quaternion (tip_qx..tip_qw) has zero norm");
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

// A 1, 2 or 5 times 10^k step giving about `n` intervals over `span`.
double niceStep(double span, int n) {
  const double raw = span / n, mag = std::pow(10.0, std::floor(std::log10(raw))), r = raw / mag;
  return (r < 1.5 ? 1.0 : r < 3.0 ? 2.0 : r < 7.0 ? 5.0 : 10.0) * mag;
}

std::string tickLabel(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 0.5 * step * 1e-6 ? 0.0 : v);
  return buf;
}

struct Axis {
  double lo, hi, step;
  double px0, px1;  // pixel positions of lo and hi
  double map(double v) const { return px0 + (v - lo) / (hi - lo) * (px1 - px0); }
};

// Range [lo, hi] padded by 5 % each side, with a nice tick step.
Axis makeAxis(double lo, double hi, double px0, double px1, int ticks) {
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad, niceStep(hi - lo, ticks), px0, px1};
}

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
  const Axis ax = makeAxis(zlo, zhi, left, W - right, 8), ay = makeAxis(ylo, yhi, H - bottom, top, 6);

  Svg svg(W, H);
  svg.clipRect("plot-area", left, top, W - left - right, H - top - bottom);
  svg.rect(0, 0, W, H, {"none", "white", 0.0, "", ""});
  const SvgStyle grid{"#e3e3e3", "none", 1.0, "", ""}, tick{"black", "none", 1.0, "", ""};
  const SvgText label{11.0, "middle", 0.0, "black"};
  for (double v = std::ceil(ax.lo / ax.step - 1e-9) * ax.step; v <= ax.hi + 1e-9 * ax.step; v += ax.step) {
    const double x = ax.map(v);
    svg.line(x, top, x, H - bottom, grid);
    svg.line(x, H - bottom, x, H - bottom + 5, tick);
    svg.text(x, H - bottom + 18, tickLabel(v, ax.step), label);
  }
  SvgText ylabel = label;
  ylabel.anchor = "end";
  for (double v = std::ceil(ay.lo / ay.step - 1e-9) * ay.step; v <= ay.hi + 1e-9 * ay.step; v += ay.step) {
    const double y = ay.map(v);
    svg.line(left, y, W - right, y, grid);
    svg.line(left - 5, y, left, y, tick);
    svg.text(left - 8, y + 4, tickLabel(v, ay.step), ylabel);
  }
  svg.rect(left, top, W - left - right, H - top - bottom, tick);
  svg.text(0.5 * (left + W - right), H - 20, "z (cm)", {13.0, "middle", 0.0, "black"});
  svg.text(24, 0.5 * (top + H - bottom), "y (cm)", {13.0, "middle", -90.0, "black"});
  svg.text(0.5 * W, 28, "Fig. 1: scooping trajectory, eq. (9): y(z) = -0.025 z^3 + 0.225 z^2 - 0.6 z (cm)",
           {15.0, "middle", 0.0, "black"});

  auto toPx = [&](const std::vector<std::pair<double, double>>& pts) {
    std::vector<std::pair<double, double>> px;
    for (const auto& [z, y] : pts) px.emplace_back(ax.map(z), ay.map(y));
    return px;
  };
  svg.polyline(toPx(curve_cm), kCurveStyle);
  for (const Scoop& s : trace) {
    std::vector<std::pair<double, double>> sc, li;
    for (const Eigen::Vector2d& p : s.scoop) sc.emplace_back(p.x() * cm, p.y() * cm);
    if (!s.lift.empty()) li.push_back(sc.back());
    for (const Eigen::Vector2d& p : s.lift) li.emplace_back(p.x() * cm, p.y() * cm);
    svg.polyline(toPx(sc), kScoopStyle);
    if (!li.empty()) svg.polyline(toPx(li), kLiftStyle);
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
  struct Entry { const SvgStyle* style; const char* text; };
  std::vector<Entry> legend{{&kCurveStyle, "eq. (9) y(z)"}};
  if (!trace.empty()) legend.push_back({&kScoopStyle, "trace: scoop"});
  bool any_lift = false;
  for (const Scoop& s : trace) any_lift = any_lift || !s.lift.empty();
  if (any_lift) legend.push_back({&kLiftStyle, "trace: lift"});
  double ly = top + 18;
  svg.rect(W - right - 158, top + 6, 150, 16.0 * static_cast<double>(legend.size()) + 4, {"#bbbbbb", "white", 0.8, "", ""});
  for (const Entry& e : legend) {
    SvgStyle st = *e.style;
    st.clip.clear();
    svg.line(W - right - 150, ly - 4, W - right - 120, ly - 4, st);
    svg.text(W - right - 114, ly, e.text, {11.0, "start", 0.0, "black"});
    ly += 16;
  }
  return svg.str();
}

}  // namespace

int cmdPlot(int argc, const char* const* argv, int first) {
  if (first < argc && std::string(argv[first]) == "sweep") return cmdPlotSweep(argc, argv, first + 1);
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
  if (Status s = writeFileAtomically(out, plotSvg(curve, trace), "the SVG file")) return reportError(s->message);
  std::printf("wrote %s\n", out.c_str());
  if (args.has("trace")) {
    std::printf("trace: %zu scoop rows%s, max deviation from y(z) %.3f mm\n", rows,
                trace.size() > 1 ? (" (" + std::to_string(trace.size()) + " scoops)").c_str() : "", max_dev * 1000.0);
  }
  return kExitOk;
}

}  // namespace feedsim::cli
