// Micro-benchmarks of one physics step (PhysicsWorld::step, 1 ms) in the default scene against
// the number of food particles: the heap settled (frozen by the food's sleeping, the arm
// holding), the same heap all awake (what the sleeping saves), and the scoop of a recorded bite
// (bench/scenarios/bite.lua) replayed with contact reporting off and on (its cost).
// items_per_second: physics steps per second of wall time (µs per step = 1e6 / it).
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "feedsim/controller.hpp"
#include "kit/floor.hpp"
#include "kit/scaling.hpp"

namespace feedsim::bench {
namespace {

const double kDt = ControllerDef{}.physics_dt;

std::unique_ptr<RunWorld> heap(benchmark::State& state, int particles) {
  auto w = buildWorld(defaultScenePath(), heapSettings(particles), std::nullopt, false);
  if (!w) {
    state.SkipWithError(w.error().message.c_str());
    return nullptr;
  }
  return std::move(w.value());
}

void perStep(benchmark::State& state, long long steps_per_iteration) {
  state.SetItemsProcessed(state.iterations() * steps_per_iteration);
}

void BM_StepSettled(benchmark::State& state) {
  auto w = heap(state, static_cast<int>(state.range(0)));
  if (!w) return;
  for (auto _ : state) w->world->step(kDt);
  perStep(state, 1);
}
BENCHMARK(BM_StepSettled)->Arg(0)->Arg(100)->Arg(300)->Arg(1000)->Arg(1857)->Arg(3000);

void BM_StepAwake(benchmark::State& state) {
  auto w = heap(state, static_cast<int>(state.range(0)));
  if (!w) return;
  if (w->food)
    for (BodyId b : w->food->bodies()) w->world->thawBody(b);
  for (int i = 0; i < 100; ++i) w->world->step(kDt);  // the stacking settles within a few ms
  for (auto _ : state) w->world->step(kDt);
  perStep(state, 1);
}
BENCHMARK(BM_StepAwake)->Arg(100)->Arg(300)->Arg(1000)->Arg(1857)->Unit(benchmark::kMillisecond);

// One recorded bite per particle count, run once per process.
const TimedRun* bite(benchmark::State& state, int particles) {
  static std::map<int, std::unique_ptr<TimedRun>> runs;
  auto& r = runs[particles];
  if (!r) {
    auto p = measureBite(particles);
    if (!p) {
      state.SkipWithError(p.error().message.c_str());
      return nullptr;
    }
    r = std::move(p->run);
  }
  return r.get();
}

// Args: particles, contact reporting (0 off, 1 on). One iteration: the whole scoop replayed from
// the world as it was at the scoop's start (rebuilt and replayed up to it, untimed).
void BM_ScoopReplay(benchmark::State& state) {
  const TimedRun* run = bite(state, static_cast<int>(state.range(0)));
  if (!run) return;
  const auto [from, to] = phaseSteps(*run, "scoop");
  for (auto _ : state) {
    state.PauseTiming();
    auto w = buildRunWorld(run->result, state.range(1) != 0);
    if (!w) {
      state.SkipWithError(w.error().message.c_str());
      return;
    }
    if (Status s = run->log.replay(*w.value()->world, 0, from); !s.ok()) {
      state.SkipWithError(s.error().message.c_str());
      return;
    }
    state.ResumeTiming();
    if (Status s = run->log.replay(*w.value()->world, from, to); !s.ok()) state.SkipWithError(s.error().message.c_str());
    state.PauseTiming();
    w.value().reset();  // the world's teardown is not timed
    state.ResumeTiming();
  }
  perStep(state, to - from);
}
BENCHMARK(BM_ScoopReplay)
    ->ArgsProduct({{300, 1000, 1857, 3000}, {0, 1}})
    ->ArgNames({"particles", "contacts"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace feedsim::bench
