// Speed of Scene 3 (bonded mill): sphere-steps per second and wall time per simulated second
// with the ribbons in the mill, for both contact laws (contact.model), and the whole default
// case.
//
//   build/bench/bench_bonded_mill --benchmark_filter=Steps     # ribbons in the mill, ~1 min
//   build/bench/bench_bonded_mill --benchmark_filter=WholeCase # A, 50 mm, 50 rpm (long)
#include <benchmark/benchmark.h>

#include "bonded_mill/bonded_mill.hpp"

namespace {

rm::BondedMillSpec spec(int ribbons, rm::ContactModel contacts, int threads = 0) {
  rm::BondedMillSpec s;
  s.solver.threads = threads;
  s.formula = rm::Formula::A;
  s.release.ribbon_count = ribbons;
  s.solver.contact_model = contacts;
  s.release.draws = rm::ReleaseDrawSpec::none();  // the same steps as the earlier figures
  return s;
}

// The steps of the run after every ribbon has been let go and the first has reached the
// trough (0.3 s in: the ribbons then lie in the trough, against each other and the bars).
void Steps(benchmark::State& state) {
  const auto law = state.range(1) == 0 ? rm::ContactModel::Hertz : rm::ContactModel::Rigid;
  rm::BondedMillSpec s =
      spec(static_cast<int>(state.range(0)), law, static_cast<int>(state.range(2)));
  s.duration = 1e3;
  rm::BondedMillScene scene(s);
  while (scene.time() < 0.3 || scene.releasedCount() < s.release.ribbon_count) scene.step();
  const long long steps0 = scene.steps(), sphereSteps0 = scene.sphereSteps();
  for (auto _ : state) scene.step();
  const double n = static_cast<double>(scene.steps() - steps0);
  state.counters["spheres"] = scene.liveSpheres();
  int bonds = 0;
  for (int k = 0; k < scene.releasedCount(); ++k) bonds += scene.ribbon(k).bonds().size();
  state.counters["bonds"] = bonds;
  state.counters["sphere_steps_per_s"] = benchmark::Counter(
      static_cast<double>(scene.sphereSteps() - sphereSteps0), benchmark::Counter::kIsRate);
  state.counters["sim_s_per_s"] = benchmark::Counter(n * scene.dt(), benchmark::Counter::kIsRate);
}

void WholeCase(benchmark::State& state) {
  rm::BondedMillSpec s = spec(8, rm::ContactModel::Hertz);
  rm::BondedMillRunOptions o;
  rm::BondedMillResult r;
  for (auto _ : state) r = rm::runBondedMill(s, o);
  state.counters["cpu_s"] = r.cpu_seconds;
  state.counters["wall_s"] = r.wall_seconds;
  state.counters["sim_s"] = r.simulated_time;
  state.counters["sphere_steps_per_s"] = r.wall_seconds > 0 ? r.sphere_steps / r.wall_seconds : 0;
}

}  // namespace

// Args: ribbons, contact law (0 Hertz: bars on soft capsule contacts, the rest Hertz in the
// world; 1 rigid: every contact Bullet's), threads (0: every core).
BENCHMARK(Steps)
    ->Args({2, 0, 0})
    ->Args({2, 1, 0})
    ->Args({8, 0, 0})
    ->Args({8, 0, 1})
    ->Iterations(20000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(WholeCase)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
