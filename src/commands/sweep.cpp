// feedsim sweep SPEC.lua / feedsim sweep collect DIR... (docs/sweeps.md): one scenario over a grid
// and a seeded random sample of scene fields and over seeds, one `feedsim run` process per run,
// J at once, resumable; or the same runs written as shell commands for other machines; then the
// reports summarized into summary.json and summary.csv.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <thread>
#include <unistd.h>

#include "cli/common.hpp"
#include "cli/jobs.hpp"
#include "cli/outputs.hpp"
#include "cli/run_report.hpp"
#include "cli/sweep_spec.hpp"
#include "cli/sweep_run.hpp"
#include "cli/sweep_summary.hpp"
#include "commands/commands.hpp"
#include "feedsim/atomic_file.hpp"
#include "feedsim/run.hpp"

namespace fs = std::filesystem;

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{
    "sweep", "SPEC.lua [options]   |   feedsim sweep collect DIR... [--out DIR]",
    "Runs the spec's scenario (docs/sweeps.md) at each of its configurations (a grid and a seeded random\n"
    "sample of scene fields) and seeds, one `feedsim run` process per run, J at once; a run whose report\n"
    "in DIR/runs/ is complete is not run again. Then writes DIR/summary.json and DIR/summary.csv.\n"
    "Every configuration is checked first by starting its scene. SIGINT/SIGTERM: no more runs start,\n"
    "the running ones are interrupted, the summary of what finished is written (exit 130/143).\n"
    "`collect`: the summary of the reports in DIR... (and their runs/), written to --out (default: the first DIR).",
    {{"jobs", "N", "runs at once (default: the number of cores)"},
     {"out", "DIR", "the sweep's folder (default: SPEC's name with -sweep, in the current folder)"},
     {"emit-jobs", "FILE", "write one `feedsim run` command a line (absolute paths, shell-quoted) instead of running"},
     {"sample", "N", "only N of the configurations, picked by a shuffle seeded with the spec's random.seed (a first look; the full sweep reuses their runs)"},
     {"no-check", "", "do not check each configuration's scene before running"},
     {"allow-io", "", "trusted spec: its scenario, scene and the files its settings name from anywhere, its runs with --allow-io"},
     {"progress", "", "show runs done, failed and the time left (default on a terminal)"},
     {"no-progress", "", "do not show progress"},
     {"quiet", "", "print only errors"}},
    1, 1000};

std::string shellQuoted(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_/.,:=+-@%") == std::string::npos) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool progressWanted(const ParsedArgs& args) {
  return !args.has("quiet") && !args.has("no-progress") && (args.has("progress") || isatty(fileno(stdout)) != 0);
}

int collect(int argc, const char* const* argv, int first) {
  const CommandSpec spec{"sweep collect", "DIR... [--out DIR]",
                         "Summarizes the run reports in each DIR (and DIR/runs/) into summary.json and summary.csv.",
                         {{"out", "DIR", "where to write the summary (default: the first DIR)"}, {"quiet", "", "print only errors"}}, 1, 1000};
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(spec, argc, argv, first, args, code)) return code;
  auto summary = summarizeReports(args.positional);
  if (!summary) return reportError(summary.error().message);
  const std::string out = args.get("out", args.positional.front());
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return reportError(fail(out, "cannot create the summary's folder: " + ec.message()).message);
  if (Status s = writeSummary(out, summary.value()); !s.ok()) return reportError(s.error().message);
  if (!args.has("quiet"))
    std::printf("feedsim sweep collect: %zu configurations, %d runs (%d ok), %zu reports skipped; wrote %s/summary.json and summary.csv\n",
                summary->configurations.size(), summary->runs(), summary->runsOk(), summary->skipped.size(), out.c_str());
  return kExitOk;
}

}  // namespace

int cmdSweep(int argc, const char* const* argv, int first) {
  if (first < argc && std::string(argv[first]) == "collect") return collect(argc, argv, first + 1);
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  if (args.positional.size() != 1) return reportError("feedsim sweep: expected one SPEC.lua (or `feedsim sweep collect DIR...`)");
  const std::string spec_path = args.positional.front();
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (args.has("jobs")) {
    auto n = parseWholeNumber("jobs", args.get("jobs"), 1, 1024);
    if (!n) return reportError(n.error().message);
    jobs = static_cast<int>(n.value());
  }
  auto spec = loadSweepSpec(spec_path, args.has("allow-io"));
  if (!spec) return reportError(spec.error().message);
  std::vector<SweepConfig> configs = expandSweep(spec.value());
  std::map<std::string, size_t> ids;
  for (size_t i = 0; i < configs.size(); ++i)
    if (auto [it, fresh] = ids.emplace(configs[i].id, i); !fresh)
      return reportError(fail(spec_path, "configurations " + std::to_string(it->second + 1) + " and " + std::to_string(i + 1) + " are the same (" +
                                             describeConfig(configs[i]) + ")").message);
  if (args.has("sample")) {
    auto n = parseWholeNumber("sample", args.get("sample"), 1, 1000000);
    if (!n) return reportError(n.error().message);
    configs = sampleSweep(configs, static_cast<size_t>(n.value()), spec->random_seed);
  }
  const fs::path dir = fs::absolute(args.get("out", fs::path(spec_path).stem().string() + "-sweep")).lexically_normal();
  const fs::path runs = dir / "runs";
  std::error_code ec;
  fs::create_directories(runs, ec);
  if (ec) return reportError(fail(runs.string(), "cannot create the sweep's folder: " + ec.message()).message);
  if (!args.has("no-check"))
    if (Status s = checkConfigurations(spec.value(), configs); !s.ok()) return reportError(s.error().message);
  std::vector<PlannedRun> planned = planRuns(spec.value(), configs, runs);
  const bool quiet = args.has("quiet");

  if (args.has("emit-jobs")) {
    std::string text;
    for (const PlannedRun& r : planned) {
      text += "mkdir -p " + shellQuoted(runs.string()) + " &&";
      for (const std::string& a : r.job.argv) text += " " + shellQuoted(a);
      text += "\n";
    }
    if (Status s = writeFileAtomically(args.get("emit-jobs"), text, "the job list"); !s.ok()) return reportError(s.error().message);
    if (!quiet)
      std::printf("feedsim sweep: %zu configurations x %zu seeds: %zu commands in %s; reports go to %s (then `feedsim sweep collect %s`)\n",
                  configs.size(), spec->seeds.size(), planned.size(), args.get("emit-jobs").c_str(), runs.c_str(), dir.c_str());
    return kExitOk;
  }

  SweepRunOptions run_options;
  run_options.jobs = jobs;
  run_options.progress = progressWanted(args);
  size_t done_before = 0;
  for (const PlannedRun& r : planned) done_before += r.finished ? 1 : 0;
  if (!quiet)
    std::printf("feedsim sweep: %zu configurations x %zu seeds = %zu runs (%zu done before), %d at once, in %s\n", configs.size(),
                spec->seeds.size(), planned.size(), done_before, jobs, dir.c_str());
  std::fflush(stdout);
  auto outcome = runPlanned(planned, dir, run_options);
  if (!outcome) return reportError(outcome.error().message);
  const SweepSummary& summary = outcome->summary;
  const int sig = outcome->signal;
  size_t configs_ok = 0;
  for (const ConfigSummary& c : summary.configurations) configs_ok += c.ok ? 1 : 0;
  if (!quiet) {
    std::printf("feedsim sweep: %d runs finished (%d ok), %zu of %zu configurations ok; %zu runs without a finished report%s\n",
                summary.runs(), summary.runsOk(), configs_ok, configs.size(), summary.skipped.size(),
                sig ? (sig == SIGINT ? " (interrupted by SIGINT: run it again to go on)" : " (interrupted by SIGTERM: run it again to go on)") : "");
    std::printf("  wrote %s/summary.json and summary.csv\n", dir.c_str());
  }
  if (sig) return 128 + sig;
  return kExitOk;
}

}  // namespace feedsim::cli
