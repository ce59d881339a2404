// calibrate: bond strength (and optionally modulus) from a target bend-test breakage force
// (paper 3.2-3.3, Tables 5-7).
//
// Not an observed scene (scenes/common/scene_main.hpp): it runs many bend tests, none drawn, so
// its run is its own: the search, its report, its exit code.
#include "bend/calibration.hpp"
#include "bend/calibration_report.hpp"
#include "bend/calibration_spec.hpp"
#include "run/scene_cli.hpp"

int main(int argc, char** argv) {
  rm::CalibrationSpec spec;
  rm::SceneCommand cmd;
  cmd.name = "calibrate";
  cmd.description =
      "Searches the bond strength (for each modulus in a list) until the simulated three-point "
      "bend breakage force is within a tolerance of the target (paper 3.3, Tables 6/7); with "
      "calibration.spread_distributions, also the bond-strength CoV whose ribbons scatter as "
      "Table 5's.";
  cmd.seedKey = "run.seed";
  cmd.registerParams = [&spec](rm::ParamSet& p) { spec.registerParams(p); };
  cmd.outputs = {rm::kCalibrationTrialsFile,    rm::kCalibratedBondFile,
                 rm::kCalibrationPlotFile,      rm::kSpreadFile,
                 rm::kSpreadPeaksFile,          rm::kCalibratedBondNormalFile,
                 rm::kCalibratedBondWeibullFile};
  cmd.sphereCount = [&spec] { return spec.trialSphereCount(); };
  cmd.validate = [&spec] { spec.validate(); };  // builds nothing
  cmd.run = [&spec](const rm::RunContext& context) {
    const rm::CalibrationResult r = rm::runCalibration(spec, !context.quiet);
    rm::reportCalibration(context, spec, r);
    return rm::calibrationExitCode(spec, r);
  };
  return rm::runSceneMain(argc, argv, cmd);
}
