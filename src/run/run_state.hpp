// The one status vocabulary of runs run as child processes: a scene's summary.json "status",
// a campaign's run folders (campaign_runs.csv) and a chain's stages (chain_stages.csv) all
// take their words from this enum's one name table, and a child's exit code
// (run/exit_codes.hpp) is mapped to it in one place (runStateOfExit).
#pragma once

#include <optional>
#include <string>

#include "run/run_record.hpp"

namespace rm {

enum class RunState {
  // Never started.
  NotRun,   // "not_run": an input did not finish, or a signal came before its turn (chain)
  Missing,  // "missing": its folder holds no run (campaign: not run yet, here or elsewhere)
  // Started, not finished.
  NotFinished,  // "not_finished": no summary: still running, killed or crashed
  Stale,        // "stale": its folder holds another run, or a run of another configuration
  Interrupted,  // "interrupted": stopped by SIGINT/SIGTERM; whole results so far written
  Unstable,     // "unstable": the run went unstable; what it had is written
  Failed,       // "failed": could not start, refused its configuration, or another exit code
  // Finished.
  Finished,                  // "finished": finished, its results whole (exit 0)
  FinishedWithMisses,        // "finished_with_misses": clumped_mill, ribbons that never hit
  FinishedOutsideTolerance,  // "finished_outside_tolerance": calibrate, no trial within it
  Incomplete,                // "incomplete": finished, results incomplete (any other scene)
  Simulated,                 // "simulated": a chain stage run now that finished
  Reused,                    // "reused": a chain stage whose folder held its finished run
};

const char* runStateName(RunState s);
// The state a name stands for (a summary's "status"), or nullopt for a name not in the table.
std::optional<RunState> runStateFromName(const std::string& name);

// A whole result that later stages may read and tables may pool: finished, simulated, reused.
bool isWholeResult(RunState s);

// The exit code of a scene (or any executable of the project) as a state: 0 finished,
// 3 unstable, 4 incomplete, 130 interrupted; -1 (killed by a signal) not_finished; 1, 2 and
// any other code failed.
RunState runStateOfExit(int exitCode);

// A scene's own run status (the scene's loop, run/run_record.hpp) as a state: running at the
// end is interrupted. runStatusName(s) (run/run_record.hpp) is runStateName(runStateOf(s)).
RunState runStateOf(RunStatus s);

}  // namespace rm
