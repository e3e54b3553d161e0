// A scenario run (runScenario) timed tick by tick: each tick's wall time and physics steps go to
// the sequencer state the tick ended in, and a world log records the whole run for the floor
// (floor.hpp). Frames and units as the engine's; times in s.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "feedsim/run.hpp"
#include "feedsim/world_log.hpp"
#include "kit/phase_table.hpp"

namespace feedsim::bench {

struct TimedRun {
  RunResult result;
  WorldLog log;        // every change and physics step, from the built world on
  // The ticks by the sequencer state each ended in: steps, wall and CPU time (the clocks are
  // read once a tick: ~2 µs of the meal's time; the first tick's CPU time is not counted).
  PhaseTable phases;
  // Which phase each physics step belongs to: {first step of a stretch, phase index}, ascending.
  std::vector<std::pair<long long, int>> step_phases;
  double tick_wall_s = 0.0;    // wall time from the end of the set-up to the end of the last tick (s)
  long long wall_steps = 0;    // physics steps in that time
  double tick_cpu_s = 0.0;     // CPU time from the end of the first tick to the end of the last (s)
  long long cpu_steps = 0;     // physics steps in that time
  double simTime() const { return log.simTime(); }
  // Real-time factors: simulated s per wall s, and per CPU s.
  double rtf() const { return tick_wall_s > 0.0 ? stepTime() * static_cast<double>(wall_steps) / tick_wall_s : 0.0; }
  double rtfCpu() const { return tick_cpu_s > 0.0 ? stepTime() * static_cast<double>(cpu_steps) / tick_cpu_s : 0.0; }
  double stepTime() const { return log.steps() > 0 ? log.simTime() / static_cast<double>(log.steps()) : 0.0; }  // s per step
};

// Runs `scenario` with `options` (its world_log and after_tick are set here; an after_tick given
// in `options` still decides when the run ends). A run that could not start has an empty log.
std::unique_ptr<TimedRun> runTimed(const std::string& scenario, RunOptions options);

// The steps [first, end) of the first stretch of phase `name`; {0, 0} when it never ran.
std::pair<long long, long long> phaseSteps(const TimedRun& run, const std::string& name);

}  // namespace feedsim::bench
