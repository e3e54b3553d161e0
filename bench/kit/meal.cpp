#include "kit/meal.hpp"

#include "feedsim/data_dir.hpp"

namespace feedsim::bench {

Result<MealFigure> measureMeal(const std::string& scenario, double max_sim_s) {
  MealFigure m;
  m.ended_by = "scenario";
  RunOptions o;
  o.write_profile = false;
  o.after_tick = [&](const Session& s) {
    const FoodCounts& f = s.meal().food;
    if (f.initial > 0 && f.on_plate <= 0.10 * f.initial) {
      m.ended_by = "plate";
      return false;
    }
    if (max_sim_s > 0 && s.time() >= max_sim_s) {
      m.ended_by = "time";
      return false;
    }
    return true;
  };
  const std::string path = scenario.empty() ? dataPath("scripts/scenarios/default_meal.lua") : scenario;
  m.run = runTimed(path, o);
  const RunResult& r = m.run->result;
  if (!r.errors.empty()) return Error{"meal (" + path + "): " + r.errors.front()};
  const FoodCounts& f = r.meal.food;
  m.left_share = f.initial > 0 ? static_cast<double>(f.on_plate) / f.initial : 0.0;
  auto floor = replayFloor(*m.run, false);
  if (!floor) return floor.error();
  m.floor = std::move(floor.value());
  return m;
}

}  // namespace feedsim::bench
