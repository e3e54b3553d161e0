// Table I from run reports (cli/table1.hpp).
#include "cli/table1.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace feedsim::cli {
namespace {

// The paper's Table I: maximum bites per minute.
constexpr double kHealthyLo = 5, kHealthyHi = 10;

Json numberOrNull(double x) { return std::isfinite(x) ? Json(x) : Json(); }

Json figureJson(const UserFigure& f) {
  Json per = Json::array();
  for (double v : f.per_user) per.push(numberOrNull(v));
  return Json::object().set("per_user", per).set("median", numberOrNull(f.median)).set("min", numberOrNull(f.min)).set("max", numberOrNull(f.max));
}

std::string formatted(const char* format, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// "median (min–max)", with " of N" when only N users have a value; "—" when none has.
std::string cell(const UserFigure& f, const char* format, double scale = 1.0) {
  if (!std::isfinite(f.median)) return "—";
  int finite = 0;
  for (double v : f.per_user) finite += std::isfinite(v) ? 1 : 0;
  return formatted(format, f.median * scale) + " (" + formatted(format, f.min * scale) + "–" + formatted(format, f.max * scale) + ")" +
         (finite < static_cast<int>(f.per_user.size()) ? " of " + std::to_string(finite) : "");
}

std::string range(double lo, double hi) { return formatted("%g", lo) + "–" + formatted("%g", hi); }

}  // namespace

const std::vector<std::string>& table1Segments() {
  static const std::vector<std::string> names = {"to_plate", "scoop", "to_mouth", "go_back", "to_bottom", "regroup", "user"};
  return names;
}

UserFigure userFigure(std::vector<double> per_user) {
  UserFigure f;
  f.per_user = per_user;
  std::vector<double> v;
  for (double x : per_user)
    if (std::isfinite(x)) v.push_back(x);
  if (v.empty()) {
    f.median = f.min = f.max = NAN;
    return f;
  }
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  f.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  f.min = v.front();
  f.max = v.back();
  return f;
}

Result<std::vector<Table1Condition>> table1Conditions(const std::vector<std::pair<std::string, RunReport>>& feeding,
                                                      const std::vector<std::pair<std::string, RunReport>>& manual) {
  std::vector<Table1Condition> out(3);
  const struct {
    const char *key, *name;
    double lo, hi;
  } kConditions[] = {{"feeding_no_regroup", "Feeding mode (excluding regrouping)", 5, 7},
                     {"feeding_with_regroup", "Feeding mode (including regrouping)", 3, 5},
                     {"manual", "JACO manual control", 0, 4}};
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].key = kConditions[i].key;
    out[i].name = kConditions[i].name;
    out[i].paper_lo = kConditions[i].lo;
    out[i].paper_hi = kConditions[i].hi;
  }
  struct Columns {
    std::vector<double> max, mean, time, ppb, spilled;
    std::map<std::string, std::vector<double>> segments;
  };
  Columns cols[3];
  auto add = [&](int c, const std::string& file, const RunReport& r, bool excluding) -> Status {
    if (!r.pace) return fail(file, "no 'pace' in the report (written by an older feedsim? run it again)");
    const RunReport::PaceFigures& p = *r.pace;
    Table1Condition& t = out[static_cast<size_t>(c)];
    t.users.push_back(r.seed);
    t.reports.push_back(file);
    Columns& k = cols[c];
    k.max.push_back(excluding ? p.max_per_min_excluding_regrouping : p.max_per_min);
    k.mean.push_back(excluding ? p.mean_per_min_excluding_regrouping : p.mean_per_min);
    k.time.push_back(excluding ? p.finish_s - p.regrouping_s : p.finish_s);  // NaN stays NaN
    k.ppb.push_back(p.bites > 0 ? p.particles / p.bites : NAN);
    k.spilled.push_back(r.food && r.food->initial > 0 ? static_cast<double>(r.food->spilled) / r.food->initial : NAN);
    // Per bite: the steps' seconds, and the rest of the meal (start to the last bite) as "user".
    double in_steps = 0.0;
    for (const std::string& name : table1Segments()) {
      if (name == "user") continue;
      const auto it = r.step_s.find(name);
      const double sec = it == r.step_s.end() ? 0.0 : it->second;
      const bool cut = excluding && (name == "go_back" || name == "to_bottom" || name == "regroup");
      if (!cut) in_steps += sec;
      k.segments[name].push_back(p.bites > 0 && !cut ? sec / p.bites : NAN);
    }
    const double span = p.bites > 0 && std::isfinite(p.mean_per_min) && p.mean_per_min > 0 ? 60.0 * p.bites / p.mean_per_min : NAN;
    const double rest = excluding ? span - p.regrouping_s : span;  // the cut timeline holds no Gather time
    k.segments["user"].push_back(p.bites > 0 ? std::max(0.0, rest - in_steps) / p.bites : NAN);
    return {};
  };
  for (const auto& [file, r] : feeding) {
    if (Status s = add(0, file, r, true); !s.ok()) return s.error();
    if (Status s = add(1, file, r, false); !s.ok()) return s.error();
  }
  for (const auto& [file, r] : manual)
    if (Status s = add(2, file, r, false); !s.ok()) return s.error();
  for (int c = 0; c < 3; ++c) {
    Table1Condition& t = out[static_cast<size_t>(c)];
    t.max_bites_per_min = userFigure(cols[c].max);
    t.mean_bites_per_min = userFigure(cols[c].mean);
    t.meal_time_s = userFigure(cols[c].time);
    t.particles_per_bite = userFigure(cols[c].ppb);
    t.spilled = userFigure(cols[c].spilled);
    for (const std::string& name : table1Segments()) t.segments.emplace_back(name, userFigure(cols[c].segments[name]));
  }
  return out;
}

Json table1ConditionsJson(const std::vector<Table1Condition>& conditions) {
  Json out = Json::object();
  for (const Table1Condition& c : conditions) {
    Json users = Json::array();
    for (std::uint64_t u : c.users) users.push(static_cast<double>(u));
    Json reports = Json::array();
    for (const std::string& r : c.reports) reports.push(r);
    out.set(c.key, Json::object()
                       .set("name", c.name)
                       .set("paper_max_bites_per_min", Json::array().push(c.paper_lo).push(c.paper_hi))
                       .set("users", users)
                       .set("max_bites_per_min", figureJson(c.max_bites_per_min))
                       .set("mean_bites_per_min", figureJson(c.mean_bites_per_min))
                       .set("meal_time_s", figureJson(c.meal_time_s))
                       .set("particles_per_bite", figureJson(c.particles_per_bite))
                       .set("spilled", figureJson(c.spilled))
                       .set("seconds_per_bite", [&] {
                         Json seg = Json::object();
                         for (const auto& [name, f] : c.segments) seg.set(name, figureJson(f));
                         return seg;
                       }())
                       .set("reports", reports));
  }
  return out;
}

std::string table1SegmentsMarkdown(const std::vector<Table1Condition>& conditions) {
  std::string s = "| condition |";
  for (const std::string& n : table1Segments()) s += " " + n + " |";
  s += " a bite |\n| --- |";
  for (size_t i = 0; i <= table1Segments().size(); ++i) s += " --- |";
  s += "\n";
  const int order[] = {2, 0, 1};
  for (int i : order) {
    const Table1Condition& c = conditions[static_cast<size_t>(i)];
    s += "| " + c.name + " |";
    double total = 0.0;
    for (const auto& [name, f] : c.segments) {
      char buf[32];
      if (std::isfinite(f.median)) {
        std::snprintf(buf, sizeof buf, " %.1f |", f.median);
        total += f.median;
      } else {
        std::snprintf(buf, sizeof buf, " — |");
      }
      s += buf;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, " %.1f |\n", total);
    s += buf;
  }
  return s;
}

std::string table1Markdown(const std::vector<Table1Condition>& conditions) {
  std::string s =
      "| condition | paper: max bites/min | ours: max bites/min | mean bites/min | time to finish (min) | particles per bite | spilled (%) |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n";
  s += "| Healthy person | " + range(kHealthyLo, kHealthyHi) + " | (not simulated: the paper's reference) | | | | |\n";
  const int order[] = {2, 0, 1};  // the paper's column order
  for (int i : order) {
    const Table1Condition& c = conditions[static_cast<size_t>(i)];
    s += "| " + c.name + " | " + range(c.paper_lo, c.paper_hi) + " | " + cell(c.max_bites_per_min, "%g") + " | " +
         cell(c.mean_bites_per_min, "%.2f") + " | " + cell(c.meal_time_s, "%.1f", 1.0 / 60.0) + " | " +
         cell(c.particles_per_bite, "%.1f") + " | " + cell(c.spilled, "%.1f", 100.0) + " |\n";
  }
  return s;
}

}  // namespace feedsim::cli
