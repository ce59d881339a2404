// The one scheduler of child processes: the campaign's runs and the chain's stages. It runs
// jobs (scene executables) at most `jobs` at a time, each once the jobs it reads have ended,
// shares the cores among them (shareCoresAmongChildren), forwards SIGINT/SIGTERM to them
// (the first signal as SIGINT, a second as SIGTERM), reaps every child it started, and
// reports each job's end with its exit code mapped to the one status vocabulary
// (run/run_state.hpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "run/run_state.hpp"

namespace rm {

// What one job runs: args[0] with args[1..], its stdout and stderr into `log`.
struct ChildCommand {
  std::vector<std::string> args;
  std::filesystem::path log;
};

// How one job ended.
struct ChildEnd {
  bool started = false;  // a child ran (false: it could not start, or never had its turn)
  int exit_code = -1;    // the child's (-1: killed by a signal, or no child)
  // runStateOfExit(exit_code) for a child; failed when it could not start; not_run when a
  // signal came before its turn.
  RunState state = RunState::NotRun;
  double wall_s = 0;  // s, from its start to its end
};

struct ProcessPoolJobs {
  // after[i]: the jobs that must have ended before job i has its turn (each an earlier job).
  std::vector<std::vector<std::size_t>> after;
  int jobs = 1;  // children at a time
  // Job i's turn (every job it reads has ended, a slot is free, no signal came): the command
  // to run, or nullopt when the caller settles the job without a child (a reused stage, an
  // input that failed). Jobs have their turn in index order.
  std::function<std::optional<ChildCommand>(std::size_t i)> launch;
  // Job i's child has started (optional).
  std::function<void(std::size_t i)> started;
  // Job i has ended: its child exited, it could not start, or a signal came before its turn.
  // Not called for a job that launch settled. Called before any job that reads it has its turn.
  std::function<void(std::size_t i, const ChildEnd& end)> ended;
  // Called about every `poll_ms` while children run (progress lines).
  std::function<void()> tick;
  int poll_ms = 20;
};

// Runs every job to its end (see ProcessPoolJobs); returns once no child is left.
void runProcessPool(const ProcessPoolJobs& p);

}  // namespace rm
