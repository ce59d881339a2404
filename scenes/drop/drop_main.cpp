// drop_test: Scene 4, bonded ribbons dropped onto a rigid steel base (paper 2.5, 3.5, Fig. 15).
#include "common/scene_main.hpp"
#include "drop/drop.hpp"
#include "drop/drop_report.hpp"
#include "drop/drop_snapshot.hpp"

int main(int argc, char** argv) {
  rm::DropTestSpec spec;
  // The drop test's own defaults for the shared outputs: side and oblique frames every 1 ms
  // of simulated time (a ribbon's impact and slap-down take ~10-20 ms), VTK every 1 ms when
  // asked for; its plot, the fragments' size distribution and each ribbon's shearable fraction.
  rm::OutputSpec outputs = rm::sideViewOutputs(1e-3, 900, 600);
  outputs.frames.view_oblique = true;
  outputs.vtk.interval = 1e-3;
  outputs.plot = {"scenes/drop/plot_drop.py", rm::kDropPlotFile, false};
  rm::SceneCommand cmd = rm::observedSceneCommand(
      "drop_test",
      "Drop test of bonded-sphere ribbons onto a rigid steel base (paper 2.5, 3.5, Fig. 15): "
      "fragments per ribbon, their masses and sieve sizes, kinetic energy before and after.",
      spec, outputs, {rm::kDropFragmentsFile, rm::kDropImpactFragmentsFile, rm::kDropRibbonsFile});
  cmd.sphereCount = [&spec] { return static_cast<double>(spec.resolvedRibbon().sphereCount()); };
  cmd.validate = [&] {
    spec.validate();
    rm::DropTestScene check(spec);
    outputs.validate(spec.contactTimeStep());
  };
  cmd.run =
      rm::observedRun<rm::DropTestScene>(spec, outputs, rm::dropTestViewBounds,
                                         rm::dropTestSnapshot, rm::runDropTest, rm::reportDropTest);
  return rm::runSceneMain(argc, argv, cmd);
}
