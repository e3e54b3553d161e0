#include "kit/scaling.hpp"

#include <cmath>
#include <limits>

#include "feedsim/data_dir.hpp"

namespace feedsim::bench {

double foodVolumeMl(const FoodDef& def, int particles) { return particles * foodParticleVolume(def) * 1e6; }

std::vector<SceneSetting> heapSettings(int particles) {
  return {{"plate.inner_radius", 0.13}, {"food.volume_ml", foodVolumeMl(FoodDef{}, particles)}};
}

double powerLawExponent(const std::vector<std::pair<double, double>>& points) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [x, y] : points) {
    if (!(x > 0.0 && y > 0.0)) continue;
    const double lx = std::log(x), ly = std::log(y);
    n += 1;
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double den = n * sxx - sx * sx;
  if (n < 2 || !(std::abs(den) > 1e-12)) return std::numeric_limits<double>::quiet_NaN();
  return (n * sxy - sx * sy) / den;
}

Result<BitePoint> measureBite(int particles, double stop_time) {
  RunOptions o;
  o.write_profile = false;
  o.settings = heapSettings(particles);
  if (stop_time > 0.0) o.after_tick = [stop_time](const Session& s) { return s.time() < stop_time; };
  BitePoint p;
  p.particles = particles;
  p.run = runTimed(dataPath("bench/scenarios/bite.lua"), o);
  const RunResult& r = p.run->result;
  if (!r.errors.empty()) return Error{"bite with " + std::to_string(particles) + " particles: " + r.errors.front()};
  if (r.has_food != (particles > 0) || r.meal.food.initial != particles)
    return Error{"bite: asked for " + std::to_string(particles) + " particles, the run had " + std::to_string(r.meal.food.initial)};
  auto floor = replayFloor(*p.run, false);
  if (!floor) return floor.error();
  p.settled = p.run->phases.get("idle");
  p.scoop = p.run->phases.get("scoop");
  p.floor_settled = floor->phases.get("idle");
  p.floor_scoop = floor->phases.get("scoop");
  p.identical = floor->identical;
  p.floor = std::move(floor.value());
  return p;
}

}  // namespace feedsim::bench
