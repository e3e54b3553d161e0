// feedsim plot sweep SUMMARY.json --x FIELD --y FIELD --value METRIC --svg FILE (docs/sweeps.md §5):
// a heat map of one metric of a sweep's configurations over two of its fields; a vector field's
// component as FIELD[i] (1-based). Cells are the distinct values of each field (or --bins equal
// bins); configurations falling in one cell are averaged. Same summary -> same bytes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli/common.hpp"
#include "cli/svg.hpp"
#include "commands/commands.hpp"
#include "feedsim/atomic_file.hpp"
#include "feedsim/number_text.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "plot sweep", "SUMMARY.json --x FIELD --y FIELD --value METRIC --svg FILE.svg [options]",
    "Draws a heat map of METRIC (a metric of summary.json, its mean unless --stat says lo or hi; or 'ok',\n"
    "the share of configurations whose every run was ok) over two fields of the sweep. A vector\n"
    "field's component is FIELD[i], 1-based: --x plate.pose.xyz[1]. Configurations in one cell (other\n"
    "fields varying) are averaged; the cell shows the value and, in brackets, how many there are.",
    {{"x", "FIELD", "the field across (a setting's name, FIELD[i] for a component)"},
     {"y", "FIELD", "the field up"},
     {"value", "METRIC", "the metric to colour the cells by, or 'ok'"},
     {"stat", "mean|lo|hi", "which of the metric's interval (default mean)"},
     {"bins", "N", "N equal bins per axis instead of one cell per distinct value (random samples)"},
     {"svg", "FILE.svg", "where to write the heat map"}},
    1, 1};

// A field selector: the name, and the 1-based component or 0 for the whole value.
struct Selector {
  std::string field;
  size_t component = 0;
  std::string text;
};

Result<Selector> selector(const std::string& option, const std::string& text) {
  Selector s{text, 0, text};
  const size_t open = text.find('[');
  if (open == std::string::npos) return s;
  char* end = nullptr;
  const long i = std::strtol(text.c_str() + open + 1, &end, 10);
  if (text.back() != ']' || end != text.c_str() + text.size() - 1 || i < 1)
    return Error{"--" + option + " " + text + ": expected FIELD or FIELD[i] with i = 1, 2, ..."};
  s.field = text.substr(0, open);
  s.component = static_cast<size_t>(i);
  return s;
}

// The number a configuration has for `s`, or an error naming the summary and the field.
Result<double> coordinate(const nlohmann::json& fields, const Selector& s, const std::string& file, size_t index) {
  const std::string where = file + ": configurations[" + std::to_string(index + 1) + "]: ";
  if (!fields.contains(s.field)) return Error{where + "no field '" + s.field + "' (it does not vary in this sweep?)"};
  const nlohmann::json& v = fields.at(s.field);
  if (s.component == 0) {
    if (!v.is_number()) return Error{where + "'" + s.field + "' is not a number: choose a component, e.g. " + s.field + "[1]"};
    return v.get<double>();
  }
  if (!v.is_array() || s.component > v.size() || !v.at(s.component - 1).is_number())
    return Error{where + "'" + s.text + "': the field has no such number component"};
  return v.at(s.component - 1).get<double>();
}

// Cell edges: one per distinct value, or `bins` equal bins over the range.
struct Axis {
  std::vector<double> values;  // distinct values (bins == 0)
  int bins = 0;
  double lo = 0.0, hi = 0.0;
  size_t cells() const { return bins > 0 ? static_cast<size_t>(bins) : values.size(); }
  size_t cell(double v) const {
    if (bins == 0) return static_cast<size_t>(std::lower_bound(values.begin(), values.end(), v) - values.begin());
    if (hi <= lo) return 0;
    return std::min(static_cast<size_t>(bins - 1), static_cast<size_t>((v - lo) / (hi - lo) * bins));
  }
  std::string label(size_t i) const {
    if (bins == 0) return shortestNumber(std::round(values[i] * 1e4) / 1e4);
    const double w = (hi - lo) / bins;
    return shortestNumber(std::round((lo + w * (static_cast<double>(i) + 0.5)) * 1e4) / 1e4);
  }
};

Axis axis(std::vector<double> v, int bins) {
  Axis a;
  a.bins = bins;
  std::sort(v.begin(), v.end());
  a.lo = v.front();
  a.hi = v.back();
  v.erase(std::unique(v.begin(), v.end()), v.end());
  a.values = v;
  return a;
}

// A colour from the sequential scale (light yellow -> dark blue) at t in [0, 1].
std::string colour(double t) {
  static const double stops[5][3] = {{255, 255, 204}, {161, 218, 180}, {65, 182, 196}, {44, 127, 184}, {37, 52, 148}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[8];
  int c[3];
  for (int k = 0; k < 3; ++k) c[k] = static_cast<int>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

std::string shown(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::abs(v) >= 100 ? "%.0f" : std::abs(v) >= 1 ? "%.2f" : "%.3f", v);
  return buf;
}

std::string heatMap(const Axis& ax, const Axis& ay, const std::vector<std::vector<std::pair<double, int>>>& cells, const std::string& xname,
                    const std::string& yname, const std::string& title) {
  const double cw = 64, ch = 36, left = 90, top = 40, right = 110, bottom = 60;
  const double W = left + cw * ax.cells() + right, H = top + ch * ay.cells() + bottom;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& col : cells)
    for (const auto& [v, n] : col)
      if (n > 0) lo = std::min(lo, v), hi = std::max(hi, v);
  Svg svg(W, H);
  svg.rect(0, 0, W, H, {"none", "white", 0.0, "", ""});
  const SvgText centred{11.0, "middle", 0.0, "black"}, small{9.0, "middle", 0.0, "black"};
  svg.text(W / 2, 22, title, {13.0, "middle", 0.0, "black"});
  for (size_t i = 0; i < ax.cells(); ++i)
    for (size_t j = 0; j < ay.cells(); ++j) {
      const double x = left + cw * i, y = top + ch * (ay.cells() - 1 - j);
      const auto& [v, n] = cells[i][j];
      if (n == 0) {
        svg.rect(x, y, cw, ch, {"white", "#eeeeee", 1.0, "", ""});
        continue;
      }
      const double t = hi > lo ? (v - lo) / (hi - lo) : 0.5;
      svg.rect(x, y, cw, ch, {"white", colour(t), 1.0, "", ""});
      SvgText label = centred;
      label.fill = t > 0.6 ? "white" : "black";
      svg.text(x + cw / 2, y + ch / 2 + (n > 1 ? 0 : 4), shown(v), label);
      if (n > 1) {
        SvgText count = small;
        count.fill = label.fill;
        svg.text(x + cw / 2, y + ch / 2 + 12, "(" + std::to_string(n) + ")", count);
      }
    }
  for (size_t i = 0; i < ax.cells(); ++i) svg.text(left + cw * (i + 0.5), top + ch * ay.cells() + 16, ax.label(i), centred);
  for (size_t j = 0; j < ay.cells(); ++j) svg.text(left - 6, top + ch * (ay.cells() - 1 - j) + ch / 2 + 4, ay.label(j), {11.0, "end", 0.0, "black"});
  svg.text(left + cw * ax.cells() / 2, H - 18, xname, centred);
  svg.text(20, top + ch * ay.cells() / 2, yname, {11.0, "middle", -90.0, "black"});
  // The colour bar: lo at the bottom, hi at the top.
  const double bx = left + cw * ax.cells() + 30, bh = ch * ay.cells();
  for (int k = 0; k < 20; ++k) svg.rect(bx, top + bh * (19 - k) / 20.0, 16, bh / 20.0, {"none", colour((k + 0.5) / 20.0), 0.0, "", ""});
  svg.rect(bx, top, 16, bh, {"black", "none", 1.0, "", ""});
  if (std::isfinite(lo)) {
    svg.text(bx + 20, top + 10, shown(hi), {10.0, "start", 0.0, "black"});
    svg.text(bx + 20, top + bh, shown(lo), {10.0, "start", 0.0, "black"});
  }
  return svg.str();
}

}  // namespace

int cmdPlotSweep(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  for (const char* o : {"x", "y", "value", "svg"})
    if (!args.has(o) || args.get(o).empty()) {
      std::fprintf(stderr, "feedsim plot sweep: missing --%s (see 'feedsim plot sweep --help')\n", o);
      return kExitUsage;
    }
  const std::string stat = args.get("stat", "mean");
  if (stat != "mean" && stat != "lo" && stat != "hi") return reportError("--stat: expected mean, lo or hi (got '" + stat + "')");
  int bins = 0;
  if (args.has("bins")) {
    auto b = parseWholeNumber("bins", args.get("bins"), 1, 100);
    if (!b) return reportError(b.error().message);
    bins = b.value();
  }
  auto sx = selector("x", args.get("x"));
  if (!sx) return reportError(sx.error().message);
  auto sy = selector("y", args.get("y"));
  if (!sy) return reportError(sy.error().message);
  const std::string file = args.positional[0], metric = args.get("value");
  nlohmann::json summary;
  {
    std::ifstream in(file, std::ios::binary);
    if (!in) return reportError(file + ": cannot open the sweep summary");
    try {
      summary = nlohmann::json::parse(in);
      if (!summary.at("configurations").is_array()) throw std::runtime_error("configurations is not a list");
    } catch (const std::exception& e) {
      return reportError(file + ": not a sweep summary (feedsim sweep's summary.json): " + e.what());
    }
  }
  struct Point {
    double x, y, v;
  };
  std::vector<Point> points;
  const auto& configs = summary.at("configurations");
  for (size_t i = 0; i < configs.size(); ++i) {
    const auto& c = configs.at(i);
    if (!c.contains("fields") || !c.at("fields").is_object()) return reportError(file + ": configurations[" + std::to_string(i + 1) + "]: no fields");
    auto x = coordinate(c.at("fields"), sx.value(), file, i);
    if (!x) return reportError(x.error().message);
    auto y = coordinate(c.at("fields"), sy.value(), file, i);
    if (!y) return reportError(y.error().message);
    double v = NAN;
    if (metric == "ok") {
      v = c.value("ok", false) ? 1.0 : 0.0;
    } else {
      if (!c.contains(metric) || !c.at(metric).is_object())
        return reportError(file + ": no metric '" + metric + "' (metrics: " + summary.value("metrics", nlohmann::json::array()).dump() + ", or ok)");
      const auto& m = c.at(metric).at(stat);
      if (m.is_null()) continue;  // no value (a run without food)
      v = m.get<double>();
    }
    points.push_back({x.value(), y.value(), v});
  }
  if (points.empty()) return reportError(file + ": no configuration has a value of '" + metric + "'");
  std::vector<double> xs, ys;
  for (const Point& p : points) xs.push_back(p.x), ys.push_back(p.y);
  const Axis ax = axis(xs, bins), ay = axis(ys, bins);
  if (ax.cells() > 60 || ay.cells() > 60)
    return reportError("--x/--y: more than 60 distinct values (a random sample?): give --bins N");
  std::vector<std::vector<std::pair<double, int>>> cells(ax.cells(), std::vector<std::pair<double, int>>(ay.cells(), {0.0, 0}));
  for (const Point& p : points) {
    auto& [sum, n] = cells[ax.cell(p.x)][ay.cell(p.y)];
    sum += p.v;
    ++n;
  }
  for (auto& col : cells)
    for (auto& [sum, n] : col)
      if (n > 0) sum /= n;
  const std::string title = (metric == "ok" ? std::string("share of configurations ok") : metric + (stat == "mean" ? "" : " (" + stat + ")"));
  if (Status s = writeFileAtomically(args.get("svg"), heatMap(ax, ay, cells, sx->text, sy->text, title), "the heat map"); !s.ok())
    return reportError(s.error().message);
  std::printf("wrote %s (%zu x %zu cells, %zu configurations)\n", args.get("svg").c_str(), ax.cells(), ay.cells(), points.size());
  return kExitOk;
}

}  // namespace feedsim::cli
