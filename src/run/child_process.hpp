// Child processes: scene executables run by the campaign runner and the simulated prediction
// chain. Each child gets a process group of its own, so a terminal's Ctrl-C reaches only the
// parent, which forwards it once to each child (the child then stops and writes what it has).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace rm {

// The folder of the running executable (the scene executables are next to it in build/bin).
std::filesystem::path executableDir();

// Shares the cores among `jobs` children run at once: unless the user set them, the children's
// OpenMP runtime gets OMP_NUM_THREADS = max(1, cores / jobs) (a scene's solver.threads 0 means
// that many) and, when jobs > 1, OMP_WAIT_POLICY = passive (a thread waiting for work sleeps
// instead of spinning: spinning workers of two children on two cores took the cores from
// each other, a bend test ran 10-20x slower). Results do not depend on the thread count.
void shareCoresAmongChildren(int jobs);

// Starts args[0] with args[1..]. stdout goes to stdoutPath (created or truncated); stderr goes
// there too when stderrToo, else it stays the parent's (a long run's progress lines then show).
// Returns the pid, or -1 if it could not be started.
pid_t spawnChild(const std::vector<std::string>& args, const std::string& stdoutPath,
                 bool stderrToo = true);

// Waits for pid (retrying on EINTR); returns its exit code, or -1 if it was killed by a signal.
int waitChild(pid_t pid);

// Runs args to completion and returns its exit code (-1: not started or killed), with its
// stdout and stderr in output.
int runCapture(const std::vector<std::string>& args, std::string& output);

}  // namespace rm
