// shear_cell: Scene 5, the annular shear cell with sieving between events (paper 2.6, 3.6).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"
#include "scene_outputs.hpp"
#include "shear_cell/shear_cell.hpp"
#include "shear_cell/shear_cell_snapshot.hpp"

int main(int argc, char** argv) {
  rm::ShearCellSpec spec;
  // The cell's own defaults for the shared outputs: a view down the cell's axis (the
  // renderer's side view of the turned snapshot, shear_cell_snapshot.hpp) every 0.25 s.
  rm::OutputSpec outputs;
  outputs.frames.enabled = true;
  outputs.frames.interval = 0.25;
  outputs.frames.width = 900;
  outputs.frames.height = 900;
  outputs.frames.view_end = false;
  outputs.frames.view_side = true;
  rm::SceneCommand cmd;
  cmd.name = "shear_cell";
  cmd.description =
      "Annular shear cell (paper 2.6, 3.6): bonded fragments sheared under the mill's stress and "
      "strain, sieved at 3.35 mm between events; Table 9's passing per event.";
  cmd.seedKey = "run.seed";
  cmd.registerParams = [&](rm::ParamSet& p) {
    spec.registerParams(p);
    outputs.registerParams(p);
  };
  cmd.outputs = {"events.csv", "shear_events.csv", "passing_fragments.csv", "frames", "vtk"};
  cmd.sphereCount = [&spec] {
    try {
      return static_cast<double>(spec.maxSpheres());
    } catch (const std::exception&) {
      return 0.0;  // bad feed input: validate() says what is wrong
    }
  };
  cmd.validate = [&] {
    spec.validate();
    rm::ShearCellScene check(spec);
    outputs.validate(spec.timeStep());
  };
  cmd.run = [&spec, &outputs](const rm::RunContext& context) {
    const std::string& outDir = context.outDir;
    rm::SceneOutputs observers(outDir, outputs, rm::shearCellViewBounds(spec));
    rm::ShearCellRunOptions options;
    options.progress = !context.quiet;
    options.observer = [&observers](const rm::ShearCellScene& scene) {
      observers.observe(scene.time(), [&scene](double) { return rm::shearCellSnapshot(scene); });
    };
    const rm::ShearCellResult r = rm::runShearCell(spec, options);
    const std::filesystem::path out(outDir);
    rm::writeFileAtomic(out / "events.csv", rm::shearEventsTableCsv(spec, r));
    rm::writeFileAtomic(out / "shear_events.csv", rm::shearEventsCsv(spec.load.condition, r));
    rm::writeFileAtomic(out / "passing_fragments.csv", rm::passingFragmentsCsv(r.passing));
    const nlohmann::json summary = rm::shearCellSummaryJson(spec, r);
    rm::writeRunSummary(context, summary);
    std::printf("shear_cell: %s (%s), formula %s, condition %s, %d pieces, %d spheres\n",
                rm::runStatusName(r.status), r.message.c_str(),
                summary["formula"].get<std::string>().c_str(), spec.load.condition.c_str(),
                r.pieces, r.spheres);
    std::printf("  %.1f kPa on %.0f mm^2 (%.1f N), %.0f deg per event (strain %.0f)\n",
                1e-3 * r.target_stress, 1e6 * r.load_area, r.lid_force, r.rotation_deg, r.strain);
    const std::vector<double> paper = rm::paperCumulativePassing(spec.load.condition);
    for (const rm::ShearEventRecord& e : r.events) {
      const std::size_t k = static_cast<std::size_t>(e.event - 1);
      std::printf("  event %d: %5.1f %% passed, cumulative %5.1f %% (paper %s), lid %.1f kPa\n",
                  e.event, 100 * e.passing_fraction, 100 * e.cumulative_fraction,
                  k < paper.size() ? std::to_string(static_cast<int>(100 * paper[k])).c_str() : "-",
                  1e-3 * e.normal_stress);
    }
    std::printf("  energy ratio %.2g, dt %.3g s, wall %.1f s, %.3g sphere-steps/s\n",
                r.energy_ratio, r.time_step, r.wall_seconds,
                summary["sphere_steps_per_s"].get<double>());
    std::printf("  %s\n",
                rm::solverReport(spec.solver.contact_model, r.threads, spec.stepLimits()).c_str());
    if (r.set_aside_count > 0) {
      std::printf("  %d pieces (%.3g kg) set aside: longer than %.0f mm\n", r.set_aside_count,
                  r.set_aside_mass, 1e3 * spec.feed.max_longest);
    }
    for (const auto& note : observers.finish()) std::printf("  %s\n", note.c_str());
    return rm::runExitCode("shear_cell", r);
  };
  return rm::runSceneMain(argc, argv, cmd);
}
