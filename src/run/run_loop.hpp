// The one run-to-completion loop of every scene: step until the scene is done or a signal
// asks to stop, let observers (frames, VTK) read the scene after every step, and show
// progress (simulated time, rate, time left) on stderr.
//
// A Scene has: bool done() const; RunStatus status() const; const std::string&
// statusMessage() const; void step(); double time() const; long long steps() const;
// long long sphereSteps() const (spheres alive summed over the steps).
#pragma once

#include <cstdint>
#include <ctime>
#include <functional>
#include <string>

#include "run/run_io.hpp"
#include "run/run_record.hpp"

namespace rm {

// What a caller of a scene's run function chooses.
template <class Scene>
struct SceneRunOptions {
  bool progress = true;  // progress lines on stderr
  bool stopOnInterrupt = true;
  // Called with the scene once before the first step and after every step; it may only read
  // the scene (rendering, VTK output), so a run with or without it gives the same numbers.
  std::function<void(const Scene&)> observer;
};

template <class Scene>
struct RunLoop {
  std::string label;     // progress lines, e.g. "clumped_mill"
  double end_time = 0;   // s, the latest the scene can end (for the time-left estimate)
  bool progress = true;  // progress lines on stderr
  bool stop_on_interrupt = true;
  long long progress_every = 256;  // steps between progress checks (a power of two is cheap)
  std::function<void(Scene&)> before_step;                 // e.g. skip idle time
  std::function<void(const Scene&)> observer;              // reads only: numbers unchanged
  std::function<std::string(const Scene&)> progress_text;  // what the progress line adds
  // s, the scene's own end once it knows it (< 0: not yet), replacing end_time's estimate.
  std::function<double(const Scene&)> known_end;

  // What the caller of a scene's run function chose: progress lines, whether a signal stops
  // the run, and the observer (kept if the options have none).
  void apply(const SceneRunOptions<Scene>& options) {
    progress = options.progress;
    stop_on_interrupt = options.stopOnInterrupt;
    if (options.observer) observer = options.observer;
  }

  // run(scene) into a scene's result (a struct derived from RunRecord), with the run's seed
  // and the world's time step (s); the scene's own results are the caller's to fill.
  template <class Result>
  Result runInto(Scene& scene, std::uint64_t seed, double timeStep) const {
    Result r;
    static_cast<RunRecord&>(r) = run(scene);
    r.seed = seed;
    r.time_step = timeStep;
    return r;
  }

  // Runs `scene` to completion; the record's seed and time step are the caller's to fill.
  RunRecord run(Scene& scene) const {
    const std::clock_t cpu0 = std::clock();
    Progress bar(label, end_time, progress);
    RunRecord r;
    if (observer) observer(scene);
    while (!scene.done()) {
      if (stop_on_interrupt && interruptRequested()) break;
      if (before_step) before_step(scene);
      scene.step();
      if (observer) observer(scene);
      if (progress && scene.steps() % progress_every == 0) {
        if (known_end) {
          const double end = known_end(scene);
          if (end >= 0) bar.setEndTime(end);
        }
        bar.update(scene.time(), progress_text ? progress_text(scene) : std::string());
      }
    }
    r.status = scene.status();
    r.message = scene.statusMessage();
    if (r.status == RunStatus::Running) r.message = "interrupted by a signal";
    r.steps = scene.steps();
    r.sphere_steps = scene.sphereSteps();
    r.simulated_time = scene.time();
    r.wall_seconds = bar.wallSeconds();
    r.cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    bar.finish(scene.time(), runStatusName(r.status));
    return r;
  }
};

}  // namespace rm
