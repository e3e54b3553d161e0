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
  int seeds = 8;                       // fidelity: the default meal at seeds 1..seeds
  int jobs = 1;                        // fidelity: runs at once
  std::string baseline;                // fidelity: a bench JSON to pair the seeds with
  std::vector<std::string> settings;   // fidelity, invariance: --set FIELD=VALUE for every run
  std::vector<std::string> scenarios;  // invariance: names in tests/collisions/; empty = all
  double soak_minutes = 120.0;         // soak: simulated minutes of feeding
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

// fidelity: the default meal at o.seeds seeds, one `feedsim run` process each, o.jobs at once;
// per seed and as means with 95 % intervals (bench_fidelity.cpp); --quick: a 30 mL bite at 2 seeds.
Result<Json> fidelity(const Options& o, Json& out);
// invariance: every collision regression at `step` and step / 2 (bench_invariance.cpp): the same
// safety stops and peak forces of the pairs without food within max(10 %, 0.5 N).
Result<Json> invariance(const Options& o, double step, Json& out);

// soak: bench/scenarios/soak.lua's meal again and again for o.soak_minutes of simulated time in this
// process (bench_soak.cpp, bench/kit/soak.hpp): resident memory growth after the first 10 minutes,
// non-finite trace values, ticks outside the joint limits. Not part of a run without --only.
Result<Json> soak(const Options& o, Json& out);
// The allocator settings the soak's process runs with (GLIBC_TUNABLES): glibc's per-thread cache
// and fast bins off, so that the chunks one meal's session frees merge and the next session reuses
// them (docs/reliability.md §4).
inline constexpr const char* kSoakTunables = "glibc.malloc.tcache_count=0:glibc.malloc.mxfast=0";
// Restarts this command (argv) with kSoakTunables added to GLIBC_TUNABLES unless it is there
// already; returns only then, or with the error of the restart.
Status restartWithSoakAllocator(int argc, const char* const* argv);

}  // namespace feedsim::cli::bench_figures
