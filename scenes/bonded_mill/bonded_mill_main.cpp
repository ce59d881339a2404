// bonded_mill: Scene 3, the stresses and strains on the bars of the bonded-sphere mill
// (paper 2.4, 3.4; Table 8, Figs 12-14).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bonded_mill/bonded_mill.hpp"
#include "bonded_mill/bonded_mill_snapshot.hpp"
#include "core/config.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"
#include "scene_outputs.hpp"

int main(int argc, char** argv) {
  rm::BondedMillSpec spec;
  rm::OutputSpec outputs;
  rm::SceneCommand cmd;
  cmd.name = "bonded_mill";
  cmd.description =
      "Bonded-sphere bar mill (paper 2.4, 3.4): force, contacts and stress on each bar, "
      "shearing events and Table 8's stresses and strains, fragments.";
  cmd.seedKey = "run.seed";
  cmd.outputs = {"bar_series.csv",      "events.csv", "fragments.csv", "trough_exits.csv",
                 "mill_conditions.csv", "plots",      "frames",        "vtk"};
  cmd.registerParams = [&](rm::ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
  cmd.sphereCount = [&] {
    return static_cast<double>(spec.resolvedRibbon().sphereCount()) * spec.release.ribbon_count;
  };
  cmd.validate = [&] {
    spec.validate();
    outputs.validate(spec.timeStep());
  };
  cmd.run = [&](const rm::RunContext& context) {
    // The seed only draws bond strengths: with the paper's uniform strengths it changes
    // nothing, and a "seed study" would be the same run again and again.
    if (spec.resolvedBond().strength_cov == 0 && !context.quiet) {
      std::fprintf(stderr,
                   "bonded_mill: note: bond.strength_cov is 0, so run.seed changes nothing "
                   "(every seed gives this same run); for run-to-run scatter vary "
                   "mill.initial_phase_deg or bond.strength_cov\n");
    }
    const std::filesystem::path out(context.outDir);
    rm::SceneOutputs observers(out, outputs, rm::bondedMillViewBounds(spec));
    rm::BondedMillRunOptions options;
    options.progress = !context.quiet;
    options.observer = [&observers](const rm::BondedMillScene& scene) {
      observers.observe(scene.time(), [&scene](double) { return rm::bondedMillSnapshot(scene); });
    };
    const rm::BondedMillResult r = rm::runBondedMill(spec, options);
    rm::writeFileAtomic(out / "bar_series.csv", r.series_csv);
    rm::writeFileAtomic(out / "events.csv", rm::shearEventsCsv(r.events));
    rm::writeFileAtomic(out / "fragments.csv", rm::ribbonFragmentsCsv(r.fragments));
    if (spec.trough_sieve.enabled) {
      rm::writeFileAtomic(out / "trough_exits.csv", rm::troughExitsCsv(r.exits));
    }
    rm::writeFileAtomic(out / "mill_conditions.csv", rm::millConditionsCsv(spec, r.stats));
    const nlohmann::json summary = rm::bondedMillSummaryJson(spec, r);
    rm::writeRunSummary(context, summary);
    std::printf(
        "bonded_mill: %s%s%s, %s, %d ribbons (%d spheres, %d of %d bonds broken, %d "
        "fragments)\n",
        rm::runStatusName(r.status), r.message.empty() ? "" : ": ", r.message.c_str(),
        rm::conditionName(spec).c_str(), r.ribbons_released, r.spheres, r.bonds_broken,
        r.bonds_total, static_cast<int>(r.fragments.size()));
    const auto& st = r.stats;
    std::printf("  simulated: %d shearing events (%d still open at the end, left out)\n", st.events,
                st.truncated);
    if (st.events > 0) {
      std::printf(
          "  max stress %.2f kPa, average stress %.3f kPa, t_shear %.4f s, strain %.1f, "
          "theta %.1f deg (h %.2f mm)\n",
          1e-3 * st.max_stress, 1e-3 * st.average_stress, st.t_shear, st.strain, st.theta_deg,
          1e3 * spec.cell_height);
    } else {
      std::printf("  no shearing event: no stress, t_shear or strain (null in summary.json)\n");
    }
    if (summary.contains("paper")) {
      const auto& p = summary["paper"];
      std::printf("  paper Table 8: max %.1f kPa, average %.3f kPa, t_shear %.2f s, strain %.0f\n",
                  p["max_stress_kPa"].get<double>(), p["average_stress_kPa"].get<double>(),
                  p["t_shear_s"].get<double>(), p["strain"].get<double>());
    }
    char roof[32] = "none";
    if (spec.casing.enabled) std::snprintf(roof, sizeof roof, "%.3f m", spec.casing.roof_height);
    std::printf(
        "  highest sphere top %.3f m (mill walls %.3f m, casing roof %s), %lld steps above the "
        "mill walls\n",
        r.highest_sphere_top, 2 * spec.mill.troughRadius(), roof, r.steps_above_mill_walls);
    if (summary.contains("trough_sieve")) {
      std::printf("  trough sieve: %d fragments left the mill (%.1f %% of the mass)\n",
                  summary["trough_sieve"]["exits"].get<int>(),
                  100 * summary["trough_sieve"]["exited_mass_fraction"].get<double>());
    }
    std::printf(
        "  mass %.6g kg made, %.6g kg in fragments; dt %.3g s, wall %.1f s, cpu %.1f s, "
        "%.3g sphere-steps/s\n",
        r.total_mass, r.fragment_mass, r.time_step, r.wall_seconds, r.cpu_seconds,
        summary["sphere_steps_per_s"].get<double>());
    std::printf("  %s\n",
                rm::solverReport(spec.solver.contact_model, r.threads, spec.stepLimits()).c_str());
    for (const auto& note : observers.finish()) std::printf("  %s\n", note.c_str());
    if (outputs.plots) {
      const std::string plots = (out / "plots").string();
      if (rm::runPlotScript("scenes/bonded_mill/plot_bonded_mill.py",
                            {context.outDir, "--out-dir", plots}) == 0) {
        std::printf("  plots in %s\n", plots.c_str());
      } else {
        std::cerr << "bonded_mill: the plot script failed (results are written)\n";
      }
    }
    // Finished without a shearing event: the Table 8 row is empty, an incomplete result.
    return rm::runExitCode("bonded_mill", r, r.stats.events == 0, r.message);
  };
  return rm::runSceneMain(argc, argv, cmd);
}
