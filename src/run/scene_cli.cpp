#include "run/scene_cli.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"

namespace rm {

int runSceneMain(int argc, char** argv, const SceneCommand& command) {
  // First thing: a signal from now on stops the run cleanly instead of killing it half-way.
  installInterruptHandler();
  CLI::App app(command.description, command.name);
  std::vector<std::string> configs;
  std::vector<std::string> sets;
  std::string seed;
  std::string out;
  bool quiet = false;
  bool printConfig = false;
  bool force = false;
  app.add_option("--config", configs,
                 "YAML file of spec keys (default: the embedded case); repeatable, a later file "
                 "winning key by key");
  app.add_option("--set", sets, "override one key: key.path=value (repeatable)");
  app.add_option("--seed", seed, "random seed (sets " + command.seedKey + ")");
  app.add_option("--out", out, "output folder (new or empty, unless --force)");
  app.add_flag("--force", force,
               "reuse a non-empty output folder: first delete what this scene writes there");
  app.add_flag("--quiet", quiet, "no progress lines on stderr");
  app.add_flag("--print-config", printConfig,
               "print the resolved config (every key, unit and range) and exit");
  if (const int rc = exit_code::parseCommandLine(app, argc, argv); rc >= 0) return rc;
  ParamSet params;
  int maxSpheres = kDefaultMaxSpheres;
  command.registerParams(params);
  params.integer("limits.max_spheres", &maxSpheres, "-",
                 "largest number of spheres a run may hold at once; raise it to confirm a "
                 "larger run",
                 1, 2000000000);
  const std::string where = configs.size() == 1 ? configs.front() + ": " : "";
  try {
    for (const auto& config : configs) params.readYamlFile(config);
    for (const auto& s : sets) params.readAssignment(s);
    if (!seed.empty()) params.readAssignment(command.seedKey + "=" + seed, "--seed");
    params.apply();
    if (command.sphereCount) {
      const double n = command.sphereCount();
      if (n > maxSpheres) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3g", n);
        throw std::invalid_argument(
            "this configuration holds about " + std::string(buf) +
            " spheres at once, more than limits.max_spheres = " + std::to_string(maxSpheres) +
            "; check the sizes, or raise limits.max_spheres to confirm");
      }
      if (n > 0.1 * kDefaultMaxSpheres && !quiet) {
        std::cerr << command.name << ": building about " << static_cast<long long>(n)
                  << " spheres\n";
      }
    }
    if (command.validate) command.validate();
  } catch (const ConfigError& e) {
    std::cerr << command.name << ": error: " << e.what() << "\n";
    return exit_code::kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << command.name << ": error: " << where << e.what() << "\n";
    return exit_code::kBadInput;
  }
  if (interruptRequested()) {
    std::cerr << command.name << ": interrupted before the run started; nothing written\n";
    return exit_code::kInterrupted;
  }
  if (printConfig) {
    std::cout << params.toYaml(command.name + " resolved configuration");
    return exit_code::kOk;
  }
  if (out.empty()) {
    std::cerr << command.name << ": error: --out DIR is required\n";
    return exit_code::kBadInput;
  }
  RunContext context{out, quiet, newRunId(), command.name};
  try {
    std::vector<std::string> outputs = command.outputs;
    outputs.insert(outputs.end(), {"config.yaml", "summary.json"});
    // Held until the run ends: a second run into this folder meanwhile is refused.
    claimOutputDir(out, outputs, force, "--force", command.name);
  } catch (const std::exception& e) {
    std::cerr << command.name << ": error: " << e.what() << "\n";
    return exit_code::kBadInput;
  }
  if (interruptRequested()) {
    releaseOutputDir(out);
    std::cerr << command.name << ": interrupted before the run started; nothing written\n";
    return exit_code::kInterrupted;
  }
  int rc = exit_code::kFailure;
  try {
    // The title line names the writer: --force of another executable refuses this run.
    writeFileAtomic(std::filesystem::path(out) / "config.yaml",
                    "# run_id: " + context.runId + "\n" +
                        params.toYaml(command.name + " resolved configuration"));
    rc = command.run(context);
  } catch (const std::exception& e) {
    std::cerr << command.name << ": error: " << e.what() << "\n";
    rc = exit_code::kFailure;
  }
  releaseOutputDir(out);
  return rc;
}

void writeRunSummary(const RunContext& context, nlohmann::json summary) {
  summary["run_id"] = context.runId;
  if (!context.executable.empty()) summary["executable"] = context.executable;
  writeFileAtomic(std::filesystem::path(context.outDir) / "summary.json", summary.dump(2) + "\n");
}

void writeRunOutputs(const RunContext& context, const std::vector<RunFile>& files,
                     const nlohmann::json& summary) {
  for (const RunFile& f : files)
    writeFileAtomic(std::filesystem::path(context.outDir) / f.name, f.text);
  writeRunSummary(context, summary);
}

}  // namespace rm
