#include "run/process_pool.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <map>
#include <stdexcept>
#include <thread>

#include "run/child_process.hpp"
#include "run/run_io.hpp"

namespace rm {

void runProcessPool(const ProcessPoolJobs& p) {
  using Clock = std::chrono::steady_clock;
  const std::size_t n = p.after.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (const std::size_t dep : p.after[i]) {
      if (dep >= i) throw std::invalid_argument("process pool: a job reads a later job");
    }
  }
  const int slots = std::max(1, p.jobs);
  shareCoresAmongChildren(std::min(slots, static_cast<int>(std::max<std::size_t>(1, n))));

  enum class Phase { Pending, Running, Ended };
  std::vector<Phase> phase(n, Phase::Pending);
  std::map<pid_t, std::size_t> running;
  std::vector<Clock::time_point> startedAt(n);
  std::size_t ended = 0;
  int forwarded = 0;
  auto end = [&](std::size_t i, const ChildEnd& e) {
    phase[i] = Phase::Ended;
    ++ended;
    if (p.ended) p.ended(i, e);
  };

  while (ended < n) {
    // Every pending job whose inputs have ended has its turn, in order, while a slot is free;
    // after a signal none starts (each ends as not run).
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != Phase::Pending) continue;
      const bool ready = std::all_of(p.after[i].begin(), p.after[i].end(),
                                     [&](std::size_t d) { return phase[d] == Phase::Ended; });
      if (!ready) continue;
      if (interruptRequested()) {
        end(i, ChildEnd{});
        continue;
      }
      if (static_cast<int>(running.size()) >= slots) break;
      const std::optional<ChildCommand> cmd = p.launch(i);
      if (!cmd) {
        phase[i] = Phase::Ended;  // settled by the caller
        ++ended;
        continue;
      }
      const pid_t pid = spawnChild(cmd->args, cmd->log.string());
      if (pid < 0) {
        end(i, ChildEnd{.state = RunState::Failed});
        continue;
      }
      phase[i] = Phase::Running;
      running[pid] = i;
      startedAt[i] = Clock::now();
      if (p.started) p.started(i);
    }
    if (ended >= n) break;
    if (running.empty()) continue;  // a job settled or ended: the next may have its turn now
    while (forwarded < std::min(interruptCount(), 2)) {
      for (const auto& [pid, i] : running) kill(pid, forwarded == 0 ? SIGINT : SIGTERM);
      ++forwarded;
    }
    // Reap only our own children (a caller may run others meanwhile, e.g. --print-config).
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t r = waitpid(it->first, &status, WNOHANG);
      if (r == 0 || (r < 0 && errno == EINTR)) {
        ++it;
        continue;
      }
      const std::size_t i = it->second;
      it = running.erase(it);
      ChildEnd e;
      e.started = true;
      e.exit_code = r > 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      e.state = runStateOfExit(e.exit_code);
      e.wall_s = std::chrono::duration<double>(Clock::now() - startedAt[i]).count();
      end(i, e);
      reaped = true;
    }
    if (reaped) continue;
    std::this_thread::sleep_for(std::chrono::milliseconds(p.poll_ms));
    if (p.tick) p.tick();
  }
}

}  // namespace rm
