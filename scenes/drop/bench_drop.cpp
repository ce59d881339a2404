// Speed of Scene 4 (drop test): wall time per ribbon of a whole reduced drop test (the default
// impact, 4 m/s at 60 deg onto the steel floor, each ribbon from creation until it has settled)
// and its sphere-steps per second, for formula A (308 spheres) and B (1,624 spheres).
//   build/bench/bench_drop --benchmark_filter=B:0   # formula A, one and two ribbons (~10 s)
//   build/bench/bench_drop                          # and one B ribbon (longer)
#include <benchmark/benchmark.h>

#include "drop/drop.hpp"

namespace {

// Args: formula (0 A, 1 B), ribbons. One thread, as the default (solver.threads 1). The time
// column and the rate are per wall second (UseRealTime); the CPU column is the benchmark
// thread's, and the per-ribbon times are the run's own record (run/run_record.hpp).
void Ribbons(benchmark::State& state) {
  rm::DropTestSpec spec;
  spec.formula = state.range(0) == 0 ? rm::Formula::A : rm::Formula::B;
  spec.ribbons = static_cast<int>(state.range(1));
  spec.solver.threads = 1;
  rm::DropRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  rm::DropTestResult r;
  long long sphereSteps = 0;
  for (auto _ : state) {
    r = rm::runDropTest(spec, o);
    sphereSteps += r.sphere_steps;
  }
  const double n = static_cast<double>(r.records.size());
  state.counters["wall_s_per_ribbon"] = n > 0 ? r.wall_seconds / n : 0;
  state.counters["cpu_s_per_ribbon"] = n > 0 ? r.cpu_seconds / n : 0;
  state.counters["steps_per_ribbon"] = n > 0 ? static_cast<double>(r.steps) / n : 0;
  state.counters["shearable"] = r.stats.shearable;
  state.counters["sphere_steps_per_s"] =
      benchmark::Counter(static_cast<double>(sphereSteps), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(Ribbons)
    ->ArgNames({"B", "ribbons"})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
