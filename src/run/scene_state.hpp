// What every scene's run-loop interface reads (run_loop.hpp): how far it has run and how it
// stands, and the world's time step and threads its run record takes. A scene derives from it,
// sets dt_ and threads_ when it builds its world, and advances the clock in its step() with
// advanceStep(); the accessors are the same for all scenes.
#pragma once

#include <string>

#include "run/run_record.hpp"

namespace rm {

class SceneState {
 public:
  bool done() const { return status_ != RunStatus::Running; }
  RunStatus status() const { return status_; }
  const std::string& statusMessage() const { return statusMessage_; }
  double time() const { return time_; }                   // s, simulated
  long long steps() const { return steps_; }              // world steps taken
  long long sphereSteps() const { return sphereSteps_; }  // spheres alive summed over steps
  double dt() const { return dt_; }                       // s, the world's (contact) step
  int threads() const { return threads_; }  // -, the world's worker threads (solver.threads)

 protected:
  // One world step taken with `spheres` alive: the clock by dt_, the step and sphere counters.
  void advanceStep(long long spheres) {
    time_ += dt_;
    ++steps_;
    sphereSteps_ += spheres;
  }

  RunStatus status_ = RunStatus::Running;
  std::string statusMessage_;  // why it ended, if not plainly finished
  double time_ = 0;
  long long steps_ = 0;
  long long sphereSteps_ = 0;
  double dt_ = 0;    // s
  int threads_ = 0;  // -
};

}  // namespace rm
