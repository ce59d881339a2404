// Speed of Scene 5 (shear cell): steps and sphere-steps per second of the default case (one
// sector: six 6 x 6 pieces of A, 216 spheres, under A, 50 mm, 50 rpm) while the base turns,
// over a fixed number of steps from the start of the first event (the lid has settled onto the
// layer, run.settle_time).
//   build/bench/bench_shear_cell --benchmark_counters_tabular=true   # ~5 s
#include <benchmark/benchmark.h>

#include "shear_cell/shear_cell.hpp"

namespace {

// Arg: threads (the world's; 1 is the default, solver.threads). Iterations are steps; the time
// column and the rates are per wall second (UseRealTime), the CPU column the benchmark
// thread's.
void EventSteps(benchmark::State& state) {
  rm::ShearCellSpec spec;
  spec.solver.threads = static_cast<int>(state.range(0));
  rm::ShearCellScene scene(spec);
  while (scene.currentEvent() == 0 && !scene.done()) scene.step();
  if (scene.done()) {
    state.SkipWithError("the run ended before its first event");
    return;
  }
  const long long steps0 = scene.steps(), sphereSteps0 = scene.sphereSteps();
  for (auto _ : state) scene.step();
  const double steps = static_cast<double>(scene.steps() - steps0);
  state.counters["spheres"] = scene.liveSpheres();
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["sphere_steps_per_s"] = benchmark::Counter(
      static_cast<double>(scene.sphereSteps() - sphereSteps0), benchmark::Counter::kIsRate);
  state.counters["sim_s_per_s"] =
      benchmark::Counter(steps * scene.dt(), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(EventSteps)
    ->ArgName("threads")
    ->Arg(1)
    ->Iterations(2000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
