#include "run/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <thread>

#include "run/run_io.hpp"

extern char** environ;

namespace rm {

std::filesystem::path executableDir() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path();
}

void shareCoresAmongChildren(int jobs) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int each = std::max(1, cores / std::max(1, jobs));
  ::setenv("OMP_NUM_THREADS", std::to_string(each).c_str(), 0);  // 0: keep the user's
  if (jobs > 1) ::setenv("OMP_WAIT_POLICY", "passive", 0);
}

pid_t spawnChild(const std::vector<std::string>& args, const std::string& stdoutPath,
                 bool stderrToo) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, stdoutPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (stderrToo) posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // A child of its own process group; SIGPIPE back to its default (this process ignores it,
  // and an ignored signal would stay ignored in the child).
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0].c_str(), &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  return rc == 0 ? pid : -1;
}

int waitChild(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int runCapture(const std::vector<std::string>& args, std::string& output) {
  const auto tmp = std::filesystem::temp_directory_path() /
                   ("rm_child_output_" + std::to_string(::getpid()) + ".txt");
  const pid_t pid = spawnChild(args, tmp.string());
  if (pid < 0) return -1;
  const int rc = waitChild(pid);
  output = readFileText(tmp);
  std::filesystem::remove(tmp);
  return rc;
}

}  // namespace rm
