// Bend-test throughput: sphere-steps per second of the whole formula-A ribbon (11 x 28
// spheres, 577 bonds) over a fixed number of steps, and a whole one-row test.
// Run: build/bench/bench_bend_test --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "bend_test/bend_test.hpp"

namespace {

void BM_BendTestRibbonA_Steps(benchmark::State& state) {
  rm::BendTestSpec spec;  // formula A defaults: 50 x 20 mm, r 0.9 mm, auto dt 2.4 us
  spec.frame_interval = 0;
  const int steps = static_cast<int>(state.range(0));
  long long sphereSteps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    rm::BendTestScene scene(spec);
    state.ResumeTiming();
    for (int i = 0; i < steps; ++i) scene.step();
    sphereSteps += static_cast<long long>(steps) * scene.ribbon().sphereCount();
    benchmark::DoNotOptimize(scene.peakForce());
  }
  state.counters["sphere_steps_per_s"] =
      benchmark::Counter(static_cast<double>(sphereSteps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BendTestRibbonA_Steps)->Arg(2000)->Unit(benchmark::kMillisecond);

// A whole test of a one-row A strip to the drop (the CI validation case).
void BM_BendTestStripA_Whole(benchmark::State& state) {
  rm::BendTestSpec spec;
  spec.ribbon.width = 1.8e-3;
  spec.ribbon.length = 28.8e-3;
  spec.blade.speed = 0.02;
  spec.frame_interval = 0;
  rm::BendRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  for (auto _ : state) {
    const rm::BendTestResult r = rm::runBendTest(spec, o);
    state.counters["peak_N"] = r.peak_force;
    state.counters["steps"] = static_cast<double>(r.steps);
  }
}
BENCHMARK(BM_BendTestStripA_Whole)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
