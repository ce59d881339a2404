#include "run/run_record.hpp"

#include <iostream>

#include <nlohmann/json.hpp>

#include "run/exit_codes.hpp"
#include "run/run_state.hpp"

namespace rm {

// The words are RunState's (run_state.cpp): one name table for every status a run is given.
const char* runStatusName(RunStatus s) {
  return runStateName(runStateOf(s));
}

void writeRunRecord(nlohmann::json& j, const RunRecord& r, const std::string& status) {
  j["status"] = status.empty() ? runStatusName(r.status) : status;
  if (!r.message.empty()) j["status_message"] = r.message;
  j["seed"] = r.seed;
  j["time_step_s"] = r.time_step;
  j["steps"] = r.steps;
  j["simulated_time_s"] = r.simulated_time;
  j["wall_s"] = r.wall_seconds;
  j["cpu_s"] = r.cpu_seconds;
  j["sphere_steps"] = r.sphere_steps;
  j["sphere_steps_per_s"] = r.wall_seconds > 0 ? r.sphere_steps / r.wall_seconds : 0.0;
  j["sphere_steps_per_cpu_s"] = r.cpu_seconds > 0 ? r.sphere_steps / r.cpu_seconds : 0.0;
}

nlohmann::json sceneSummary(const std::string& scene, const RunRecord& r,
                            const std::string& status) {
  nlohmann::json j;
  j["scene"] = scene;
  writeRunRecord(j, r, status);
  return j;
}

int runExitCode(const std::string& scene, const RunRecord& r, bool incomplete,
                const std::string& incompleteWhy) {
  if (r.status == RunStatus::Unstable) {
    std::cerr << scene << ": UNSTABLE: " << r.message << "\n";
    return exit_code::kUnstable;
  }
  if (r.status == RunStatus::Running) {
    std::cerr << scene << ": interrupted; partial results written\n";
    return exit_code::kInterrupted;
  }
  if (incomplete) {
    std::cerr << scene << ": WARNING: " << incompleteWhy << "\n";
    return exit_code::kIncomplete;
  }
  return exit_code::kOk;
}

}  // namespace rm
