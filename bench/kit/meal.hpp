// The meal and its floor: the default meal (scripts/scenarios/default_meal.lua: the default
// particle count, the scripted user) run until the scenario ends or at most 10 % of the food is
// left on the plate, timed per sequencer state (runTimed), then replayed on the floor
// (replayFloor) in the same process.
#pragma once

#include <memory>
#include <string>

#include "feedsim/error.hpp"
#include "kit/floor.hpp"
#include "kit/timed_run.hpp"

namespace feedsim::bench {

struct MealFigure {
  std::unique_ptr<TimedRun> run;
  FloorRun floor;
  std::string ended_by;   // "scenario" (it ended), "plate" (<= 10 % left on it), "time" (max_sim_s)
  double left_share = 0;  // food on the plate at the end / at the start
  // Real-time factors (simulated s per s) and the overhead (the meal's time per physics step over
  // the floor's), by wall-clock and by CPU time.
  double rtf() const { return run->rtf(); }
  double rtfCpu() const { return run->rtfCpu(); }
  double floorRtf() const { return floor.wall_s > 0 ? run->simTime() / floor.wall_s : 0.0; }
  double floorRtfCpu() const { return floor.cpu_s > 0 ? run->simTime() / floor.cpu_s : 0.0; }
  double overhead() const { return floorRtf() > 0 && rtf() > 0 ? floorRtf() / rtf() : 0.0; }
  double overheadCpu() const { return floorRtfCpu() > 0 && rtfCpu() > 0 ? floorRtfCpu() / rtfCpu() : 0.0; }
};
// Runs `scenario` (default: the default meal) for at most `max_sim_s` simulated seconds
// (0: no limit but the scenario's), then its floor. Errors: the run's (scenario errors, not
// failed expectations) and the replay's.
Result<MealFigure> measureMeal(const std::string& scenario = "", double max_sim_s = 0.0);

}  // namespace feedsim::bench
