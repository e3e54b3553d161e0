// A sweep's runs (docs/sweeps.md §3): one `feedsim run` process per configuration and seed, J at
// once, resumable (a finished report is not run again), SIGINT/SIGTERM passed on; then the
// summary of the planned runs' reports. Shared by `feedsim sweep` and `feedsim experiment`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/jobs.hpp"
#include "cli/sweep_spec.hpp"
#include "cli/sweep_summary.hpp"
#include "feedsim/error.hpp"

namespace feedsim::cli {

// One run of a sweep: its configuration, seed, report file (DIR/runs/ID-sS.json) and command.
struct PlannedRun {
  const SweepConfig* config;
  std::uint64_t seed;
  std::string report;
  Job job;
  bool finished = false;  // its report is there, from a finished run of this seed (finishedRun)
};

// The runs of `configs` at each of the spec's seeds, their reports in `runs` (a folder), each
// marked finished when its report says so (read once here, not again by runPlanned).
std::vector<PlannedRun> planRuns(const SweepSpec& spec, const std::vector<SweepConfig>& configs, const std::filesystem::path& runs);

// A report that a finished run of this seed wrote (not interrupted, readable) is at r.report.
bool finishedRun(const PlannedRun& r);

// "FIELD = VALUE, ..." of a configuration ("(no fields)" for none).
std::string describeConfig(const SweepConfig& c);

// Each configuration's scene started (the scenario's use_scene and set_scene, then its
// settings), without simulating: a field the scene refuses names the spec and the configuration.
Status checkConfigurations(const SweepSpec& spec, const std::vector<SweepConfig>& configs);

struct SweepRunOptions {
  int jobs = 1;           // runs at once (>= 1)
  bool progress = false;  // a line of runs done, failed and the time left
  std::string label = "feedsim sweep";  // the progress line's name
};

struct SweepOutcome {
  SweepSummary summary;              // of the planned runs' reports (also written to DIR)
  std::vector<std::string> reports;  // the planned runs' report files that exist, in plan order
  size_t todo = 0;                   // runs that had no finished report before
  int signal = 0;                    // SIGINT or SIGTERM when interrupted, else 0
};

// Runs the planned runs without a finished report (`jobs` at once) into `dir`/runs, then writes
// `dir`/summary.json and summary.csv. Errors: a process that cannot be started, the summary's.
Result<SweepOutcome> runPlanned(const std::vector<PlannedRun>& planned, const std::filesystem::path& dir,
                                const SweepRunOptions& options);

}  // namespace feedsim::cli
