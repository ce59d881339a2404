#include "run/run_state.hpp"

#include <array>
#include <utility>

#include "run/exit_codes.hpp"

namespace rm {

namespace {

// The one name table (docs/command-line.md, "Exit codes", and the run tables of
// docs/campaign.md and docs/predict.md use these words).
constexpr std::array<std::pair<RunState, const char*>, 13> kNames = {{
    {RunState::NotRun, "not_run"},
    {RunState::Missing, "missing"},
    {RunState::NotFinished, "not_finished"},
    {RunState::Stale, "stale"},
    {RunState::Interrupted, "interrupted"},
    {RunState::Unstable, "unstable"},
    {RunState::Failed, "failed"},
    {RunState::Finished, "finished"},
    {RunState::FinishedWithMisses, "finished_with_misses"},
    {RunState::FinishedOutsideTolerance, "finished_outside_tolerance"},
    {RunState::Incomplete, "incomplete"},
    {RunState::Simulated, "simulated"},
    {RunState::Reused, "reused"},
}};

}  // namespace

const char* runStateName(RunState s) {
  for (const auto& [state, name] : kNames) {
    if (state == s) return name;
  }
  return "?";
}

std::optional<RunState> runStateFromName(const std::string& name) {
  for (const auto& [state, n] : kNames) {
    if (name == n) return state;
  }
  return std::nullopt;
}

bool isWholeResult(RunState s) {
  return s == RunState::Finished || s == RunState::Simulated || s == RunState::Reused;
}

RunState runStateOfExit(int exitCode) {
  switch (exitCode) {
    case exit_code::kOk:
      return RunState::Finished;
    case exit_code::kUnstable:
      return RunState::Unstable;
    case exit_code::kIncomplete:
      return RunState::Incomplete;
    case exit_code::kInterrupted:
      return RunState::Interrupted;
    case -1:
      return RunState::NotFinished;  // killed by a signal
    default:
      return RunState::Failed;  // kFailure, kBadInput, anything else
  }
}

RunState runStateOf(RunStatus s) {
  switch (s) {
    case RunStatus::Running:
      return RunState::Interrupted;
    case RunStatus::Finished:
      return RunState::Finished;
    case RunStatus::Unstable:
      return RunState::Unstable;
  }
  return RunState::Failed;
}

}  // namespace rm
