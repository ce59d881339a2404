// The command line every scene follows:
//   <scene> [--config FILE.yaml] [--set key.path=value]... [--seed N] --out DIR
#pragma once

#include <functional>
#include <string>

namespace rm {

class ParamSet;

struct SceneCommand {
  std::string name;         // executable name, e.g. "clumped_mill"
  std::string description;  // one line for --help
  std::string seedKey;      // the key --seed sets, e.g. "run.seed"
  // Registers every key of the scene's spec (the spec outlives the call to run).
  std::function<void(ParamSet&)> registerParams;
  // Checks the resolved spec as a whole (throws std::invalid_argument naming the key); runs
  // before anything is written.
  std::function<void()> validate;
  // Runs the scene with the resolved spec, writing into outDir; returns the exit code.
  std::function<int(const std::string& outDir, bool quiet)> run;
};

// Parses the command line, resolves the config (any error: message and exit code 2, before
// anything is written), writes outDir/config.yaml, then calls run.
int runSceneMain(int argc, char** argv, const SceneCommand& command);

}  // namespace rm
