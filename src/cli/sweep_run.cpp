// A sweep's runs (cli/sweep_run.hpp).
#include "cli/sweep_run.hpp"

#include <cmath>
#include <cstdio>
#include <unistd.h>

#include "cli/common.hpp"
#include "cli/outputs.hpp"
#include "cli/run_report.hpp"
#include "feedsim/run.hpp"

namespace fs = std::filesystem;

namespace feedsim::cli {

std::string describeConfig(const SweepConfig& c) {
  std::string s;
  for (const SceneSetting& f : c.fields) s += (s.empty() ? "" : ", ") + formatSceneSetting(f);
  return s.empty() ? "(no fields)" : s;
}

// Each configuration's scene started (the scenario's use_scene and set_scene, then its
// settings), without simulating: a field the scene refuses names the configuration.
Status checkConfigurations(const SweepSpec& spec, const std::vector<SweepConfig>& configs) {
  for (size_t i = 0; i < configs.size(); ++i) {
    RunOptions o;
    o.scene = spec.scene;
    o.seed = spec.seeds.front();
    o.settings = runSettings(spec, configs[i]);
    o.write_profile = false;
    o.allow_io = spec.allow_io;
    o.after_tick = [](const Session&) { return false; };
    const RunResult r = runScenario(spec.scenario, o);
    if (!r.errors.empty()) {
      const std::string& e = r.errors.front();
      return fail(spec.file, "configuration " + std::to_string(i + 1) + " (" + describeConfig(configs[i]) + "): " + e.substr(0, e.find('\n')));
    }
  }
  return {};
}

std::vector<PlannedRun> planRuns(const SweepSpec& spec, const std::vector<SweepConfig>& configs, const fs::path& runs) {
  std::vector<PlannedRun> out;
  for (const SweepConfig& c : configs)
    for (std::uint64_t seed : spec.seeds) {
      PlannedRun r{&c, seed, (runs / (c.id + "-s" + std::to_string(seed) + ".json")).string(), {}};
      r.job.argv = {selfExecutable(), "run", spec.scenario, "--seed", std::to_string(seed)};
      if (!spec.scene.empty()) r.job.argv.insert(r.job.argv.end(), {"--scene", spec.scene});
      if (spec.allow_io) r.job.argv.push_back("--allow-io");
      for (const SceneSetting& s : runSettings(spec, c)) r.job.argv.insert(r.job.argv.end(), {"--set", formatSceneSetting(s)});
      r.job.argv.insert(r.job.argv.end(), {"--report", r.report, "--quiet"});
      r.job.log = (runs / (c.id + "-s" + std::to_string(seed) + ".log")).string();
      r.finished = finishedRun(r);
      out.push_back(std::move(r));
    }
  return out;
}

// A report that a finished run of this seed wrote (not interrupted, readable).
bool finishedRun(const PlannedRun& r) {
  std::error_code ec;
  if (!fs::is_regular_file(r.report, ec)) return false;
  auto rep = readRunReport(r.report);
  return rep && !rep->interrupted && rep->seed == r.seed;
}


Result<SweepOutcome> runPlanned(const std::vector<PlannedRun>& planned, const fs::path& dir, const SweepRunOptions& options) {
  SweepOutcome out;
  std::vector<Job> todo;
  std::vector<std::string> reports;
  for (const PlannedRun& r : planned) {
    reports.push_back(r.report);
    if (!r.finished) todo.push_back(r.job);
  }
  out.todo = todo.size();
  const bool progress = options.progress;
  const int jobs = options.jobs;
  const bool tty = isatty(fileno(stdout)) != 0;
  size_t done = 0, failed = 0;
  double wall_sum = 0.0;
  size_t walls = 0;
  auto show = [&] {
    if (!progress) return;
    std::string left;
    if (walls > 0) {
      const double s = wall_sum / static_cast<double>(walls) * static_cast<double>(todo.size() - done) / std::min<double>(jobs, std::max<size_t>(1, todo.size() - done));
      char buf[64];
      if (s < 120) std::snprintf(buf, sizeof buf, ", about %.0f s left", std::ceil(s));
      else if (s < 7200) std::snprintf(buf, sizeof buf, ", about %.0f min left", std::ceil(s / 60.0));
      else std::snprintf(buf, sizeof buf, ", about %.1f h left", s / 3600.0);
      left = todo.size() == done ? "" : buf;
    }
    std::printf("%s  %s: %zu/%zu runs done, %zu failed%s%s", tty ? "\r" : "", options.label.c_str(), done, todo.size(), failed,
                left.c_str(), tty ? "   " : "\n");
    std::fflush(stdout);
  };
  noteInterrupts();
  show();
  auto codes = runJobs(
      todo, jobs,
      [&](size_t i, int exit_code) {
        ++done;
        if (exit_code != 0) ++failed;
        const std::string report = todo[i].argv[todo[i].argv.size() - 2];
        if (auto r = readRunReport(report); r && !r->interrupted) {
          wall_sum += r->wall_time_s;
          ++walls;
        }
        show();
      },
      [] { return interruptSignal(); });
  if (progress && tty) std::printf("\n");
  if (!codes) return codes.error();
  std::error_code ec;
  for (const std::string& r : reports)
    if (fs::is_regular_file(r, ec)) out.reports.push_back(r);
  auto summary = summarizeReportFiles(out.reports);
  if (!summary) return summary.error();
  out.summary = std::move(summary.value());
  for (const std::string& r : reports)
    if (!fs::is_regular_file(r, ec)) out.summary.skipped.emplace_back(r, "no report (not run, or the run did not start)");
  if (Status s = writeSummary(dir.string(), out.summary); !s.ok()) return s.error();
  out.signal = interruptSignal();
  return out;
}

}  // namespace feedsim::cli
