// bend_test: Scene 2, the three-point bend test of a bonded ribbon (paper 2.3, 3.2).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "bend/bend.hpp"
#include "bend/bend_snapshot.hpp"
#include "core/config.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"
#include "scene_outputs.hpp"

int main(int argc, char** argv) {
  rm::BendTestSpec spec;
  // The bend test's own defaults for the shared outputs: side-view frames every 5 ms of
  // simulated time (0.1 mm of travel at the default 0.02 m/s), 1200 x 360.
  rm::OutputSpec outputs;
  outputs.frames.enabled = true;
  outputs.frames.interval = 0.005;
  outputs.frames.width = 1200;
  outputs.frames.height = 360;
  outputs.frames.view_end = false;
  outputs.frames.view_side = true;
  rm::SceneCommand cmd;
  cmd.name = "bend_test";
  cmd.description =
      "Three-point bend test of a bonded-sphere ribbon (paper 2.3, 3.2): force-displacement "
      "curve, breakage force, broken bonds.";
  cmd.seedKey = "run.seed";
  cmd.registerParams = [&](rm::ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
  cmd.outputs = {"force_displacement.csv", "broken_bonds.csv", "frames", "vtk",
                 "fig11_force_displacement.png"};
  cmd.sphereCount = [&spec] { return static_cast<double>(spec.resolvedRibbon().sphereCount()); };
  cmd.validate = [&] {
    spec.validate();  // without building the world: cheap at any width
    outputs.validate(spec.contactTimeStep());
  };
  cmd.run = [&spec, &outputs](const rm::RunContext& context) {
    const std::string& outDir = context.outDir;
    // Frames (side view by default: fragments coloured, broken bonds marked) and VTK through
    // the shared scene outputs, as every scene.
    rm::SceneOutputs observers(outDir, outputs, rm::bendTestViewBounds(spec));
    rm::BendRunOptions options;
    options.progress = !context.quiet;
    options.observer = [&observers](const rm::BendTestScene& scene) {
      observers.observe(scene.time(), [&scene](double) { return rm::bendTestSnapshot(scene); });
    };
    const rm::BendTestResult r = rm::runBendTest(spec, options);
    const std::filesystem::path out(outDir);
    rm::writeFileAtomic(out / "force_displacement.csv", rm::forceCsv(r.samples));
    rm::writeFileAtomic(out / "broken_bonds.csv", rm::brokenBondsCsv(r.broken));
    const nlohmann::json summary = rm::bendTestSummaryJson(spec, r);
    rm::writeRunSummary(context, summary);
    const auto& ref = summary["reference"];
    std::printf("bend_test: %s (%s), formula %s, %d spheres, %d bonds\n",
                rm::runStatusName(r.status), r.message.c_str(),
                summary["formula"].get<std::string>().c_str(), r.spheres, r.bonds_total);
    if (r.broken.empty()) {
      std::printf(
          "  no bond broke within the blade's travel: no peak (largest force %.3f N); beam "
          "estimate %.3f N (span %.1f mm), paper %.2f N\n",
          r.peak_force, ref["beam_estimate_peak_nominal_span_N"].get<double>(),
          1e3 * spec.support.span, ref["paper_simulated_peak_N"].get<double>());
    } else {
      std::printf("  peak %.3f N at %.3f mm; beam estimate %.3f N (span %.1f mm), paper %.2f N\n",
                  r.peak_force, 1e3 * r.displacement_at_peak,
                  ref["beam_estimate_peak_nominal_span_N"].get<double>(), 1e3 * spec.support.span,
                  ref["paper_simulated_peak_N"].get<double>());
    }
    std::printf(
        "  elastic slope %.1f N/m; Euler-Bernoulli %.1f N/m (span %.1f mm), %.1f N/m "
        "(effective span %.2f mm)\n",
        r.elastic_slope, ref["euler_bernoulli_slope_nominal_span_N_per_m"].get<double>(),
        1e3 * spec.support.span, ref["euler_bernoulli_slope_effective_span_N_per_m"].get<double>(),
        1e3 * r.effective_span);
    std::printf("  %d bonds broken, %d fragments; dt %.3g s, wall %.1f s, %.3g sphere-steps/s\n",
                static_cast<int>(r.broken.size()), r.fragments, r.bond_time_step, r.wall_seconds,
                summary["sphere_steps_per_s"].get<double>());
    std::printf("  %s\n",
                rm::solverReport(spec.solver.contact_model, r.threads, spec.stepLimits()).c_str());
    for (const auto& note : observers.finish()) std::printf("  %s\n", note.c_str());
    if (outputs.plots) {
      const std::string fig =
          (std::filesystem::path(outDir) / "fig11_force_displacement.png").string();
      if (rm::runPlotScript("scenes/bend/plot_bend.py", {outDir, "--out", fig}) == 0) {
        std::printf("  plot %s\n", fig.c_str());
      } else {
        std::cerr << "bend_test: the plot script failed (results are written)\n";
      }
    }
    return rm::runExitCode("bend_test", r);
  };
  return rm::runSceneMain(argc, argv, cmd);
}
