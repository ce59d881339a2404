// The command line every scene follows:
//   <scene> [--config FILE.yaml]... [--set key.path=value]... [--seed N] --out DIR [--force]
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace rm {

class ParamSet;

// Spheres a run may build unless the user raises limits.max_spheres (docs/command-line.md, "Size
// limit").
constexpr int kDefaultMaxSpheres = 200000;

// What a scene's run function is given.
struct RunContext {
  std::string outDir;
  bool quiet = false;
  std::string runId;       // also written into outDir/config.yaml
  std::string executable;  // the scene's name, written into summary.json ("executable")
};

struct SceneCommand {
  std::string name;         // executable name, e.g. "clumped_mill"
  std::string description;  // one line for --help
  std::string seedKey;      // the key --seed sets, e.g. "run.seed"
  // Entries (files and folders) the scene may write into its output folder, besides
  // config.yaml and summary.json: --force deletes these before a run.
  std::vector<std::string> outputs;
  // Registers every key of the scene's spec (the spec outlives the call to run).
  std::function<void(ParamSet&)> registerParams;
  // The largest number of spheres the resolved spec makes the run hold at once; checked
  // against limits.max_spheres before the spec is validated or anything is built.
  std::function<double()> sphereCount;
  // Checks the resolved spec as a whole (throws std::invalid_argument naming the key); runs
  // before anything is written.
  std::function<void()> validate;
  // Runs the scene with the resolved spec, writing into context.outDir; returns the exit
  // code (run/exit_codes.hpp).
  std::function<int(const RunContext& context)> run;
};

// Installs the interrupt handler, parses the command line, resolves the config (the --config
// files in order, a later one winning key by key, then --set and --seed; any error: message
// and exit code 2, before anything is written), claims the output folder (claimOutputDir),
// writes outDir/config.yaml under a new run id, then calls run and releases the folder.
int runSceneMain(int argc, char** argv, const SceneCommand& command);

// Writes context.outDir/summary.json (atomically) with the run's id and executable added.
void writeRunSummary(const RunContext& context, nlohmann::json summary);

// A file a run writes into its folder: its name there and its text.
struct RunFile {
  std::string name;
  std::string text;
};

// Writes each of `files` into context.outDir, in order, then the summary (writeRunSummary), each
// atomically: what every scene's report writes.
void writeRunOutputs(const RunContext& context, const std::vector<RunFile>& files,
                     const nlohmann::json& summary);

}  // namespace rm
