// What every scene's run has in common: how it ended and what it cost. One status type, one
// summary block and one exit-code rule for all scenes.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace rm {

// A scene is Running until it finishes or goes unstable; a run that stops while its scene is
// still Running was interrupted.
enum class RunStatus { Running, Finished, Unstable };
// "interrupted", "finished", "unstable": RunState's words (run/run_state.hpp, runStateOf).
const char* runStatusName(RunStatus s);

struct RunRecord {
  RunStatus status = RunStatus::Running;
  std::string message;  // why it ended, if not plainly finished
  std::uint64_t seed = 0;
  double time_step = 0;        // s
  long long steps = 0;         // world steps taken
  double simulated_time = 0;   // s
  long long sphere_steps = 0;  // spheres alive summed over the steps
  double wall_seconds = 0;     // s
  double cpu_seconds = 0;      // s, process CPU time (the machine may be shared)
};

// Writes the shared block into a scene's summary: status (or `status` when given, e.g.
// "finished_with_misses"), status_message, seed, time_step_s, steps, simulated_time_s,
// wall_s, cpu_s, sphere_steps, sphere_steps_per_s and sphere_steps_per_cpu_s.
void writeRunRecord(nlohmann::json& summary, const RunRecord& r, const std::string& status = "");
// The summary a scene's starts from: "scene" (its name) and the shared block above.
nlohmann::json sceneSummary(const std::string& scene, const RunRecord& r,
                            const std::string& status = "");

// The exit-code rule (run/exit_codes.hpp): unstable 3, interrupted 130, finished but
// `incomplete` 4, else 0; says why on stderr, as "<scene>: ...".
int runExitCode(const std::string& scene, const RunRecord& r, bool incomplete = false,
                const std::string& incompleteWhy = "");

}  // namespace rm
