// The soak (feedsim bench --only soak, docs/reliability.md §4): hours of simulated feeding in one
// process — bench/scenarios/soak.lua's meal run again and again, each with its own seed and a full
// plate — sampling the resident memory, counting every non-finite number of the trace and every
// tick the arm is outside a joint's limits.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "feedsim/error.hpp"

namespace feedsim::bench {

struct SoakOptions {
  double minutes = 120.0;          // simulated minutes of feeding in all
  double baseline_minutes = 10.0;  // memory growth is measured from the first sample after this (min(this, minutes / 2))
  double sample_s = 10.0;          // simulated s between memory samples
  std::string scenario;            // default: bench/scenarios/soak.lua
};

struct SoakFigure {
  double sim_s = 0.0, wall_s = 0.0;  // simulated and wall-clock time of all the meals
  int meals = 0, cycles = 0, steps = 0, regroups = 0, pauses = 0, go_backs = 0, refusals = 0;
  int bites = 0, delivered = 0;      // bites attempted and particles delivered, all meals
  double baseline_s = 0.0;           // simulated time of the baseline sample
  long baseline_kb = 0, max_after_kb = 0, end_kb = 0, peak_kb = 0;  // resident memory (KiB)
  std::vector<std::pair<double, long>> samples;  // {simulated s, resident KiB}
  // Per sample, what the resident memory is made of (KiB): anonymous pages (the heap, the
  // stacks, mmapped blocks), file-backed pages (code and data of the binary and its libraries,
  // faulted in as first used), and the size of glibc's main heap (mallinfo2().arena).
  struct Parts { long anon_kb = 0, file_kb = 0, heap_kb = 0; };
  std::vector<Parts> parts;
  Parts baseline_parts, max_after_parts;  // at the baseline, and each part's largest after it
  // Heap in use (KiB, glibc's mallinfo2) before each meal's session is built and after the last
  // one is gone: what the process keeps between sessions, whatever the allocator caches.
  std::vector<long> heap_between_kb;
  // (largest resident memory after the baseline - the baseline) / the baseline
  double growth() const { return baseline_kb > 0 ? static_cast<double>(max_after_kb - baseline_kb) / baseline_kb : 0.0; }
  long long trace_rows = 0, trace_values = 0, non_finite = 0;  // over every meal's trace
  long long ticks = 0, outside_limits = 0;  // ticks, and ticks with a limited joint outside [lower, upper]
  double min_margin = 1e300;         // rad: the closest any limited joint came to a limit
  std::vector<std::string> errors;   // the meals' errors (scenario or sequencer), "meal N: ..."
};

// Runs the soak. Errors: a meal that could not start, a trace that cannot be written or read.
Result<SoakFigure> measureSoak(const SoakOptions& options);

// Resident memory of this process (KiB, /proc/self/statm); 0 when it cannot be read.
long residentKb();
// Heap in use by this process (KiB: glibc's mallinfo2().uordblks).
long heapInUseKb();
// The parts of this process's resident memory (KiB, /proc/self/status RssAnon and RssFile, and
// glibc's main heap); zeros for a part that cannot be read.
SoakFigure::Parts residentParts();

}  // namespace feedsim::bench
