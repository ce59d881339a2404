#include "chain/stage_runner.hpp"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <stdexcept>

#include "chain/stage_contract.hpp"
#include "run/campaign.hpp"
#include "run/child_process.hpp"
#include "run/process_pool.hpp"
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

// A temporary folder for the stages' --config files, removed with everything in it when the
// chain is done with them: they are inputs of the stages, not outputs of the chain, so they
// stay out of the chain's folder (the scenes write the resolved configuration there, as each
// stage's config.yaml).
class ConfigFolder {
 public:
  ConfigFolder() {
    std::string pattern = (fs::temp_directory_path() / "ribbonmill-chain-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) {
      throw std::runtime_error("cannot create a temporary folder for the stages' configurations (" +
                               pattern + ")");
    }
    dir_ = pattern;
  }
  ~ConfigFolder() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  ConfigFolder(const ConfigFolder&) = delete;
  ConfigFolder& operator=(const ConfigFolder&) = delete;

  // Writes stage s's --config file (replacing an earlier one) and returns its path.
  fs::path write(const ChainStage& s, const std::string& yaml) const {
    const fs::path file = dir_ / (s.name + ".yaml");
    writeFileAtomic(file, yaml);
    return file;
  }
  // A scene's message without the "<config file>: " it puts before a message about its
  // configuration as a whole (the file is the chain's, and gone once the chain is done).
  std::string quote(std::string message) const {
    const std::string prefix = dir_.string() + "/";
    for (auto at = message.find(prefix); at != std::string::npos; at = message.find(prefix, at)) {
      const auto end = message.find(".yaml: ", at);
      if (end == std::string::npos) break;
      message.erase(at, end + 7 - at);
    }
    return message;
  }

 private:
  fs::path dir_;
};

// The scene's command line for stage s: its --config file (written into `configs`), its
// --set assignments and its seed.
std::vector<std::string> sceneArgs(const ChainStage& s, const StageConfig& config,
                                   const ConfigFolder& configs) {
  std::vector<std::string> args = {(executableDir() / s.scene).string()};
  if (!config.yaml.empty())
    args.insert(args.end(), {"--config", configs.write(s, config.yaml).string()});
  for (const auto& a : config.sets) args.insert(args.end(), {"--set", a});
  args.insert(args.end(), {"--seed", std::to_string(s.seed)});
  return args;
}

std::vector<std::string> recordedFiles(const ChainStage& s) {
  std::vector<std::string> files = {chain_contract::kSummaryFile};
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
  const ConfigFolder configs;
  for (const ChainStage& s : stages) {
    const StageConfig config = s.preview ? s.preview() : (s.config ? s.config() : StageConfig{});
    std::vector<std::string> args = sceneArgs(s, config, configs);
    args.push_back("--print-config");
    std::string output;
    const int rc = runCapture(args, output);
    if (rc == 0) continue;
    output = configs.quote(output);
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
  std::vector<StageOutcome> out(n);
  const ConfigFolder configs;  // outlives every stage's process (runProcessPool waits for all)
  std::map<std::string, std::size_t> index;
  ProcessPoolJobs pool;
  pool.after.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& dep : stages[i].after) {
      if (!index.count(dep)) {
        throw std::invalid_argument("chain stage " + stages[i].name + " reads " + dep +
                                    ", which is not an earlier stage");
      }
      pool.after[i].push_back(index[dep]);
    }
    index[stages[i].name] = i;
    out[i].dir = options.stagesDir / stages[i].name;
  }

  std::size_t done = 0;
  std::vector<bool> running(n, false);
  const auto t0 = Clock::now();
  auto lastProgress = t0;
  // Every stage's start and end is a line on stderr, so a chain shows progress at once.
  auto say = [&](const std::string& line) {
    if (options.progress) std::cerr << "[chain] " << line << "\n";
  };
  auto settle = [&](std::size_t i, RunState state, const std::string& message) {
    StageOutcome& o = out[i];
    o.status = state;
    o.message = message;
    ++done;
    if (state == RunState::Reused) {
      say(stages[i].name + ": reused (" + o.dir.string() +
          " holds a finished run of the same configuration)");
    } else if (state == RunState::Simulated) {
      say(stages[i].name + ": simulated in " + formatDuration(o.wall_s));
    } else {
      say(stages[i].name + ": " + runStateName(state) + ": " + message);
    }
  };

  pool.jobs = options.jobs;
  pool.poll_ms = 50;
  // Stage i's turn: run it, or settle it at once (reused, failed to configure, not run).
  pool.launch = [&](std::size_t i) -> std::optional<ChildCommand> {
    const ChainStage& s = stages[i];
    StageOutcome& o = out[i];
    bool inputsReused = true;
    for (const auto& dep : s.after) {
      const StageOutcome& d = out[index[dep]];
      if (!isWholeResult(d.status)) {
        settle(i, RunState::NotRun, "its input " + dep + " did not finish");
        return std::nullopt;
      }
      inputsReused = inputsReused && d.status == RunState::Reused;
    }
    std::vector<std::string> args;
    try {
      args = sceneArgs(s, s.config ? s.config() : StageConfig{}, configs);
    } catch (const std::exception& e) {
      settle(i, RunState::Failed, e.what());
      return std::nullopt;
    }
    // The resolved configuration decides whether the folder's run is this stage's run.
    std::vector<std::string> print = args;
    print.push_back("--print-config");
    std::string resolved;
    if (runCapture(print, resolved) != 0) {
      settle(i, RunState::Failed,
             s.scene + " refused its configuration: " + configs.quote(resolved));
      return std::nullopt;
    }
    CampaignRun run;
    run.out = o.dir;
    run.config_hash = textHash(resolved);
    if (!options.rerun && inputsReused) {
      const CollectedRun c = collectRun(run);
      if (c.status == RunState::Finished) {
        const std::string mismatch = recordMismatch(s, o.dir, c.summary.value("run_id", ""));
        if (mismatch.empty()) {
          o.exit_code = 0;
          o.summary = c.summary;
          settle(i, RunState::Reused, "");
          return std::nullopt;
        }
        say(s.name + ": not reused: " + mismatch);
      }
    }
    std::error_code ec;
    fs::create_directories(o.dir, ec);
    fs::remove(o.dir / kChainRecord, ec);  // the record is of the run about to be replaced
    args.insert(args.end(), {"--out", o.dir.string(), "--force"});
    return ChildCommand{args, o.dir / "log.txt"};
  };
  pool.started = [&](std::size_t i) {
    running[i] = true;
    say(stages[i].name + ": running " + stages[i].scene +
        " (log: " + (out[i].dir / "log.txt").string() + ")");
  };
  pool.ended = [&](std::size_t i, const ChildEnd& e) {
    running[i] = false;
    StageOutcome& o = out[i];
    if (!e.started) {
      settle(i, e.state,
             e.state == RunState::Failed
                 ? "cannot start " + (executableDir() / stages[i].scene).string()
                 : std::string("interrupted before it started"));
      return;
    }
    o.exit_code = e.exit_code;
    o.wall_s = e.wall_s;
    CampaignRun run;
    run.out = o.dir;
    const CollectedRun c = collectRun(run);
    if (e.state != RunState::Finished || c.status != RunState::Finished) {
      settle(i, RunState::Failed,
             stages[i].scene + " ended with exit code " + std::to_string(o.exit_code) + " (" +
                 runStateName(c.status) + "): " + configs.quote(lastLogLine(o.dir / "log.txt")));
      return;
    }
    try {
      writeStageRecord(stages[i], o.dir, c.summary.value("run_id", ""));
    } catch (const std::exception& ex) {
      settle(i, RunState::Failed, std::string("cannot record its outputs: ") + ex.what());
      return;
    }
    o.summary = c.summary;
    settle(i, RunState::Simulated, "");
  };
  // A progress line every 10 s quoting each running stage's latest progress.
  pool.tick = [&] {
    const auto now = Clock::now();
    if (!options.progress || std::chrono::duration<double>(now - lastProgress).count() < 10.0) {
      return;
    }
    lastProgress = now;
    std::string line = "[chain] elapsed " +
                       formatDuration(std::chrono::duration<double>(now - t0).count()) + ", " +
                       std::to_string(done) + "/" + std::to_string(n) + " stages done";
    for (std::size_t i = 0; i < n; ++i) {
      if (!running[i]) continue;
      const std::string last = lastLogLine(out[i].dir / "log.txt");
      line += "; " + stages[i].name + ": " + (last.empty() ? "starting" : last);
    }
    std::cerr << line << "\n";
  };
  runProcessPool(pool);
  return out;
}

}  // namespace rm
