// bonded_mill: Scene 3, the stresses and strains on the bars of the bonded-sphere mill
// (paper 2.4, 3.4; Table 8, Figs 12-14).
#include <optional>
#include <string>

#include "bonded_mill/bonded_mill.hpp"
#include "bonded_mill/bonded_mill_report.hpp"
#include "bonded_mill/bonded_mill_snapshot.hpp"
#include "common/scene_main.hpp"

int main(int argc, char** argv) {
  rm::BondedMillSpec spec;
  rm::OutputSpec outputs;
  outputs.plot = {"scenes/bonded_mill/plot_bonded_mill.py", rm::kMillPlotsDir};
  rm::SceneCommand cmd = rm::observedSceneCommand(
      "bonded_mill",
      "Bonded-sphere bar mill (paper 2.4, 3.4): force, contacts and stress on each bar, "
      "shearing events and Table 8's stresses and strains, fragments.",
      spec, outputs,
      {rm::kMillBarSeriesFile, rm::kMillEventsFile, rm::kMillEventStatisticsFile,
       rm::kMillFragmentsFile, rm::kMillTroughExitsFile, rm::kMillConditionsFile,
       rm::kMillEventHistoriesFile});
  cmd.sphereCount = [&] {
    return static_cast<double>(spec.resolvedRibbon().sphereCount()) * spec.release.ribbon_count;
  };
  cmd.validate = [&] {
    spec.validate();
    outputs.validate(spec.timeStep());
  };
  // Before the run, unless --quiet: whether the seed changes anything (noteBondedMillSeed).
  auto run = [](const rm::BondedMillSpec& s, const rm::BondedMillRunOptions& options) {
    if (options.progress) rm::noteBondedMillSeed(s);
    return rm::runBondedMill(s, options);
  };
  // Finished without a shearing event: the Table 8 row is empty, an incomplete result.
  auto incomplete = [](const rm::BondedMillResult& r) {
    return r.stats.events == 0 ? std::optional<std::string>(r.message) : std::nullopt;
  };
  cmd.run = rm::observedRun<rm::BondedMillScene>(spec, outputs, rm::bondedMillViewBounds,
                                                 rm::bondedMillSnapshot, run, rm::reportBondedMill,
                                                 incomplete);
  return rm::runSceneMain(argc, argv, cmd);
}
