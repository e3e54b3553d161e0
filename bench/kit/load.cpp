#include "kit/load.hpp"

#include <chrono>

#include "feedsim/scene_model.hpp"

namespace feedsim::bench {

Result<LoadTime> timeLoad(const std::string& scene) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  LoadTime t;
  const Clock::time_point t0 = Clock::now();
  auto def = loadSceneFile(scene.empty() ? defaultScenePath() : scene);
  if (!def) return def.error();
  const Clock::time_point t1 = Clock::now();
  auto model = compileScene(def.value());
  if (!model) return model.error();
  const Clock::time_point t2 = Clock::now();
  PhysicsWorld world;
  auto bodies = populateWorld(model.value(), world);
  if (!bodies) return bodies.error();
  const Clock::time_point t3 = Clock::now();
  t.scene_ms = ms(t0, t1);
  t.compile_ms = ms(t1, t2);
  t.world_ms = ms(t2, t3);
  return t;
}

}  // namespace feedsim::bench
