// Speed of Scene 1 (clumped mill): whole-case wall time, sphere-steps per second and wall time
// per simulated second, in both impact modes and for the kinematic computation.
//
//   build/bench/bench_clumped_mill                                  # first-impact cases
//   build/bench/bench_clumped_mill --benchmark_filter=Kept/50       # the full kept case (long)
#include <benchmark/benchmark.h>

#include "clumped_mill/clumped_mill.hpp"

namespace {

rm::ClumpedMillSpec caseSpec(int spheresLong, rm::ImpactMode mode, int ribbons) {
  rm::ClumpedMillSpec s;
  s.ribbon.length = spheresLong * s.resolvedRibbon().sphereDiameter();
  s.mode = mode;
  s.feeder.ribbon_count = ribbons;
  return s;
}

void report(benchmark::State& state, const rm::ClumpedMillResult& r) {
  state.counters["wall_s"] = r.wall_seconds;
  state.counters["sim_s"] = r.simulated_time;
  state.counters["sphere_steps_per_s"] = r.wall_seconds > 0 ? r.sphere_steps / r.wall_seconds : 0;
  state.counters["wall_per_sim_s"] = r.simulated_time > 0 ? r.wall_seconds / r.simulated_time : 0;
  state.counters["top_fraction"] = r.summary.top_fraction;
}

void runCase(benchmark::State& state, rm::ImpactMode mode) {
  const auto spec =
      caseSpec(static_cast<int>(state.range(0)), mode, static_cast<int>(state.range(1)));
  rm::RunOptions o;
  o.progress = mode == rm::ImpactMode::Kept;  // kept runs are long: show progress
  rm::ClumpedMillResult r;
  for (auto _ : state) {
    r = rm::runClumpedMill(spec, o);
    benchmark::DoNotOptimize(r.summary.n_hit);
  }
  report(state, r);
}

void FirstImpact(benchmark::State& state) {
  runCase(state, rm::ImpactMode::FirstImpact);
}
void Kinematic(benchmark::State& state) {
  runCase(state, rm::ImpactMode::Kinematic);
}
void Kept(benchmark::State& state) {
  runCase(state, rm::ImpactMode::Kept);
}

}  // namespace

// Args: spheres along the ribbon (28: 50 mm, 56: 100 mm), ribbons fed.
BENCHMARK(FirstImpact)->Args({28, 50})->Args({56, 50})->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(Kinematic)->Args({28, 50})->Args({56, 50})->Unit(benchmark::kMillisecond);
// Kept mode, 10 ribbons (about a minute); /50 is the whole paper case and takes much longer.
BENCHMARK(Kept)->Args({28, 10})->Args({28, 50})->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
