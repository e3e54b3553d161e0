// Per-step cost against the number of food particles: one bite (bench/scenarios/bite.lua: the
// arm holds over the settled heap for 1 s, then to_plate, scoop, to_mouth) per count, timed as
// the meal is (runTimed: the whole session, Lua included) and on the floor (replayFloor), and
// the exponent of a power law fitted to the costs.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "feedsim/error.hpp"
#include "feedsim/food.hpp"
#include "feedsim/scene.hpp"
#include "kit/floor.hpp"
#include "kit/timed_run.hpp"

namespace feedsim::bench {

// The food.volume_ml that gives exactly `particles` particles of `def`'s size and packing.
double foodVolumeMl(const FoodDef& def, int particles);
// The scene settings of the sweep for `particles` default-sized particles: their volume, on the
// 13 cm plate (plate.inner_radius = 0.13), where 3000 particles heap in 5 layers as the default
// meal's 1,857 do on the default 10.5 cm plate (there 3000 would stack a 0.5 m column).
std::vector<SceneSetting> heapSettings(int particles);
// Least-squares slope of log y on log x over `points` {x, y} (x, y > 0): the exponent b of
// y ~ x^b. NaN with fewer than two distinct x.
double powerLawExponent(const std::vector<std::pair<double, double>>& points);

// One count's bite. Costs are µs per 1 ms physics step, by wall-clock and (cpu_) CPU time;
// settled: the arm holding over the frozen heap (state "idle"); scoop: state "scoop".
struct BitePoint {
  int particles = 0;
  PhaseTime settled, scoop;              // the session (meal) step
  PhaseTime floor_settled, floor_scoop;  // the floor step
  bool identical = false;                               // the floor replayed the run bit for bit
  std::unique_ptr<TimedRun> run;                        // the bite as run (its log replays it)
  FloorRun floor;                                       // its floor
};
// Runs the bite with `particles` (heapSettings) and replays it. `stop_time` > 0 ends it after that many
// simulated seconds (a shorter measurement). Errors: the run's or the replay's.
Result<BitePoint> measureBite(int particles, double stop_time = 0.0);

}  // namespace feedsim::bench
