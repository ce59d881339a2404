// shear_cell: Scene 5, the annular shear cell with sieving between events (paper 2.6, 3.6).
#include <exception>

#include "common/scene_main.hpp"
#include "shear_cell/shear_cell.hpp"
#include "shear_cell/shear_cell_report.hpp"
#include "shear_cell/shear_cell_snapshot.hpp"

int main(int argc, char** argv) {
  rm::ShearCellSpec spec;
  // The cell's own defaults for the shared outputs: a view down the cell's axis (the
  // renderer's side view of the turned snapshot, shear_cell_snapshot.hpp) every 0.25 s; its
  // plot, Table 9's passing per event beside the paper's and the lid's stress per event.
  rm::OutputSpec outputs = rm::sideViewOutputs(0.25, 900, 900);
  outputs.plot = {"scenes/shear_cell/plot_shear_cell.py", rm::kCellPlotFile, false};
  rm::SceneCommand cmd = rm::observedSceneCommand(
      "shear_cell",
      "Annular shear cell (paper 2.6, 3.6): bonded fragments sheared under the mill's stress and "
      "strain, sieved at 3.35 mm between events; Table 9's passing per event.",
      spec, outputs, {rm::kCellEventsFile, rm::kCellShearEventsFile, rm::kCellPassingFile});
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
  cmd.run = rm::observedRun<rm::ShearCellScene>(spec, outputs, rm::shearCellViewBounds,
                                                rm::shearCellSnapshot, rm::runShearCell,
                                                rm::reportShearCell);
  return rm::runSceneMain(argc, argv, cmd);
}
