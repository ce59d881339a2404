#include "chain/stage_runner.hpp"

#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <thread>

#include "run/campaign.hpp"
#include "run/child_process.hpp"
#include "run/run_io.hpp"

namespace rm {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The last non-empty line of a stage's log, without its "[label] " prefix: the scene's
// latest progress line while it runs, its last message when it has stopped.
std::string lastLogLine(const fs::path& log) {
  if (!fs::exists(log)) return "";
  const std::string text = readFileText(log);
  std::size_t end = text.find_last_not_of("\r\n \t");
  if (end == std::string::npos) return "";
  std::size_t start = text.find_last_of("\r\n", end);
  std::string line = text.substr(start == std::string::npos ? 0 : start + 1, end - start);
  if (!line.empty() && line.front() == '[') {
    const auto close = line.find("] ");
    if (close != std::string::npos) line = line.substr(close + 2);
  }
  return line;
}

std::vector<std::string> sceneArgs(const fs::path& exe, const std::vector<std::string>& sets,
                                   std::uint64_t seed) {
  std::vector<std::string> args = {exe.string()};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  args.insert(args.end(), {"--seed", std::to_string(seed)});
  return args;
}

std::vector<std::string> recordedFiles(const ChainStage& s) {
  std::vector<std::string> files = {"summary.json"};
  files.insert(files.end(), s.outputs.begin(), s.outputs.end());
  return files;
}

// Records the run in `dir` (run id `runId`) as the one the chain accepted for stage s.
void writeStageRecord(const ChainStage& s, const fs::path& dir, const std::string& runId) {
  nlohmann::json files = nlohmann::json::object();
  for (const auto& f : recordedFiles(s)) {
    files[f] = fs::is_regular_file(dir / f) ? nlohmann::json(textHash(readFileText(dir / f)))
                                            : nlohmann::json(nullptr);
  }
  writeFileAtomic(
      dir / kChainRecord,
      nlohmann::json{{"stage", s.name}, {"run_id", runId}, {"fnv1a64", files}}.dump(2) + "\n");
}

// Why the files in `dir` are not the run the chain recorded for stage s (run id `runId`), or
// "" when every file the chain reads is the one the run finished with.
std::string recordMismatch(const ChainStage& s, const fs::path& dir, const std::string& runId) {
  const fs::path rec = dir / kChainRecord;
  if (!fs::exists(rec))
    return std::string("the chain has no record of its files (") + kChainRecord + ")";
  try {
    const nlohmann::json j = nlohmann::json::parse(readFileText(rec));
    if (!j.is_object() || !j.contains("run_id") || j["run_id"] != runId) {
      return std::string(kChainRecord) + " records another run";
    }
    const nlohmann::json& files = j.at("fnv1a64");
    for (const auto& f : recordedFiles(s)) {
      if (!fs::is_regular_file(dir / f)) return f + " is missing";
      if (!files.contains(f) || !files[f].is_string()) return f + " is not in " + kChainRecord;
      if (files[f].get<std::string>() != textHash(readFileText(dir / f))) {
        return f + " is not the file the run finished with (edited since)";
      }
    }
  } catch (const std::exception&) {
    return std::string(kChainRecord) + " is not readable";
  }
  return "";
}

}  // namespace

void checkChainStages(const std::vector<ChainStage>& stages) {
  for (const ChainStage& s : stages) {
    const std::vector<std::string> sets =
        s.preview ? s.preview() : (s.sets ? s.sets() : std::vector<std::string>{});
    std::vector<std::string> args = sceneArgs(executableDir() / s.scene, sets, s.seed);
    args.push_back("--print-config");
    std::string output;
    const int rc = runCapture(args, output);
    if (rc == 0) continue;
    while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
    if (rc == 2) {
      throw std::invalid_argument("stage " + s.name + " (" + s.scene +
                                  ") refuses its configuration: " + output);
    }
    throw std::invalid_argument("stage " + s.name + ": cannot check its configuration: " + args[0] +
                                " --print-config exited with " + std::to_string(rc) +
                                (output.empty() ? "" : ": " + output));
  }
}

std::vector<StageOutcome> runChainStages(const std::vector<ChainStage>& stages,
                                         const StageRunOptions& options) {
  const std::size_t n = stages.size();
  shareCoresAmongChildren(std::min(options.jobs, static_cast<int>(n)));
  std::vector<StageOutcome> out(n);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& dep : stages[i].after) {
      if (!index.count(dep)) {
        throw std::invalid_argument("chain stage " + stages[i].name + " reads " + dep +
                                    ", which is not an earlier stage");
      }
    }
    index[stages[i].name] = i;
    out[i].dir = options.stagesDir / stages[i].name;
  }

  enum class State { Pending, Running, Done };
  std::vector<State> state(n, State::Pending);
  std::map<pid_t, std::size_t> running;
  std::map<std::size_t, Clock::time_point> started;
  std::size_t done = 0;
  int forwarded = 0;
  const auto t0 = Clock::now();
  auto lastProgress = t0;

  // Every stage's start and end is a line on stderr, so a chain shows progress at once.
  auto say = [&](const std::string& line) {
    if (options.progress) std::cerr << "[chain] " << line << "\n";
  };
  auto finish = [&](std::size_t i) {
    state[i] = State::Done;
    ++done;
    const StageOutcome& o = out[i];
    if (o.status == "reused") {
      say(stages[i].name + ": reused (" + o.dir.string() +
          " holds a finished run of the same configuration)");
    } else if (o.status == "simulated") {
      say(stages[i].name + ": simulated in " + formatDuration(o.wall_s));
    } else {
      say(stages[i].name + ": " + o.status + ": " + o.message);
    }
  };
  // Starts stage i, or settles it at once (reused, failed to configure, not run).
  auto start = [&](std::size_t i) {
    const ChainStage& s = stages[i];
    StageOutcome& o = out[i];
    bool inputsReused = true;
    for (const auto& dep : s.after) {
      const StageOutcome& d = out[index[dep]];
      if (d.status != "reused" && d.status != "simulated") {
        o.status = "not_run";
        o.message = "its input " + dep + " did not finish";
        finish(i);
        return;
      }
      inputsReused = inputsReused && d.status == "reused";
    }
    std::vector<std::string> args;
    try {
      args = sceneArgs(executableDir() / s.scene, s.sets ? s.sets() : std::vector<std::string>{},
                       s.seed);
    } catch (const std::exception& e) {
      o.status = "failed";
      o.message = e.what();
      finish(i);
      return;
    }
    // The resolved configuration decides whether the folder's run is this stage's run.
    std::vector<std::string> print = args;
    print.push_back("--print-config");
    std::string resolved;
    if (runCapture(print, resolved) != 0) {
      o.status = "failed";
      o.message = s.scene + " refused its configuration: " + resolved;
      finish(i);
      return;
    }
    CampaignRun run;
    run.out = o.dir;
    run.config_hash = textHash(resolved);
    if (!options.rerun && inputsReused) {
      const CollectedRun c = collectRun(run);
      if (c.status == "finished") {
        const std::string mismatch = recordMismatch(s, o.dir, c.summary.value("run_id", ""));
        if (mismatch.empty()) {
          o.status = "reused";
          o.exit_code = 0;
          o.summary = c.summary;
          finish(i);
          return;
        }
        say(s.name + ": not reused: " + mismatch);
      }
    }
    std::error_code ec;
    fs::create_directories(o.dir, ec);
    fs::remove(o.dir / kChainRecord, ec);  // the record is of the run about to be replaced
    args.insert(args.end(), {"--out", o.dir.string(), "--force"});
    const pid_t pid = spawnChild(args, (o.dir / "log.txt").string());
    if (pid < 0) {
      o.status = "failed";
      o.message = "cannot start " + args[0];
      finish(i);
      return;
    }
    state[i] = State::Running;
    running[pid] = i;
    started[i] = Clock::now();
    say(s.name + ": running " + s.scene + " (log: " + (o.dir / "log.txt").string() + ")");
  };

  while (done < n) {
    // Start what can start, in order; a stage whose inputs failed settles as not run.
    for (std::size_t i = 0; i < n; ++i) {
      if (state[i] != State::Pending) continue;
      bool ready = true;
      for (const auto& dep : stages[i].after) ready = ready && state[index[dep]] == State::Done;
      if (!ready) continue;
      if (interruptRequested()) {
        out[i].status = "not_run";
        out[i].message = "interrupted before it started";
        finish(i);
        continue;
      }
      if (static_cast<int>(running.size()) >= options.jobs) break;
      start(i);
    }
    if (done >= n) break;
    while (forwarded < std::min(interruptCount(), 2)) {
      for (const auto& [pid, i] : running) kill(pid, forwarded == 0 ? SIGINT : SIGTERM);
      ++forwarded;
    }
    int status = 0;
    const pid_t pid = running.empty() ? 0 : waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const std::size_t i = running[pid];
      running.erase(pid);
      StageOutcome& o = out[i];
      o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      o.wall_s = std::chrono::duration<double>(Clock::now() - started[i]).count();
      CampaignRun run;
      run.out = o.dir;
      const CollectedRun c = collectRun(run);
      std::string recordError;
      if (o.exit_code == 0 && c.status == "finished") {
        try {
          writeStageRecord(stages[i], o.dir, c.summary.value("run_id", ""));
        } catch (const std::exception& e) {
          recordError = e.what();
        }
      }
      if (o.exit_code == 0 && c.status == "finished" && recordError.empty()) {
        o.status = "simulated";
        o.summary = c.summary;
      } else if (!recordError.empty()) {
        o.status = "failed";
        o.message = "cannot record its outputs: " + recordError;
      } else {
        o.status = "failed";
        o.message = stages[i].scene + " ended with exit code " + std::to_string(o.exit_code) +
                    " (" + c.status + "): " + lastLogLine(o.dir / "log.txt");
      }
      finish(i);
      continue;
    }
    if (pid < 0 && errno != EINTR) break;  // no children left (should not happen)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto now = Clock::now();
    if (options.progress && !running.empty() &&
        std::chrono::duration<double>(now - lastProgress).count() >= 10.0) {
      lastProgress = now;
      std::string line = "[chain] elapsed " +
                         formatDuration(std::chrono::duration<double>(now - t0).count()) + ", " +
                         std::to_string(done) + "/" + std::to_string(n) + " stages done";
      for (const auto& [p, i] : running) {
        const std::string last = lastLogLine(out[i].dir / "log.txt");
        line += "; " + stages[i].name + ": " + (last.empty() ? "starting" : last);
      }
      std::cerr << line << "\n";
    }
  }
  return out;
}

}  // namespace rm
