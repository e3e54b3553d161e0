#include "kit/timed_run.hpp"

#include "kit/clock.hpp"
#include "kit/profile_mark.hpp"

namespace feedsim::bench {

std::unique_ptr<TimedRun> runTimed(const std::string& scenario, RunOptions options) {
  auto run = std::make_unique<TimedRun>();
  TimedRun& r = *run;
  const double called = wallNow();
  double last_wall = -1.0, last_cpu = 0.0, first_cpu = 0.0;  // last_wall < 0: no tick yet
  long long last_steps = 0, first_steps = 0;
  int last_phase = -1;
  std::function<bool(const Session&)> user = options.after_tick;
  options.world_log = &r.log;
  options.after_tick = [&](const Session& s) {
    const double wall = wallNow(), cpu = cpuNow();
    const int phase = r.phases.index(s.state());
    const long long steps = r.log.steps();
    if (last_wall < 0.0) {  // the first tick: its wall time includes the set-up (taken off below), its CPU time is not counted
      last_wall = called;
      first_cpu = last_cpu = cpu;
      first_steps = steps;
    }
    if (phase != last_phase) {
      r.step_phases.emplace_back(last_steps, phase);
      phaseMark();
    }
    r.phases.add(phase, steps - last_steps, wall - last_wall, cpu - last_cpu);
    last_wall = wall;
    last_cpu = cpu;
    last_steps = steps;
    last_phase = phase;
    return !user || user(s);
  };
  r.result = runScenario(scenario, options);
  phaseMark();
  if (last_wall >= 0.0) {  // the first tick started when the set-up ended
    r.tick_wall_s = last_wall - called - r.result.setup_time;
    r.phases.add(r.step_phases.front().second, 0, -r.result.setup_time, 0.0);
    r.tick_cpu_s = last_cpu - first_cpu;
    r.wall_steps = last_steps;
    r.cpu_steps = last_steps - first_steps;
  }
  return run;
}

std::pair<long long, long long> phaseSteps(const TimedRun& run, const std::string& name) {
  const auto& sp = run.step_phases;
  for (size_t i = 0; i < sp.size(); ++i) {
    if (run.phases.phases()[static_cast<size_t>(sp[i].second)].name != name) continue;
    return {sp[i].first, i + 1 < sp.size() ? sp[i + 1].first : run.log.steps()};
  }
  return {0, 0};
}

}  // namespace feedsim::bench
