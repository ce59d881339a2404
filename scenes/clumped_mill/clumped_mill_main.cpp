// clumped_mill: Scene 1, where and how fast ribbons first hit in the bar mill.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "clumped_mill/clumped_mill.hpp"
#include "clumped_mill/clumped_mill_report.hpp"
#include "clumped_mill/clumped_mill_snapshot.hpp"
#include "common/scene_main.hpp"

int main(int argc, char** argv) {
  rm::ClumpedMillSpec spec;
  rm::OutputSpec outputs;  // frames, VTK, plots: observers of the run
  outputs.plot = {"scenes/clumped_mill/plot_clumped_mill.py", rm::kClumpedPlotsDir};
  rm::SceneCommand cmd = rm::observedSceneCommand(
      "clumped_mill",
      "Clumped-sphere bar mill (paper 2.1, 3.1): first impact of each ribbon, top or bottom, "
      "and its speed.",
      spec, outputs, {rm::kClumpedImpactsFile});
  cmd.sphereCount = [&] {
    // Kept mode holds every ribbon; first-impact mode those released within one follow time
    // of each other; kinematic mode follows one ribbon at a time.
    const double perRibbon = spec.resolvedRibbon().sphereCount();
    const double all = spec.feeder.ribbon_count;
    const double overlapping = std::ceil(spec.follow_time / spec.feeder.interval) + 1.0;
    const double ribbons = spec.mode == rm::ImpactMode::Kept          ? all
                           : spec.mode == rm::ImpactMode::FirstImpact ? std::min(all, overlapping)
                                                                      : 1.0;
    return perRibbon * ribbons;
  };
  cmd.validate = [&] {
    spec.validate();  // builds nothing
    outputs.validate(spec.solver.time_step);
  };
  // Finished with ribbons that never hit: the split and speeds are of those that did.
  auto incomplete = [](const rm::ClumpedMillResult& r) -> std::optional<std::string> {
    if (r.status != rm::RunStatus::Finished || r.summary.n_missed == 0) return std::nullopt;
    return rm::missesMessage(r.summary) + " (status finished_with_misses)";
  };
  cmd.run = rm::observedRun<rm::ClumpedMillScene>(spec, outputs, rm::clumpedMillViewBounds,
                                                  rm::clumpedMillSnapshot, rm::runClumpedMill,
                                                  rm::reportClumpedMill, incomplete);
  return rm::runSceneMain(argc, argv, cmd);
}
