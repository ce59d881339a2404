// clumped_mill: Scene 1, where and how fast ribbons first hit in the bar mill.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "clumped_mill/clumped_mill_run.hpp"
#include "clumped_mill_snapshot.hpp"
#include "core/config.hpp"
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
  cmd.registerParams = [&](rm::ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
  cmd.validate = [&] {
    rm::ClumpedMillScene check(spec);
    outputs.validate(spec.solver.time_step);
  };
  cmd.run = [&](const std::string& outDir, bool quiet) {
    const std::filesystem::path out(outDir);
    rm::SceneOutputs observers(out, outputs, rm::clumpedMillViewBounds(spec));
    rm::RunOptions options;
    options.progress = !quiet;
    options.observer = [&observers](const rm::ClumpedMillScene& scene) {
      observers.observe(scene.time(),
                        [&scene](double t) { return rm::clumpedMillSnapshot(scene, t); });
    };
    const rm::ClumpedMillResult r = rm::runClumpedMill(spec, options);
    rm::writeFileAtomic(out / "impacts.csv", rm::impactsCsv(r.impacts));
    const nlohmann::json summary = rm::clumpedMillSummaryJson(spec, r);
    rm::writeFileAtomic(out / "summary.json", summary.dump(2) + "\n");
    const auto& s = r.summary;
    std::printf("clumped_mill: %s, %s mode, %d ribbons (%d hit, %d missed)\n",
                rm::statusName(r.status), summary["mode"].get<std::string>().c_str(), s.n_released,
                s.n_hit, s.n_missed);
    std::printf("  top impacts    %3d  (%.1f +- %.1f %%), mean speed %.3f m/s (sd %.3f)\n", s.n_top,
                100 * s.top_fraction, 100 * s.top_fraction_se, s.mean_top_speed, s.sd_top_speed);
    std::printf("  bottom impacts %3d  (%.1f %%), mean speed %.3f m/s (sd %.3f)\n", s.n_bottom,
                100 * (1 - s.top_fraction), s.mean_bottom_speed, s.sd_bottom_speed);
    std::printf("  paper (average of its 8 cases): top 30 %%, top speed 2.54 m/s, bottom ~4 m/s\n");
    std::printf("  wall %.1f s, %.3g sphere-steps/s; outputs in %s\n", r.wall_seconds,
                summary["sphere_steps_per_s"].get<double>(), outDir.c_str());
    for (const auto& note : observers.finish()) std::printf("  %s\n", note.c_str());
    if (outputs.plots) {
      const std::string plots = (out / "plots").string();
      if (rm::runPlotScript("plot_clumped_mill.py", {outDir, "--out-dir", plots}) == 0) {
        std::printf("  plots in %s\n", plots.c_str());
      } else {
        std::cerr << "clumped_mill: the plot script failed (results are written)\n";
      }
    }
    if (r.status == rm::RunStatus::Unstable) {
      std::cerr << "clumped_mill: UNSTABLE: " << r.message << "\n";
      return 3;
    }
    if (r.status == rm::RunStatus::Running) {
      std::cerr << "clumped_mill: interrupted; partial results written\n";
      return 130;
    }
    return 0;
  };
  return rm::runSceneMain(argc, argv, cmd);
}
