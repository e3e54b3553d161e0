// feedsim bench --only fidelity (docs/performance.md §7): the default meal at N seeds, one
// `feedsim run` process per seed, J at once; per seed and as means with 95 % intervals the
// meal's outcomes, with paired differences against a baseline run's JSON.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli/jobs.hpp"
#include "cli/run_report.hpp"
#include "cli/stats.hpp"
#include "commands/bench_figures.hpp"
#include "feedsim/data_dir.hpp"

namespace fs = std::filesystem;

namespace feedsim::cli::bench_figures {
namespace {

// The metrics of one seed, in the order of the table and the JSON.
const char* const kMetrics[] = {"spilled", "left", "particles_per_bite", "bites_per_min", "delivering_bites",
                                "safety_stops", "max_plate_force_n", "max_mouth_force_n", "rtf"};

using Seed = std::map<std::string, double>;

// One seed's metrics from its run report (cli/run_report.hpp), with "ok".
Result<Seed> readSeed(const std::string& path) {
  auto r = readRunReport(path);
  if (!r) return r.error();
  if (!r->food) return fail(path, "the run has no food");
  Seed s = runMetrics(r.value());
  s["ok"] = r->ok ? 1.0 : 0.0;
  return s;
}

std::string shown(const char* metric, double v) {
  char buf[48];
  const std::string m = metric;
  if (m == "spilled" || m == "left" || m == "delivering_bites") std::snprintf(buf, sizeof buf, "%.2f %%", 100.0 * v);
  else std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The baseline's seeds (a `feedsim bench --json` file with a fidelity figure), by seed.
Result<std::map<int, Seed>> readBaseline(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path, "cannot read the baseline");
  try {
    const nlohmann::json b = nlohmann::json::parse(in);
    std::map<int, Seed> out;
    for (const auto& s : b.at("fidelity").at("seeds")) {
      Seed m;
      for (const char* k : kMetrics) m[k] = s.at(k).get<double>();
      out[s.at("seed").get<int>()] = m;
    }
    return out;
  } catch (const nlohmann::json::exception& e) {
    return fail(path, std::string("not a bench JSON with a fidelity figure: ") + e.what());
  }
}

}  // namespace

Result<Json> fidelity(const Options& o, Json& out) {
  const std::string scenario = dataPath(o.quick ? "bench/scenarios/bite.lua" : "scripts/scenarios/default_meal.lua");
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path(ec) / ("feedsim-fidelity-" + std::to_string(::getpid()));
  fs::create_directories(dir, ec);
  if (ec) return fail(dir.string(), "cannot create the runs' folder: " + ec.message());
  std::vector<Job> jobs;
  for (int seed = 1; seed <= o.seeds; ++seed) {
    Job j;
    j.argv = {selfExecutable(), "run", scenario, "--seed", std::to_string(seed), "--report", (dir / ("seed-" + std::to_string(seed) + ".json")).string(),
              "--quiet"};
    if (o.quick) j.argv.insert(j.argv.end(), {"--set", "food.volume_ml=30"});
    for (const std::string& s : o.settings) j.argv.insert(j.argv.end(), {"--set", s});
    j.log = (dir / ("seed-" + std::to_string(seed) + ".log")).string();
    jobs.push_back(std::move(j));
  }
  std::printf("  fidelity: %d seeds of %s, %d at once, in %s\n", o.seeds, scenario.c_str(), o.jobs, dir.c_str());
  std::fflush(stdout);
  auto codes = runJobs(jobs, o.jobs, [&](size_t i, int code) {
    std::printf("    seed %zu done (exit %d)\n", i + 1, code);
    std::fflush(stdout);
  });
  if (!codes) return codes.error();
  std::vector<Seed> seeds;
  for (int seed = 1; seed <= o.seeds; ++seed) {
    auto s = readSeed((dir / ("seed-" + std::to_string(seed) + ".json")).string());
    if (!s) return fail(s.error().message, "see " + jobs[static_cast<size_t>(seed - 1)].log);
    seeds.push_back(s.value());
  }
  Json per_seed = Json::array(), summary = Json::object();
  for (size_t i = 0; i < seeds.size(); ++i) {
    Json s = Json::object().set("seed", static_cast<int>(i + 1)).set("ok", seeds[i]["ok"] > 0);
    for (const char* k : kMetrics) s.set(k, seeds[i][k]);
    per_seed.push(s);
  }
  std::map<std::string, std::vector<double>> by_metric;
  for (const Seed& s : seeds)
    for (const char* k : kMetrics) by_metric[k].push_back(s.at(k));
  for (const char* k : kMetrics) {
    const Interval i = meanInterval(by_metric[k]);
    summary.set(k, intervalJson(by_metric[k]));
    row((std::string("  ") + k).c_str(), shown(k, i.mean) + " [" + shown(k, i.lo) + ", " + shown(k, i.hi) + "]");
  }
  // The acceptance of a physics change (issue 15 §3).
  bool stops = false;
  for (const Seed& s : seeds) stops = stops || s.at("safety_stops") > 0;
  const double spilled = meanInterval(by_metric["spilled"]).mean, left = meanInterval(by_metric["left"]).mean,
               delivering = meanInterval(by_metric["delivering_bites"]).mean;
  const bool holds = spilled <= 0.05 && left <= 0.10 && delivering >= 0.80 && !stops;
  out.at("targets").set("fidelity", Json(o.quick ? "no verdict" : holds ? "met" : "short"));
  row("fidelity (spilled <= 5 %, left <= 10 %,", o.quick ? "(quick: a bite)" : holds ? "holds" : "FAILS", "", "");
  row("  >= 80 % delivering, no safety stop)", "");
  Json result = Json::object().set("scenario", scenario).set("seeds", per_seed).set("summary", summary);
  Json settings = Json::array();
  for (const std::string& s : o.settings) settings.push(s);
  result.set("settings", settings).set("holds", holds);
  if (!o.baseline.empty()) {
    auto base = readBaseline(o.baseline);
    if (!base) return base.error();
    Json paired = Json::object();
    for (const char* k : kMetrics) {
      std::vector<double> d;
      for (size_t i = 0; i < seeds.size(); ++i) {
        const auto b = base.value().find(static_cast<int>(i + 1));
        if (b != base.value().end()) d.push_back(seeds[i].at(k) - b->second.at(k));
      }
      paired.set(k, intervalJson(d));
      const Interval di = meanInterval(d);
      row((std::string("  ") + k + " - baseline").c_str(), shown(k, di.mean) + " [" + shown(k, di.lo) + ", " + shown(k, di.hi) + "]");
    }
    result.set("baseline", Json::object().set("file", o.baseline).set("paired_differences", paired));
  }
  fs::remove_all(dir, ec);
  return result;
}

}  // namespace feedsim::cli::bench_figures
