// feedsim experiment table1: the paper's Table I (Section VI) from simulated users
// (docs/results.md). N seeded feeding-mode users eat the default meal to the end
// (scripts/experiments/table1_feeding.lua) and N manual-control users eat by the jog keys for
// 10 minutes (table1_manual.lua), each set of runs a sweep (cli/sweep_run.hpp: J at once,
// resumable, one pool: DIR/summary.json); the feeding users' reports give both feeding-mode columns (with the regrouping
// time taken out of the windows, and as it is). Writes DIR/table1.json and DIR/table1.md.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <unistd.h>

#include "cli/common.hpp"
#include "cli/outputs.hpp"
#include "cli/run_report.hpp"
#include "cli/sweep_run.hpp"
#include "cli/table1.hpp"
#include "commands/commands.hpp"
#include "feedsim/atomic_file.hpp"
#include "feedsim/data_dir.hpp"
#include "feedsim/scene.hpp"

namespace fs = std::filesystem;

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "experiment", "table1 [--users N] [--jobs J] [--out DIR] [--quick] [--set FIELD=VALUE]...",
    "Reproduces the paper's Table I (maximum bites per minute) from simulated users (docs/results.md):\n"
    "N feeding-mode users (seeds 1..N) eat the default meal to the end, and N manual-control users\n"
    "eat by the jog keys for 10 minutes; the runs go to DIR/feeding and DIR/manual as sweeps (J at\n"
    "once; a finished run is not run again: the same command goes on after an interruption). Prints\n"
    "the table beside the paper's ranges and writes DIR/table1.json and DIR/table1.md.",
    {{"users", "N", "simulated users per condition (default 8; --quick: 2)"},
     {"jobs", "J", "runs at once (default: the number of cores)"},
     {"out", "DIR", "where the runs and the table go (default: table1)"},
     {"quick", "", "a first look: 2 users unless --users says otherwise"},
     {"set", "FIELD=VALUE", "a scene field for every run (as `feedsim run --set`)", true},
     {"progress", "", "show runs done and the time left (default on a terminal)"},
     {"no-progress", "", "do not show progress"},
     {"quiet", "", "print only errors"}},
    1, 1};

constexpr const char* kFeedingScenario = "scripts/experiments/table1_feeding.lua";
constexpr const char* kManualScenario = "scripts/experiments/table1_manual.lua";

}  // namespace

int cmdExperiment(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  if (args.positional.front() != "table1")
    return reportError("feedsim experiment: unknown experiment '" + args.positional.front() + "' (known: table1)");
  const auto started = std::chrono::steady_clock::now();
  const bool quick = args.has("quick");
  auto users = parseWholeNumber("users", args.get("users", quick ? "2" : "8"), 1, 1000);
  if (!users) return reportError(users.error().message);
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (args.has("jobs")) {
    auto n = parseWholeNumber("jobs", args.get("jobs"), 1, 1024);
    if (!n) return reportError(n.error().message);
    jobs = static_cast<int>(n.value());
  }
  std::vector<SceneSetting> settings;
  for (const std::string& s : args.all("set")) {
    auto setting = parseSceneSetting(s);
    if (!setting) return reportError("--set " + s + ": " + setting.error().message);
    std::erase_if(settings, [&](const SceneSetting& o) { return o.field == setting->field; });
    settings.push_back(setting.value());
  }
  const fs::path dir = fs::absolute(args.get("out", "table1")).lexically_normal();
  const std::string json_path = (dir / "table1.json").string(), md_path = (dir / "table1.md").string();
  const bool quiet = args.has("quiet");
  SweepRunOptions run_options;
  run_options.jobs = jobs;
  run_options.progress = !quiet && !args.has("no-progress") && (args.has("progress") || isatty(fileno(stdout)) != 0);

  // Both sweeps planned and checked before anything runs.
  struct Part {
    const char* name;
    SweepSpec spec;
    std::vector<SweepConfig> configs{SweepConfig{}};
    std::vector<PlannedRun> planned;
  };
  Part parts[] = {{"feeding", {}, {}, {}}, {"manual", {}, {}, {}}};
  for (Part& p : parts) {
    p.spec.file = "feedsim experiment table1";
    p.spec.scenario = dataPath(std::string(p.name) == "feeding" ? kFeedingScenario : kManualScenario);
    for (std::uint64_t s = 1; s <= static_cast<std::uint64_t>(users.value()); ++s) p.spec.seeds.push_back(s);
    p.spec.fixed = settings;
    p.configs = {SweepConfig{"table1", {}}};
    std::error_code ec;
    fs::create_directories(dir / p.name / "runs", ec);
    if (ec) return reportError(fail((dir / p.name / "runs").string(), "cannot create the experiment's folder: " + ec.message()).message);
    if (Status s = checkConfigurations(p.spec, p.configs); !s.ok()) return reportError(s.error().message);
    p.planned = planRuns(p.spec, p.configs, dir / p.name / "runs");
  }
  for (const std::string& out : {json_path, md_path}) {  // checked before hours of runs
    std::error_code ec;
    fs::remove(out, ec);
    if (Status s = checkWritable(out, "the experiment's table"); !s.ok()) return reportError(s.error().message);
  }
  if (!quiet) {
    std::printf("feedsim experiment table1: %d users x 2 conditions (the feeding mode, counted with and without its regrouping; manual control), %d at once, in %s\n",
                static_cast<int>(users.value()), jobs, dir.c_str());
    std::fflush(stdout);
  }
  std::vector<PlannedRun> all = parts[0].planned;  // one pool of runs: the cores stay busy
  all.insert(all.end(), parts[1].planned.begin(), parts[1].planned.end());
  run_options.label = "table1";
  auto outcome = runPlanned(all, dir, run_options);
  if (!outcome) return reportError(outcome.error().message);
  if (outcome->signal) {
    std::fprintf(stderr, "feedsim experiment: interrupted by %s: run the same command again to go on\n", outcome->signal == SIGINT ? "SIGINT" : "SIGTERM");
    return 128 + outcome->signal;
  }
  std::vector<std::pair<std::string, RunReport>> reports[2];  // the finished runs' reports, read once
  for (int i = 0; i < 2; ++i) {
    for (const PlannedRun& r : parts[i].planned)
      if (auto rep = readRunReport(r.report); rep && !rep->interrupted && rep->seed == r.seed) reports[i].emplace_back(r.report, std::move(rep.value()));
    if (reports[i].size() != parts[i].planned.size())
      return reportError(fail((dir / parts[i].name / "runs").string(), std::to_string(parts[i].planned.size() - reports[i].size()) +
                                                                              " of the runs left no finished report (see their .log files)").message);
  }
  auto conditions = table1Conditions(reports[0], reports[1]);
  if (!conditions) return reportError(conditions.error().message);
  double runs_wall_s = 0.0;  // the runs' own wall times (also those of an earlier, resumed invocation)
  for (const auto& part : reports)
    for (const auto& [file, r] : part) runs_wall_s += r.wall_time_s;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::string command = "feedsim";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  Json json = Json::object()
                  .set("command", command)
                  .set("code_version", FEEDSIM_VERSION)
                  .set("users", static_cast<int>(users.value()))
                  .set("quick", quick)
                  .set("wall_time_s", wall_s)
                  .set("runs_wall_time_s", runs_wall_s)
                  .set("jobs", jobs)
                  .set("paper", Json::object()
                                    .set("healthy", Json::array().push(5).push(10))
                                    .set("manual", Json::array().push(0).push(4))
                                    .set("feeding_no_regroup", Json::array().push(5).push(7))
                                    .set("feeding_with_regroup", Json::array().push(3).push(5)))
                  .set("conditions", table1ConditionsJson(conditions.value()));
  char head[256];
  std::snprintf(head, sizeof head, "%d simulated users per condition%s; the %zu runs took %.0f min of wall time together, %d at once.\n\n",
                static_cast<int>(users.value()), quick ? " (--quick)" : "", reports[0].size() + reports[1].size(),
                runs_wall_s / 60.0, jobs);
  const std::string table = std::string(head) + table1Markdown(conditions.value()) +
                            "\nWhere a bite's time goes: seconds per bite at the mouth in each step, and the user's own time between "
                            "them (median over the users; the medians need not add up to the median bite):\n\n" +
                            table1SegmentsMarkdown(conditions.value());
  if (Status s = writeFileAtomically(json_path, json.dump() + "\n", "the experiment's table"); !s.ok()) return reportError(s.error().message);
  if (Status s = writeFileAtomically(md_path, table, "the experiment's table"); !s.ok()) return reportError(s.error().message);
  if (!quiet) std::printf("\nTable I, maximum bites per minute (paper Section VI): %s\nwrote %s and %s\n", table.c_str(), json_path.c_str(),
                          md_path.c_str());
  return kExitOk;
}

}  // namespace feedsim::cli
