// Micro-benchmark of loading the default scene from nothing: the scene file, the JACO2 model and
// its meshes, the plate and the head, and the Bullet world built from them (kit/load.hpp).
#include <benchmark/benchmark.h>

#include "kit/load.hpp"

namespace feedsim::bench {
namespace {

void BM_LoadDefaultScene(benchmark::State& state) {
  for (auto _ : state) {
    auto t = timeLoad();
    if (!t) {
      state.SkipWithError(t.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(t.value());
  }
}
BENCHMARK(BM_LoadDefaultScene)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace feedsim::bench
