// clumped_mill: Scene 1, where and how fast ribbons first hit in the bar mill.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "clumped_mill/clumped_mill.hpp"
#include "clumped_mill/clumped_mill_report.hpp"
#include "clumped_mill/clumped_mill_snapshot.hpp"
#include "core/config.hpp"
#include "run/exit_codes.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"
#include "scene_outputs.hpp"

int main(int argc, char** argv) {
  rm::ClumpedMillSpec spec;
  rm::OutputSpec outputs;  // frames, VTK, plots: observers of the run
  rm::SceneCommand cmd;
  cmd.name = "clumped_mill";
  cmd.description =
      "Clumped-sphere bar mill (paper 2.1, 3.1): first impact of each ribbon, top or bottom, "
      "and its speed.";
  cmd.seedKey = "run.seed";
  cmd.outputs = {rm::kClumpedImpactsFile, rm::kClumpedPlotsDir, "frames", "vtk"};
  cmd.registerParams = [&](rm::ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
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
  cmd.run = [&](const rm::RunContext& context) {
    const std::string& outDir = context.outDir;
    const std::filesystem::path out(outDir);
    rm::SceneOutputs observers(out, outputs, rm::clumpedMillViewBounds(spec));
    rm::RunOptions options;
    options.progress = !context.quiet;
    options.observer = [&observers](const rm::ClumpedMillScene& scene) {
      observers.observe(scene.time(),
                        [&scene](double t) { return rm::clumpedMillSnapshot(scene, t); });
    };
    const rm::ClumpedMillResult r = rm::runClumpedMill(spec, options);
    const nlohmann::json summary = rm::writeClumpedMillOutputs(context, spec, r);
    rm::printClumpedMillReport(context, r, summary);
    rm::printReportNotes(observers.finish());
    if (outputs.plots) {
      const std::string plots = (out / rm::kClumpedPlotsDir).string();
      rm::reportPlotScript("clumped_mill",
                           rm::runPlotScript("scenes/clumped_mill/plot_clumped_mill.py",
                                             {outDir, "--out-dir", plots}),
                           "plots in " + plots);
    }
    const auto& s = r.summary;
    return rm::runExitCode("clumped_mill", r, r.status == rm::RunStatus::Finished && s.n_missed > 0,
                           rm::missesMessage(s) + " (status finished_with_misses)");
  };
  return rm::runSceneMain(argc, argv, cmd);
}
