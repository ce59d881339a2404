// What every scene's run-loop interface reads (run_loop.hpp): how far it has run and how it
// stands. A scene derives from it and advances the fields in its step(); the accessors are the
// same for all scenes.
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

 protected:
  RunStatus status_ = RunStatus::Running;
  std::string statusMessage_;  // why it ended, if not plainly finished
  double time_ = 0;
  long long steps_ = 0;
  long long sphereSteps_ = 0;
};

}  // namespace rm
