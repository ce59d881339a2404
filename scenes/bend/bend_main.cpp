// bend_test: Scene 2, the three-point bend test of a bonded ribbon (paper 2.3, 3.2).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "bend/bend.hpp"
#include "bend/bend_report.hpp"
#include "bend/bend_snapshot.hpp"
#include "core/config.hpp"
#include "run/exit_codes.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"
#include "scene_outputs.hpp"

int main(int argc, char** argv) {
  rm::BendTestSpec spec;
  // The bend test's own defaults for the shared outputs: side-view frames every 5 ms of
  // simulated time (0.1 mm of travel at the default 0.02 m/s), 1200 x 360.
  rm::OutputSpec outputs;
  outputs.frames.enabled = true;
  outputs.frames.interval = 0.005;
  outputs.frames.width = 1200;
  outputs.frames.height = 360;
  outputs.frames.view_end = false;
  outputs.frames.view_side = true;
  rm::SceneCommand cmd;
  cmd.name = "bend_test";
  cmd.description =
      "Three-point bend test of a bonded-sphere ribbon (paper 2.3, 3.2): force-displacement "
      "curve, breakage force, broken bonds.";
  cmd.seedKey = "run.seed";
  cmd.registerParams = [&](rm::ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
  cmd.outputs = {rm::kBendForceFile, rm::kBendBrokenBondsFile, "frames", "vtk", rm::kBendPlotFile};
  cmd.sphereCount = [&spec] { return static_cast<double>(spec.resolvedRibbon().sphereCount()); };
  cmd.validate = [&] {
    spec.validate();  // without building the world: cheap at any width
    outputs.validate(spec.contactTimeStep());
  };
  cmd.run = [&spec, &outputs](const rm::RunContext& context) {
    const std::string& outDir = context.outDir;
    // Frames (side view by default: fragments coloured, broken bonds marked) and VTK through
    // the shared scene outputs, as every scene.
    rm::SceneOutputs observers(outDir, outputs, rm::bendTestViewBounds(spec));
    rm::BendRunOptions options;
    options.progress = !context.quiet;
    options.observer = [&observers](const rm::BendTestScene& scene) {
      observers.observe(scene.time(), [&scene](double) { return rm::bendTestSnapshot(scene); });
    };
    const rm::BendTestResult r = rm::runBendTest(spec, options);
    const nlohmann::json summary = rm::writeBendTestOutputs(context, spec, r);
    rm::printBendTestReport(spec, r, summary);
    rm::printReportNotes(observers.finish());
    if (outputs.plots) {
      const std::string fig = (std::filesystem::path(outDir) / rm::kBendPlotFile).string();
      rm::reportPlotScript("bend_test",
                           rm::runPlotScript("scenes/bend/plot_bend.py", {outDir, "--out", fig}),
                           "plot " + fig);
    }
    return rm::runExitCode("bend_test", r);
  };
  return rm::runSceneMain(argc, argv, cmd);
}
