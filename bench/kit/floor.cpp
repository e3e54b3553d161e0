#include "kit/floor.hpp"

#include "feedsim/data_dir.hpp"
#include "kit/clock.hpp"
#include "kit/profile_mark.hpp"

namespace feedsim::bench {

Result<std::unique_ptr<RunWorld>> buildWorld(const std::string& scene, const std::vector<SceneSetting>& settings,
                                             std::optional<int> seed, bool track_contacts) {
  auto def = loadSceneFile(scene, settings);
  if (!def) return def.error();
  if (seed) def->seed = *seed;
  auto model = compileScene(def.value());
  if (!model) return model.error();
  auto w = std::make_unique<RunWorld>();
  w->scene = std::move(model.value());
  w->world = std::make_unique<PhysicsWorld>();
  w->world->trackContacts(track_contacts);
  auto bodies = populateWorld(w->scene, *w->world);
  if (!bodies) return bodies.error();
  const SceneDef& s = w->scene.def;
  if (foodParticleCount(s.food) > 0) w->food.emplace(s.food, s.plate.shape, s.plate.pose.transform(), s.seed, *w->world);
  return w;
}

Result<std::unique_ptr<RunWorld>> buildRunWorld(const RunResult& run, bool track_contacts) {
  return buildWorld(resolvePath(dataDir(), run.scene), run.settings, static_cast<int>(run.seed), track_contacts);
}

Result<FloorRun> replayFloor(const TimedRun& run, bool track_contacts) {
  auto built = buildRunWorld(run.result, track_contacts);
  if (!built) return built.error();
  PhysicsWorld& world = *built.value()->world;
  FloorRun out;
  std::vector<int> phase(run.phases.phases().size());  // the run's phase index -> out.phases'
  for (size_t i = 0; i < phase.size(); ++i) phase[i] = out.phases.index(run.phases.phases()[i].name);
  // The clocks are read only where a stretch of the run's phases ends.
  const auto& sp = run.step_phases;
  size_t next = 0;  // the stretch after the running one
  long long start = 0;
  int current = -1;
  phaseMark();  // the world's building ends
  double wall = wallNow(), cpu = cpuNow();
  const double wall0 = wall, cpu0 = cpu;
  auto close = [&](long long end) {
    phaseMark();
    const double w = wallNow(), c = cpuNow();
    if (current >= 0) out.phases.add(current, end - start, w - wall, c - cpu);
    wall = w;
    cpu = c;
    start = end;
  };
  auto advance = [&](long long step) {  // the stretches starting at `step` begin
    while (next < sp.size() && sp[next].first <= step) current = phase[static_cast<size_t>(sp[next++].second)];
  };
  advance(0);
  auto after_step = [&](long long k) {
    if (next < sp.size() && sp[next].first == k + 1) {
      close(k + 1);
      advance(k + 1);
    }
  };
  if (Status s = run.log.replay(world, 0, -1, after_step); !s.ok()) return s.error();
  close(run.log.steps());
  out.wall_s = wall - wall0;
  out.cpu_s = cpu - cpu0;
  out.steps = run.log.steps();
  out.identical = !run.log.endDigest().empty() && worldDigest(world) == run.log.endDigest();
  return out;
}

}  // namespace feedsim::bench
