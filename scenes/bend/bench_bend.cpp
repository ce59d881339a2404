// Bend-test throughput: sphere-steps per (wall) second of the whole formula-A ribbon (11 x 28
// spheres, 577 bonds) and the whole formula-B ribbon (29 x 56 spheres, 3,193 bonds) over a
// fixed number of steps from the start of the test, with the kernel bonds and the constraint
// bonds side by side; Bullet's own ceiling (the A ribbon's spheres on a floor, no bonds); and
// a whole one-row A test.
//   build/bench/bench_bend --benchmark_counters_tabular=true
//   build/bench/bench_bend --benchmark_filter=RibbonA   # the A pair only
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "bend/bend.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/physics_world.hpp"

namespace {

rm::BendTestSpec wholeRibbon(rm::Formula f, rm::BondBackend backend) {
  rm::BendTestSpec spec;
  spec.formula = f;
  spec.bond.backend = backend;
  // Constraint bonds are solved by Bullet's sequential-impulse solver: rigid contacts.
  if (backend == rm::BondBackend::Constraint) spec.solver.contact_model = rm::ContactModel::Rigid;
  return spec;
}

// Args: formula (0 A, 1 B), backend (0 kernel, 1 constraint), steps, threads (the world's).
// Rates are per wall second (UseRealTime), so that runs on 1 and 2 threads compare.
void BM_BendTestRibbon_Steps(benchmark::State& state) {
  const rm::Formula f = state.range(0) == 0 ? rm::Formula::A : rm::Formula::B;
  const auto backend = state.range(1) == 0 ? rm::BondBackend::Kernel : rm::BondBackend::Constraint;
  rm::BendTestSpec spec = wholeRibbon(f, backend);
  spec.solver.threads = static_cast<int>(state.range(3));
  const int steps = static_cast<int>(state.range(2));
  long long sphereSteps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto scene = std::make_unique<rm::BendTestScene>(spec);
    state.ResumeTiming();
    for (int i = 0; i < steps; ++i) scene->step();
    sphereSteps += static_cast<long long>(steps) * scene->ribbon().sphereCount();
    benchmark::DoNotOptimize(scene->peakForce());
    state.PauseTiming();
    scene.reset();
    state.ResumeTiming();
  }
  // Google Benchmark divides a rate counter by the CPU time.
  state.counters["sphere_steps_per_s"] =
      benchmark::Counter(static_cast<double>(sphereSteps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BendTestRibbon_Steps)
    ->ArgNames({"B", "constraint", "steps", "threads"})
    ->Args({0, 0, 4000, 1})
    ->Args({0, 0, 4000, 2})
    ->Args({0, 1, 4000, 1})
    ->Args({1, 0, 1000, 1})
    ->Args({1, 0, 1000, 2})
    ->Args({1, 1, 1000, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

// Bullet's ceiling for this scene: the A ribbon's 308 spheres as separate bodies resting on a
// floor, no bonds, neighbours filtered as bonded pairs are, at the A bond step (2.4 us), with
// the bend test's solver settings.
// Whatever a bond kernel adds comes on top of this.
void BM_BulletCeilingA_Steps(benchmark::State& state) {
  const int steps = static_cast<int>(state.range(0));
  const rm::BendTestSpec spec;  // formula A
  const rm::RibbonSpec ribbon = spec.resolvedRibbon();
  long long sphereSteps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    rm::InteractionSpec contact;
    rm::SolverSpec solver;
    solver.time_step = spec.timeStep();
    solver.broadphase_half_extent = 0.1;
    solver.swept_aabbs = false;  // as the bend test
    solver.series_integration = true;
    auto world = std::make_unique<rm::PhysicsWorld>(contact, solver);
    rm::BodyInfo steel;
    world->addStatic(world->planeShape(Eigen::Vector3d(0, 0, 1), 0), Eigen::Isometry3d::Identity(),
                     steel);
    rm::Shape* sphere = world->sphereShape(ribbon.sphere_radius);
    rm::BodyInfo info;
    info.material = rm::Material::Ribbon;
    info.tag = rm::kBondedSphereTag;
    info.rolling_radius = ribbon.sphere_radius;
    const double m = ribbon.sphereMass();
    const double I = 0.4 * m * ribbon.sphere_radius * ribbon.sphere_radius;
    std::vector<rm::Body*> bodies;
    const int nw = ribbon.spheresWide();
    const auto centres = ribbon.centres();
    for (const Eigen::Vector3d& c : centres) {  // ribbon frame: x across, z along
      bodies.push_back(world->addDynamic(
          sphere, m, Eigen::Vector3d(I, I, I),
          Eigen::Isometry3d(Eigen::Translation3d(c.z(), c.x(), ribbon.sphere_radius)), info));
    }
    for (int i = 0; i < static_cast<int>(bodies.size()); ++i) {
      if ((i + 1) % nw != 0) world->setPairCollides(bodies[i], bodies[i + 1], false);
      if (i + nw < static_cast<int>(bodies.size())) {
        world->setPairCollides(bodies[i], bodies[i + nw], false);
      }
    }
    state.ResumeTiming();
    for (int i = 0; i < steps; ++i) world->step();
    sphereSteps += static_cast<long long>(steps) * static_cast<long long>(bodies.size());
    state.PauseTiming();
    world.reset();
    state.ResumeTiming();
  }
  state.counters["sphere_steps_per_s"] =
      benchmark::Counter(static_cast<double>(sphereSteps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BulletCeilingA_Steps)->Arg(4000)->Unit(benchmark::kMillisecond)->Iterations(1);

// A whole test of a one-row A strip to the drop (the CI validation case).
void BM_BendTestStripA_Whole(benchmark::State& state) {
  rm::BendTestSpec spec;
  spec.ribbon.width = 1.8e-3;
  spec.ribbon.length = 28.8e-3;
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
