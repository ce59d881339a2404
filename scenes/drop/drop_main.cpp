// drop_test: Scene 4, bonded ribbons dropped onto a rigid steel base (paper 2.5, 3.5, Fig. 15).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "drop/drop.hpp"
#include "drop/drop_report.hpp"
#include "drop/drop_snapshot.hpp"
#include "run/exit_codes.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"
#include "scene_outputs.hpp"

int main(int argc, char** argv) {
  rm::DropTestSpec spec;
  // The drop test's own defaults for the shared outputs: side and oblique frames every 1 ms
  // of simulated time (a ribbon's impact and slap-down take ~10-20 ms), VTK every 1 ms when
  // asked for.
  rm::OutputSpec outputs;
  outputs.frames.enabled = true;
  outputs.frames.interval = 1e-3;
  outputs.frames.width = 900;
  outputs.frames.height = 600;
  outputs.frames.view_end = false;
  outputs.frames.view_side = true;
  outputs.frames.view_oblique = true;
  outputs.vtk.interval = 1e-3;
  rm::SceneCommand cmd;
  cmd.name = "drop_test";
  cmd.description =
      "Drop test of bonded-sphere ribbons onto a rigid steel base (paper 2.5, 3.5, Fig. 15): "
      "fragments per ribbon, their masses and sieve sizes, kinetic energy before and after.";
  cmd.seedKey = "run.seed";
  cmd.registerParams = [&](rm::ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
  cmd.outputs = {rm::kDropFragmentsFile, rm::kDropImpactFragmentsFile, rm::kDropRibbonsFile,
                 "frames", "vtk"};
  cmd.sphereCount = [&spec] { return static_cast<double>(spec.resolvedRibbon().sphereCount()); };
  cmd.validate = [&] {
    spec.validate();
    rm::DropTestScene check(spec);
    outputs.validate(spec.contactTimeStep());
  };
  cmd.run = [&spec, &outputs](const rm::RunContext& context) {
    const std::filesystem::path out(context.outDir);
    rm::SceneOutputs observers(out, outputs, rm::dropTestViewBounds(spec));
    rm::DropRunOptions options;
    options.progress = !context.quiet;
    options.observer = [&observers](const rm::DropTestScene& scene) {
      observers.observe(scene.time(), [&scene](double) { return rm::dropTestSnapshot(scene); });
    };
    const rm::DropTestResult r = rm::runDropTest(spec, options);
    const nlohmann::json summary = rm::writeDropTestOutputs(context, spec, r);
    rm::printDropTestReport(spec, r, summary);
    rm::printReportNotes(observers.finish());
    return rm::runExitCode("drop_test", r);
  };
  return rm::runSceneMain(argc, argv, cmd);
}
