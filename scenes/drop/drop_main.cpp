// drop_test: Scene 4, bonded ribbons dropped onto a rigid steel base (paper 2.5, 3.5, Fig. 15).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "drop/drop.hpp"
#include "drop/drop_snapshot.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"
#include "scene_outputs.hpp"

int main(int argc, char** argv) {
  rm::DropTestSpec spec;
  // The drop test's own defaults for the shared outputs: side and oblique frames every 1 ms
  // of simulated time (a ribbon's impact and slap-down take ~10-20 ms), VTK every 1 ms when
  // asked for.
  rm::OutputSpec outputs;
  outputs.frames.enabled = true;
  outputs.frames.interval = 1e-3;
  outputs.frames.width = 900;
  outputs.frames.height = 600;
  outputs.frames.view_end = false;
  outputs.frames.view_side = true;
  outputs.frames.view_oblique = true;
  outputs.vtk.interval = 1e-3;
  rm::SceneCommand cmd;
  cmd.name = "drop_test";
  cmd.description =
      "Drop test of bonded-sphere ribbons onto a rigid steel base (paper 2.5, 3.5, Fig. 15): "
      "fragments per ribbon, their masses and sieve sizes, kinetic energy before and after.";
  cmd.seedKey = "run.seed";
  cmd.registerParams = [&](rm::ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
  cmd.outputs = {"fragments.csv", "impact_fragments.csv", "ribbons.csv", "frames", "vtk"};
  cmd.sphereCount = [&spec] { return static_cast<double>(spec.resolvedRibbon().sphereCount()); };
  cmd.validate = [&] {
    spec.validate();
    rm::DropTestScene check(spec);
    outputs.validate(spec.contactTimeStep());
  };
  cmd.run = [&spec, &outputs](const rm::RunContext& context) {
    const std::filesystem::path out(context.outDir);
    rm::SceneOutputs observers(out, outputs, rm::dropTestViewBounds(spec));
    rm::DropRunOptions options;
    options.progress = !context.quiet;
    options.observer = [&observers](const rm::DropTestScene& scene) {
      observers.observe(scene.time(), [&scene](double) { return rm::dropTestSnapshot(scene); });
    };
    const rm::DropTestResult r = rm::runDropTest(spec, options);
    rm::writeFileAtomic(out / "fragments.csv", rm::dropFragmentsCsv(r.records));
    rm::writeFileAtomic(out / "impact_fragments.csv", rm::impactFragmentsCsv(spec, r.records));
    rm::writeFileAtomic(out / "ribbons.csv", rm::dropRibbonsCsv(r.records));
    const nlohmann::json summary = rm::dropTestSummaryJson(spec, r);
    rm::writeRunSummary(context, summary);
    const rm::DropStats& s = r.stats;
    std::printf("drop_test: %s (%s), formula %s at %.2f m/s (%s), %d ribbons of %d spheres\n",
                rm::runStatusName(r.status), r.message.c_str(), rm::formulaName(spec.formula),
                spec.impact.speed, spec.zoneName(), s.ribbons, r.spheres);
    std::printf(
        "  fragments per ribbon %.2f +- %.2f; largest fragment %.1f %% of the ribbon; "
        "bonds broken %.2f %%\n",
        s.fragments_mean, s.fragments_sd, 100 * s.largest_fraction_mean,
        100 * s.bonds_broken_fraction);
    std::printf("  passing 3.35 mm %.2f %%, 1 mm %.2f %% by mass; shearable (<= 20 mm) %.1f %%\n",
                100 * s.passing_3350, 100 * s.passing_1000, 100 * s.shearable);
    std::printf("  kinetic energy after / before %.3f +- %.3f\n", s.energy_ratio_mean,
                s.energy_ratio_sd);
    const auto& cost = summary["cost_per_ribbon"];
    std::printf("  dt %.3g s; per ribbon wall %.2f s, CPU %.2f s; %.3g sphere-steps/s\n",
                r.bond_time_step, cost["wall_s"].get<double>(), cost["cpu_s"].get<double>(),
                summary["sphere_steps_per_s"].get<double>());
    std::printf("  %s\n",
                rm::solverReport(spec.solver.contact_model, r.threads, spec.stepLimits()).c_str());
    for (const auto& note : observers.finish()) std::printf("  %s\n", note.c_str());
    return rm::runExitCode("drop_test", r);
  };
  return rm::runSceneMain(argc, argv, cmd);
}
