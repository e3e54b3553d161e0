#include "kit/soak.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <malloc.h>
#include <unistd.h>

#include "feedsim/data_dir.hpp"
#include "feedsim/run.hpp"
#include "kit/clock.hpp"

namespace fs = std::filesystem;

namespace feedsim::bench {
namespace {

// A field printf wrote for a non-finite double: nan, -nan, inf, -inf (any case).
bool nonFinite(std::string f) {
  for (char& c : f) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!f.empty() && (f[0] == '-' || f[0] == '+')) f.erase(0, 1);
  return f == "nan" || f == "inf" || f == "infinity";
}

// Counts the rows, the values and the non-finite values of a trace CSV (the header excepted).
Status scanTrace(const std::string& path, SoakFigure& fig) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot read the soak's trace"};
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    ++fig.trace_rows;
    for (std::size_t at = 0; at <= line.size();) {
      const std::size_t comma = std::min(line.find(',', at), line.size());
      ++fig.trace_values;
      if (nonFinite(line.substr(at, comma - at))) ++fig.non_finite;
      at = comma + 1;
    }
  }
  return {};
}

int countEvents(const RunResult& r, const std::string& kind, const std::string& detail = "") {
  int n = 0;
  for (const SessionEvent& e : r.events) n += e.kind == kind && (detail.empty() || e.detail.find(detail) != std::string::npos);
  return n;
}

}  // namespace

long residentKb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(in >> pages >> resident)) return 0;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

long heapInUseKb() { return static_cast<long>(mallinfo2().uordblks / 1024); }

SoakFigure::Parts residentParts() {
  SoakFigure::Parts p;
  std::ifstream in("/proc/self/status");
  std::string key;
  long kb = 0;
  while (in >> key) {
    if (key == "RssAnon:" && in >> kb) p.anon_kb = kb;
    else if (key == "RssFile:" && in >> kb) p.file_kb = kb;
  }
  p.heap_kb = static_cast<long>(mallinfo2().arena / 1024);
  return p;
}

Result<SoakFigure> measureSoak(const SoakOptions& options) {
  SoakFigure fig;
  const std::string scenario = options.scenario.empty() ? dataPath("bench/scenarios/soak.lua") : options.scenario;
  const double total = 60.0 * options.minutes;
  const double baseline = std::min(60.0 * options.baseline_minutes, total / 2);
  const std::string trace = (fs::temp_directory_path() / ("feedsim-soak-" + std::to_string(getpid()) + ".csv")).string();
  double done = 0.0, next_sample = 0.0;
  const double wall0 = wallNow();
  auto sample = [&](double t) {
    const long kb = residentKb();
    const SoakFigure::Parts parts = residentParts();
    fig.samples.emplace_back(t, kb);
    fig.parts.push_back(parts);
    fig.peak_kb = std::max(fig.peak_kb, kb);
    if (fig.baseline_kb == 0 && t >= baseline) {
      fig.baseline_kb = fig.max_after_kb = kb;  // a soak too short for a later sample: no growth
      fig.baseline_parts = fig.max_after_parts = parts;
      fig.baseline_s = t;
    } else if (fig.baseline_kb > 0) {
      fig.max_after_kb = std::max(fig.max_after_kb, kb);
      SoakFigure::Parts& m = fig.max_after_parts;
      m.anon_kb = std::max(m.anon_kb, parts.anon_kb);
      m.file_kb = std::max(m.file_kb, parts.file_kb);
      m.heap_kb = std::max(m.heap_kb, parts.heap_kb);
    }
    fig.end_kb = kb;
  };
  fig.samples.reserve(static_cast<std::size_t>(total / options.sample_s) + 16);
  fig.parts.reserve(fig.samples.capacity());
  while (done < total) {
    fig.heap_between_kb.push_back(heapInUseKb());  // the previous meal's session and result are gone
    RunOptions o;
    o.seed = static_cast<std::uint64_t>(fig.meals + 1);
    o.write_profile = false;
    o.trace_path = trace;
    o.max_time = total + 60.0;
    o.after_tick = [&](const Session& s) {
      const double t = done + s.time();
      ++fig.ticks;
      const RobotModel& arm = s.scene().arm;
      const Eigen::VectorXd q = s.arm().traceRow().q;
      bool outside = false;
      for (const Joint& j : arm.joints) {
        if (!j.limited || j.q_index < 0 || j.q_index >= q.size()) continue;
        const double v = q[j.q_index];
        outside = outside || !(v >= j.lower && v <= j.upper);
        fig.min_margin = std::min(fig.min_margin, std::min(v - j.lower, j.upper - v));
      }
      fig.outside_limits += outside;
      if (t >= next_sample) {
        sample(t);
        next_sample += options.sample_s;
      }
      return t < total;
    };
    const RunResult r = runScenario(scenario, o);
    ++fig.meals;
    if (r.scene.empty()) return Error{"soak meal " + std::to_string(fig.meals) + " (" + scenario + "): " +
                                      (r.errors.empty() ? "did not start" : r.errors.front())};
    for (const std::string& e : r.errors) fig.errors.push_back("meal " + std::to_string(fig.meals) + ": " + e);
    if (Status s = scanTrace(trace, fig); !s.ok()) return s.error();
    done += r.sim_time;
    fig.cycles += r.cycles;
    fig.steps += r.steps;
    fig.regroups += countEvents(r, "end", "regroup");
    fig.pauses += countEvents(r, "pause");
    fig.go_backs += countEvents(r, "end", "go_back");
    fig.refusals += countEvents(r, "refused");
    fig.bites += static_cast<int>(r.meal.bites.size());
    fig.delivered += r.meal.food.delivered;
    if (!r.errors.empty()) break;  // a failing meal would fail again: the figure reports it
  }
  std::error_code ec;
  fs::remove(trace, ec);
  fig.heap_between_kb.push_back(heapInUseKb());
  sample(done);
  fig.sim_s = done;
  fig.wall_s = wallNow() - wall0;
  return fig;
}

}  // namespace feedsim::bench
