// clumped_mill: Scene 1, where and how fast ribbons first hit in the bar mill.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "clumped_mill/clumped_mill_run.hpp"
#include "clumped_mill/clumped_mill_snapshot.hpp"
#include "core/config.hpp"
#include "core/paper_reference.hpp"
#include "core/stats.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"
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
  cmd.outputs = {"impacts.csv", "plots", "frames", "vtk"};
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
    rm::writeFileAtomic(out / "impacts.csv", rm::impactsCsv(r.impacts));
    const nlohmann::json summary = rm::clumpedMillSummaryJson(spec, r);
    rm::writeRunSummary(context, summary);
    const auto& s = r.summary;
    std::printf("clumped_mill: %s, %s mode, %d ribbons (%d hit, %d missed)\n",
                summary["status"].get<std::string>().c_str(),
                summary["mode"].get<std::string>().c_str(), s.n_released, s.n_hit, s.n_missed);
    const rm::Interval ci = rm::wilsonInterval(s.n_top, s.n_hit);
    auto speed = [](int n, double mean, double sd) {
      char buf[64];
      if (n == 0) return std::string("none");
      std::snprintf(buf, sizeof buf, n > 1 ? "%.3f m/s (sd %.3f)" : "%.3f m/s (one hit)", mean, sd);
      return std::string(buf);
    };
    if (s.n_hit > 0) {
      std::printf("  top impacts    %3d  (%.1f %%, 95 %% CI %.1f-%.1f %%), mean speed %s\n",
                  s.n_top, 100 * s.top_fraction, 100 * ci.low, 100 * ci.high,
                  speed(s.n_top, s.mean_top_speed, s.sd_top_speed).c_str());
      std::printf("  bottom impacts %3d  (%.1f %%), mean speed %s\n", s.n_bottom,
                  100 * (1 - s.top_fraction),
                  speed(s.n_bottom, s.mean_bottom_speed, s.sd_bottom_speed).c_str());
    } else {
      std::printf("  no ribbon hit anything: no split, no speeds\n");
    }
    const rm::PaperFirstImpacts& paper = rm::paperFirstImpacts();
    std::printf(
        "  paper (average of its 8 cases): top %.0f %%, top speed %.2f m/s, bottom ~%.0f m/s\n",
        100 * paper.top_fraction, paper.mean_top_speed, paper.mean_bottom_speed);
    std::printf("  wall %.1f s, %.3g sphere-steps/s; outputs in %s\n", r.wall_seconds,
                summary["sphere_steps_per_s"].get<double>(), outDir.c_str());
    for (const auto& note : observers.finish()) std::printf("  %s\n", note.c_str());
    if (outputs.plots) {
      const std::string plots = (out / "plots").string();
      if (rm::runPlotScript("scenes/clumped_mill/plot_clumped_mill.py",
                            {outDir, "--out-dir", plots}) == 0) {
        std::printf("  plots in %s\n", plots.c_str());
      } else {
        std::cerr << "clumped_mill: the plot script failed (results are written)\n";
      }
    }
    return rm::runExitCode("clumped_mill", r, r.status == rm::RunStatus::Finished && s.n_missed > 0,
                           rm::missesMessage(s) + " (status finished_with_misses)");
  };
  return rm::runSceneMain(argc, argv, cmd);
}
