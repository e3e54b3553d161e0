// feedsim bench --only soak (docs/reliability.md §4): bench/scenarios/soak.lua's meal again and
// again in this process for --soak-minutes of simulated time (default 120): the resident memory
// after the first 10 minutes grows < 1 %, no number of the trace is NaN or infinite, and no
// joint leaves its limits. The process runs with kSoakTunables (restartWithSoakAllocator).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include "commands/bench_figures.hpp"
#include "feedsim/data_dir.hpp"
#include "kit/soak.hpp"

namespace feedsim::cli::bench_figures {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

Status restartWithSoakAllocator(int argc, const char* const* argv) {
  const char* now = std::getenv("GLIBC_TUNABLES");
  if (now && std::strstr(now, kSoakTunables)) return {};
  const std::string tunables = now && *now ? std::string(now) + ":" + kSoakTunables : std::string(kSoakTunables);
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return Error{std::string("soak: cannot set GLIBC_TUNABLES: ") + std::strerror(errno)};
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) args.push_back(const_cast<char*>(argv[i]));
  args.push_back(nullptr);
  const std::string self = executablePath();
  execv(self.c_str(), args.data());
  return Error{"soak: cannot restart " + self + " with GLIBC_TUNABLES=" + tunables + ": " + std::strerror(errno)};
}

Result<Json> soak(const Options& o, Json& out) {
  bench::SoakOptions so;
  so.minutes = o.soak_minutes;
  auto measured = bench::measureSoak(so);
  if (!measured) return measured.error();
  const bench::SoakFigure& f = measured.value();
  const bool whole = o.soak_minutes >= 120.0;  // the target is about 2 hours; a shorter soak gets no verdict
  const bool memory_ok = f.baseline_kb > 0 && f.growth() < 0.01;
  const bool finite_ok = f.non_finite == 0, limits_ok = f.outside_limits == 0, ran_ok = f.errors.empty();
  const bool ok = memory_ok && finite_ok && limits_ok && ran_ok;
  out.at("targets").set("soak", Json(whole ? (ok ? "met" : "short") : (ok ? "no verdict" : "short")));
  auto mark = [&](bool met) { return met ? (whole ? "ok" : "(shortened)") : "SHORT"; };  // each row judged on its own
  row("soak: memory growth after baseline", fmt("%+.3f %%", 100 * f.growth()), "< 1 %", mark(memory_ok));
  row("  resident at baseline, max after, end", fmt("%.1f", f.baseline_kb / 1024.0) + fmt(" / %.1f", f.max_after_kb / 1024.0) +
                                                   fmt(" / %.1f MiB", f.end_kb / 1024.0));
  const auto part = [](long a, long b) { return fmt("%.1f", a / 1024.0) + fmt(" / %.1f MiB", b / 1024.0); };
  row("  of it anonymous, at baseline / max after", part(f.baseline_parts.anon_kb, f.max_after_parts.anon_kb));
  row("  of it file-backed, at baseline / max after", part(f.baseline_parts.file_kb, f.max_after_parts.file_kb));
  row("  glibc's main heap, at baseline / max after", part(f.baseline_parts.heap_kb, f.max_after_parts.heap_kb));
  row("  baseline at", fmt("%.0f s simulated", f.baseline_s));
  long heap_first = f.heap_between_kb.empty() ? 0 : f.heap_between_kb.front(), heap_max = 0;
  for (long kb : f.heap_between_kb) heap_max = std::max(heap_max, kb);
  row("  heap between meals, first / max", fmt("%.0f", heap_first) + fmt(" / %.0f KiB", heap_max));
  row("soak: non-finite trace values", fmt("%.0f", static_cast<double>(f.non_finite)) + fmt(" of %.0f", static_cast<double>(f.trace_values)),
      "0", mark(finite_ok));
  row("soak: ticks outside joint limits", fmt("%.0f", static_cast<double>(f.outside_limits)) + fmt(" of %.0f", static_cast<double>(f.ticks)),
      "0", mark(limits_ok));
  row("  closest to a limit", fmt("%.4f rad", f.min_margin));
  row("  simulated, wall", fmt("%.1f min", f.sim_s / 60) + fmt(" in %.1f min", f.wall_s / 60));
  row("  meals, cycles, steps", fmt("%.0f", f.meals) + fmt(", %.0f", f.cycles) + fmt(", %.0f", f.steps));
  row("  regroups, pauses, go-backs, refusals", fmt("%.0f", f.regroups) + fmt(", %.0f", f.pauses) + fmt(", %.0f", f.go_backs) +
                                                   fmt(", %.0f", f.refusals));
  for (const std::string& e : f.errors) std::fprintf(stderr, "feedsim bench: soak: %s\n", e.c_str());
  out.set("soak_rss_growth", f.growth()).set("soak_non_finite", static_cast<double>(f.non_finite));
  out.set("soak_outside_limits", static_cast<double>(f.outside_limits));
  Json samples = Json::array();
  for (std::size_t i = 0; i < f.samples.size(); ++i) {
    const bench::SoakFigure::Parts& p = f.parts[i];
    samples.push(Json::array().push(f.samples[i].first).push(f.samples[i].second).push(p.anon_kb).push(p.file_kb).push(p.heap_kb));
  }
  Json errors = Json::array();
  for (const std::string& e : f.errors) errors.push(e);
  Json heap = Json::array();
  for (long kb : f.heap_between_kb) heap.push(static_cast<double>(kb));
  return Json::object()
      .set("minutes", o.soak_minutes)
      .set("sim_s", f.sim_s)
      .set("wall_s", f.wall_s)
      .set("meals", f.meals)
      .set("cycles", f.cycles)
      .set("steps", f.steps)
      .set("regroups", f.regroups)
      .set("pauses", f.pauses)
      .set("go_backs", f.go_backs)
      .set("refusals", f.refusals)
      .set("bites", f.bites)
      .set("delivered", f.delivered)
      .set("baseline_s", f.baseline_s)
      .set("rss_baseline_kb", f.baseline_kb)
      .set("rss_max_after_baseline_kb", f.max_after_kb)
      .set("rss_end_kb", f.end_kb)
      .set("rss_peak_kb", f.peak_kb)
      .set("rss_growth", f.growth())
      .set("rss_samples", samples)
      .set("heap_between_meals_kb", heap)
      .set("allocator", std::string("GLIBC_TUNABLES=") + (std::getenv("GLIBC_TUNABLES") ? std::getenv("GLIBC_TUNABLES") : ""))
      .set("trace_rows", static_cast<double>(f.trace_rows))
      .set("trace_values", static_cast<double>(f.trace_values))
      .set("non_finite", static_cast<double>(f.non_finite))
      .set("ticks", static_cast<double>(f.ticks))
      .set("outside_limits", static_cast<double>(f.outside_limits))
      .set("min_limit_margin_rad", f.min_margin < 1e299 ? Json(f.min_margin) : Json())
      .set("errors", errors);
}

}  // namespace feedsim::cli::bench_figures
