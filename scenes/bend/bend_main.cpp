// bend_test: Scene 2, the three-point bend test of a bonded ribbon (paper 2.3, 3.2).
#include "bend/bend.hpp"
#include "bend/bend_report.hpp"
#include "bend/bend_snapshot.hpp"
#include "common/scene_main.hpp"

int main(int argc, char** argv) {
  rm::BendTestSpec spec;
  // The bend test's own defaults for the shared outputs: side-view frames every 5 ms of
  // simulated time (0.1 mm of travel at the default 0.02 m/s), 1200 x 360, fragments coloured
  // and broken bonds marked; its plot, the force-displacement curve.
  rm::OutputSpec outputs = rm::sideViewOutputs(0.005, 1200, 360);
  outputs.plot = {"scenes/bend/plot_bend.py", rm::kBendPlotFile, false};
  rm::SceneCommand cmd = rm::observedSceneCommand(
      "bend_test",
      "Three-point bend test of a bonded-sphere ribbon (paper 2.3, 3.2): force-displacement "
      "curve, breakage force, broken bonds.",
      spec, outputs, {rm::kBendForceFile, rm::kBendBrokenBondsFile});
  cmd.sphereCount = [&spec] { return static_cast<double>(spec.resolvedRibbon().sphereCount()); };
  cmd.validate = [&] {
    spec.validate();  // without building the world: cheap at any width
    outputs.validate(spec.contactTimeStep());
  };
  cmd.run =
      rm::observedRun<rm::BendTestScene>(spec, outputs, rm::bendTestViewBounds,
                                         rm::bendTestSnapshot, rm::runBendTest, rm::reportBendTest);
  return rm::runSceneMain(argc, argv, cmd);
}
