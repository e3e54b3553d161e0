// The figures of `feedsim bench` (docs/performance.md): each measures one figure with the bench
// kit (bench/kit), prints its rows of the table and sets its keys of the JSON output; the return
// value is the figure's detail object. Units: ms, µs per 1 ms physics step, simulated s per s.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cli/json.hpp"
#include "feedsim/error.hpp"
#include "kit/timed_run.hpp"

namespace feedsim::cli::bench_figures {

constexpr int kMealParticles = 1857;  // the default meal's 350 mL (docs/food.md)

// What to measure (feedsim bench's options).
struct Options {
  bool quick = false;
  std::set<std::string> only;
  std::vector<int> counts{0, 100, 300, 1000, kMealParticles, 3000};
  double meal_time = 0.0;
  bool wants(const std::string& f) const { return only.empty() || only.count(f) > 0; }
};

// One row of the table: figure, value, target, verdict.
void row(const char* what, const std::string& value, const char* target = "", const char* mark = "");

// load_ms: the first of `repeats` loads of the default scene (load_warm_ms: the later ones' median).
Result<Json> load(int repeats, Json& out);
// meal_rtf, floor_rtf, overhead_ratio (and their _cpu twins): the default meal and its floor.
Result<Json> meal(const Options& o, Json& out);
// scaling_exponent, step_us: a bite per particle count; keeps in `contact_run` the bite with the
// most particles up to the default meal's, for contacts().
Result<Json> scaling(const Options& o, Json& out, std::unique_ptr<bench::TimedRun>& contact_run);
// contacts_idle_us, contacts_scoop_us: `run` (a bite of the default meal's size when empty)
// replayed with contact reporting on and off.
Result<Json> contacts(const Options& o, Json& out, std::unique_ptr<bench::TimedRun>& run);

}  // namespace feedsim::cli::bench_figures
