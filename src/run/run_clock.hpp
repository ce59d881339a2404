// The clocks a scene reads for what a part of its run cost (a ribbon, a shearing event): the
// wall clock and the process's CPU time, both in seconds from an arbitrary origin. RunLoop
// (run_loop.hpp) times a whole run the same way.
#pragma once

#include <chrono>
#include <ctime>

namespace rm {

inline double wallClockSeconds() {  // s, steady (monotonic) clock
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline double cpuClockSeconds() {  // s, process CPU time (the machine may be shared)
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// Wall and CPU seconds since the last restart() (or construction).
struct CostClock {
  double wall0 = wallClockSeconds();
  double cpu0 = cpuClockSeconds();

  void restart() {
    wall0 = wallClockSeconds();
    cpu0 = cpuClockSeconds();
  }
  double wallSeconds() const { return wallClockSeconds() - wall0; }
  double cpuSeconds() const { return cpuClockSeconds() - cpu0; }
};

}  // namespace rm
