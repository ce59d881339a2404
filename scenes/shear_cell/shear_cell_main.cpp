// shear_cell: Scene 5, the annular shear cell with sieving between events (paper 2.6, 3.6).
#include <exception>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "run/exit_codes.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"
#include "scene_outputs.hpp"
#include "shear_cell/shear_cell.hpp"
#include "shear_cell/shear_cell_report.hpp"
#include "shear_cell/shear_cell_snapshot.hpp"

int main(int argc, char** argv) {
  rm::ShearCellSpec spec;
  // The cell's own defaults for the shared outputs: a view down the cell's axis (the
  // renderer's side view of the turned snapshot, shear_cell_snapshot.hpp) every 0.25 s.
  rm::OutputSpec outputs;
  outputs.frames.enabled = true;
  outputs.frames.interval = 0.25;
  outputs.frames.width = 900;
  outputs.frames.height = 900;
  outputs.frames.view_end = false;
  outputs.frames.view_side = true;
  rm::SceneCommand cmd;
  cmd.name = "shear_cell";
  cmd.description =
      "Annular shear cell (paper 2.6, 3.6): bonded fragments sheared under the mill's stress and "
      "strain, sieved at 3.35 mm between events; Table 9's passing per event.";
  cmd.seedKey = "run.seed";
  cmd.registerParams = [&](rm::ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
  cmd.outputs = {rm::kCellEventsFile, rm::kCellShearEventsFile, rm::kCellPassingFile, "frames",
                 "vtk"};
  cmd.sphereCount = [&spec] {
    try {
      return static_cast<double>(spec.maxSpheres());
    } catch (const std::exception&) {
      return 0.0;  // bad feed input: validate() says what is wrong
    }
  };
  cmd.validate = [&] {
    spec.validate();
    rm::ShearCellScene check(spec);
    outputs.validate(spec.timeStep());
  };
  cmd.run = [&spec, &outputs](const rm::RunContext& context) {
    const std::string& outDir = context.outDir;
    rm::SceneOutputs observers(outDir, outputs, rm::shearCellViewBounds(spec));
    rm::ShearCellRunOptions options;
    options.progress = !context.quiet;
    options.observer = [&observers](const rm::ShearCellScene& scene) {
      observers.observe(scene.time(), [&scene](double) { return rm::shearCellSnapshot(scene); });
    };
    const rm::ShearCellResult r = rm::runShearCell(spec, options);
    const nlohmann::json summary = rm::writeShearCellOutputs(context, spec, r);
    rm::printShearCellReport(spec, r, summary);
    rm::printReportNotes(observers.finish());
    return rm::runExitCode("shear_cell", r);
  };
  return rm::runSceneMain(argc, argv, cmd);
}
