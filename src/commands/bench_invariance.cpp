// feedsim bench --only invariance (docs/report.md § Forces): every collision regression
// (tests/collisions/*.lua) run at the chosen physics step and at half of it, one `feedsim run`
// process each: the same safety decisions, and the same sensor-style peak force for every pair
// that does not involve the food (chaotic) within max(10 %, 0.5 N).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <unistd.h>

#include "cli/jobs.hpp"
#include "cli/run_report.hpp"
#include "commands/bench_figures.hpp"
#include "feedsim/data_dir.hpp"
#include "feedsim/number_text.hpp"

namespace fs = std::filesystem;

namespace feedsim::cli::bench_figures {
namespace {

struct Outcome {
  std::vector<std::string> stops;          // "a / b: rule", sorted
  std::map<std::string, double> forces;    // "a / b" -> max_force_n
};

Result<Outcome> readOutcome(const std::string& path) {
  auto r = readRunReport(path);
  if (!r) return r.error();
  Outcome o;
  for (const RunReport::Stop& s : r->safety_stops) o.stops.push_back(s.a + " / " + s.b + ": " + s.rule);
  std::sort(o.stops.begin(), o.stops.end());
  for (const RunReport::Pair& c : r->contacts) o.forces[c.a + " / " + c.b] = c.max_force_n;
  return o;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : "; ") + x;
  return s.empty() ? "none" : s;
}

}  // namespace

constexpr double kInvarianceRelative = 0.10, kInvarianceAbsolute = 0.5;  // N

Result<Json> invariance(const Options& o, double step, Json& out) {
  const fs::path root = dataDir();
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root / "tests" / "collisions", ec))
    if (e.path().extension() == ".lua") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  if (!o.scenarios.empty()) {
    for (const std::string& n : o.scenarios)
      if (std::find(names.begin(), names.end(), n) == names.end()) return Error{"--scenarios: no tests/collisions/" + n + ".lua"};
    names = o.scenarios;
  }
  const fs::path dir = fs::temp_directory_path(ec) / ("feedsim-invariance-" + std::to_string(::getpid()));
  fs::create_directories(dir, ec);
  if (ec) return fail(dir.string(), "cannot create the runs' folder: " + ec.message());
  const double steps[2] = {step, step / 2.0};
  std::vector<Job> jobs;
  auto report = [&](size_t i, int k) { return (dir / (names[i] + "-" + std::to_string(k) + ".json")).string(); };
  for (size_t i = 0; i < names.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      Job j;
      j.argv = {selfExecutable(), "run", (root / "tests" / "collisions" / (names[i] + ".lua")).string(), "--report", report(i, k), "--quiet",
                "--set", "physics.step_s=" + shortestNumber(steps[k])};
      for (const std::string& s : o.settings)  // the step is this figure's own (`step` has the setting's)
        if (s.rfind("physics.step_s", 0) != 0) j.argv.insert(j.argv.end(), {"--set", s});
      j.log = report(i, k) + ".log";
      jobs.push_back(std::move(j));
    }
  std::printf("  invariance: %zu collision scenarios at %g and %g ms, %d at once\n", names.size(), 1000 * steps[0], 1000 * steps[1], o.jobs);
  std::fflush(stdout);
  auto codes = runJobs(jobs, o.jobs);
  if (!codes) return codes.error();
  Json list = Json::array();
  bool all = true;
  for (size_t i = 0; i < names.size(); ++i) {
    auto a = readOutcome(report(i, 0)), b = readOutcome(report(i, 1));
    if (!a) return a.error();
    if (!b) return b.error();
    const bool same_stops = a->stops == b->stops, same_exit = (*codes)[2 * i] == (*codes)[2 * i + 1];
    bool ok = same_stops && same_exit;  // both runs meet the scenario's expectations, or both fail them
    Json pairs = Json::array();
    std::string worst;
    double worst_rel = 0.0;
    for (const auto& [pair, f0] : a->forces) {
      const auto it = b->forces.find(pair);
      const double f1 = it == b->forces.end() ? 0.0 : it->second;
      const bool food = pair.find("food") != std::string::npos;
      const double diff = std::abs(f1 - f0), rel = f0 > 0 ? diff / f0 : (f1 > 0 ? 1.0 : 0.0);
      const bool within = diff <= std::max(kInvarianceRelative * std::abs(f0), kInvarianceAbsolute);
      if (!food) ok = ok && within;
      if (!food && rel > worst_rel) {
        worst_rel = rel;
        worst = pair;
      }
      pairs.push(Json::object().set("pair", pair).set("force_n", f0).set("half_step_force_n", f1).set("judged", !food).set("within", within));
    }
    for (const auto& [pair, f1] : b->forces)
      if (!a->forces.count(pair) && pair.find("food") == std::string::npos && f1 > kInvarianceAbsolute) ok = false;  // a new pair pressing
    all = all && ok;
    std::printf("    %-18s exit %d/%d, stops %-6s largest force change %5.1f %% (%s)  %s\n", names[i].c_str(), (*codes)[2 * i],
                (*codes)[2 * i + 1], same_stops ? "same" : "DIFFER", 100 * worst_rel, worst.empty() ? "-" : worst.c_str(), ok ? "ok" : "DIFFERS");
    if (!same_stops) std::printf("      stops: %s | half step: %s\n", joined(a->stops).c_str(), joined(b->stops).c_str());
    list.push(Json::object()
                  .set("scenario", names[i])
                  .set("exit_codes", Json::array().push((*codes)[2 * i]).push((*codes)[2 * i + 1]))
                  .set("stops", joined(a->stops))
                  .set("half_step_stops", joined(b->stops))
                  .set("same_stops", same_stops)
                  .set("pairs", pairs)
                  .set("ok", ok));
  }
  out.at("targets").set("invariance", Json(all ? "met" : "short"));
  row("force invariance (step vs half step)", all ? "holds" : "DIFFERS", "<= max(10 %, 0.5 N)", all ? "ok" : "SHORT");
  fs::remove_all(dir, ec);
  return Json::object().set("step_s", steps[0]).set("half_step_s", steps[1]).set("scenarios", list).set("holds", all);
}

}  // namespace feedsim::cli::bench_figures
