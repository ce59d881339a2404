// Stages of a simulated chain: scene runs, each a child process writing into its own folder,
// started once the stages it reads have finished, at most `jobs` at a time. A stage whose
// folder already holds a finished run of exactly the configuration it would run now (the
// scene's resolved --print-config, hashed) is reused instead of run again, unless a stage it
// reads was run again, the caller asks for a rerun, or the files the chain reads from it are
// not the ones it finished with: when a stage finishes, the chain records a hash of each of
// them (and of its summary.json) in the stage's chain_record.json, and a file that is
// missing, edited or unrecorded makes the stage run again.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run/run_state.hpp"

namespace rm {

// A stage's configuration: its scene's spec as a YAML file (written by the spec's own
// registerParams from a spec the chain built in code, so a renamed key or field breaks the
// chain's build), and the --set assignments of keys its spec does not own (the renderer's
// render.enabled, registered by the scene executable's OutputSpec) and of the user's
// --stage-set (which win over the file).
struct StageConfig {
  std::string yaml;               // passed as --config (in a temporary folder); "" for none
  std::vector<std::string> sets;  // passed as --set, in order
};

struct ChainStage {
  std::string name;                // folder under the chain's stages/, e.g. "drop_bottom"
  std::string scene;               // scene executable next to this one, e.g. "drop_test"
  std::string what;                // one line: what the stage simulates
  std::vector<std::string> after;  // names of the stages whose outputs it reads
  // Its configuration, computed when it is about to start (its inputs then exist). Throws
  // std::runtime_error when an input says the stage cannot run.
  std::function<StageConfig()> config;
  std::uint64_t seed = 1;
  // The same configuration with stand-ins for what it reads from earlier stages (their
  // outputs do not exist yet), so it can be checked before any stage runs. Unset: the stage
  // reads nothing upstream and `config` is used.
  std::function<StageConfig()> preview;
  // The files of its folder that later stages and the pipeline read (besides summary.json,
  // which is always recorded).
  std::vector<std::string> outputs;
};

// The file in each stage folder where the chain records the run it accepted: its run id and
// a 64-bit FNV-1a hash of summary.json and of every file in ChainStage::outputs.
inline constexpr const char* kChainRecord = "chain_record.json";

struct StageOutcome {
  // simulated (run now), reused, failed, or not_run (an input did not finish, or a signal
  // came before its turn); run/run_state.hpp.
  RunState status = RunState::NotRun;
  int exit_code = -1;         // the scene's (reused: 0)
  double wall_s = 0;          // of this invocation's run (0 when reused)
  std::string message;        // why it failed or was not run
  std::filesystem::path dir;  // its run folder
  nlohmann::json summary;     // its summary.json (finished runs)
};

struct StageRunOptions {
  std::filesystem::path stagesDir;  // one folder per stage inside
  int jobs = 2;                     // stages at a time
  bool rerun = false;               // run every stage even if its folder holds the same run
  bool progress = true;             // a progress line on stderr every few seconds
};

// Runs (or reuses) every stage in dependency order. Stages must be listed after the stages
// they read. The scenes' stdout and stderr go to <stage>/log.txt; the progress line quotes
// each running stage's latest progress. SIGINT/SIGTERM are forwarded to the running stages,
// which stop and write what they have; later stages are then not run.
std::vector<StageOutcome> runChainStages(const std::vector<ChainStage>& stages,
                                         const StageRunOptions& options);

// Checks every stage's configuration (its `preview`, or `config`, and its seed) by
// running its scene with --print-config, which validates without running or writing. Throws
// std::invalid_argument naming the stage and quoting the scene's message for the first one
// refused; a scene that cannot be started is refused too.
void checkChainStages(const std::vector<ChainStage>& stages);

}  // namespace rm
