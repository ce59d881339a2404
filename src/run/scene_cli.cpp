#include "run/scene_cli.hpp"

#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/config.hpp"
#include "run/run_io.hpp"

namespace rm {

int runSceneMain(int argc, char** argv, const SceneCommand& command) {
  CLI::App app(command.description, command.name);
  std::string config;
  std::vector<std::string> sets;
  std::string seed;
  std::string out;
  bool quiet = false;
  bool printConfig = false;
  app.add_option("--config", config, "YAML file of spec keys (default: the embedded case)");
  app.add_option("--set", sets, "override one key: key.path=value (repeatable)");
  app.add_option("--seed", seed, "random seed (sets " + command.seedKey + ")");
  app.add_option("--out", out, "output folder");
  app.add_flag("--quiet", quiet, "no progress lines on stderr");
  app.add_flag("--print-config", printConfig,
               "print the resolved config (every key, unit and range) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  ParamSet params;
  command.registerParams(params);
  try {
    if (!config.empty()) params.readYamlFile(config);
    for (const auto& s : sets) params.readAssignment(s);
    if (!seed.empty()) params.readAssignment(command.seedKey + "=" + seed, "--seed");
    params.apply();
    if (command.validate) command.validate();
  } catch (const ConfigError& e) {
    std::cerr << command.name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << command.name << ": error: " << (config.empty() ? "" : config + ": ") << e.what()
              << "\n";
    return 2;
  }
  if (printConfig) {
    std::cout << params.toYaml(command.name + " resolved configuration");
    return 0;
  }
  if (out.empty()) {
    std::cerr << command.name << ": error: --out DIR is required\n";
    return 2;
  }
  try {
    prepareOutputDir(out);
    writeFileAtomic(std::filesystem::path(out) / "config.yaml",
                    params.toYaml(command.name + " resolved configuration"));
    installInterruptHandler();
    return command.run(out, quiet);
  } catch (const std::exception& e) {
    std::cerr << command.name << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rm
