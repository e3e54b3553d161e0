// A sweep's summary (docs/sweeps.md): run reports from any folders grouped into configurations
// (the same scenario and settings), each with its runs, whether every run met the scenario's own
// expectations, and each metric's mean with its 95 % interval over the seeds; written as
// summary.json and summary.csv. One code path for the end of a local sweep and `sweep collect`.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "cli/json.hpp"
#include "cli/stats.hpp"
#include "feedsim/error.hpp"
#include "feedsim/scene.hpp"

namespace feedsim::cli {

// The metrics of the summary, in its order (names of cli/run_report.hpp's runMetrics).
const std::vector<std::string>& sweepMetrics();

struct ConfigSummary {
  std::string scenario;                    // the reports' source
  std::vector<SceneSetting> settings;      // every setting of its runs
  std::vector<SceneSetting> fields;        // those that vary between the configurations
  std::vector<std::uint64_t> seeds;        // of its runs, ascending
  std::vector<std::string> reports;        // their files
  bool ok = true;                          // every run's report `ok`
  std::vector<std::pair<std::uint64_t, std::string>> failures;  // seed, why (failed expectations, errors)
  std::map<std::string, Interval> metrics; // over the seeds (NaN values left out)
};

struct SweepSummary {
  std::vector<ConfigSummary> configurations;           // sorted by fields
  std::vector<std::pair<std::string, std::string>> skipped;  // report file, why
  int runs() const;
  int runsOk() const;
};

// The summary of the complete reports (*.json in each folder and its runs/ subfolder; not
// interrupted, readable); the others are skipped with why, and so is a second report of a
// configuration and seed already seen. Error: a folder that does not exist.
Result<SweepSummary> summarizeReports(const std::vector<std::string>& dirs);
// The same for a list of report files (a local sweep's own runs).
Result<SweepSummary> summarizeReportFiles(const std::vector<std::string>& files);

// summary.json: { runs, runs_ok, configurations: [{fields, runs, seeds, ok, failures, METRIC: {mean, lo, hi}...,
// reports}], skipped }.
Json summaryJson(const SweepSummary& s);
// One row per configuration: vector fields as FIELD[1], FIELD[2], ...; runs, ok, then per metric
// METRIC_mean, METRIC_lo, METRIC_hi; numbers shortest round-trip, empty where none.
std::string summaryCsv(const SweepSummary& s);

// Writes DIR/summary.json and DIR/summary.csv, each atomically.
Status writeSummary(const std::string& dir, const SweepSummary& s);

}  // namespace feedsim::cli
