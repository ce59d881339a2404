// calibrate: bond strength (and optionally modulus) from a target bend-test breakage force
// (paper 3.2-3.3, Tables 5-7).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bend/calibration.hpp"
#include "bend/calibration_plot.hpp"
#include "core/config.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"
#include "run/run_state.hpp"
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
  cmd.outputs = {"trials.csv",
                 "calibrated_bond.yaml",
                 "calibration.png",
                 "spread.csv",
                 "spread_peaks.csv",
                 "calibrated_bond_normal.yaml",
                 "calibrated_bond_weibull.yaml"};
  cmd.sphereCount = [&spec] {
    const rm::RibbonSpec ribbon = spec.bend.resolvedRibbon();
    const int rows =
        spec.rows > 0 ? std::min(spec.rows, ribbon.spheresWide()) : ribbon.spheresWide();
    return static_cast<double>(ribbon.spheresLong()) * rows * ribbon.layers;
  };
  cmd.validate = [&spec] { spec.validate(); };  // builds nothing
  cmd.run = [&spec](const rm::RunContext& context) {
    const rm::CalibrationResult r = rm::runCalibration(spec, !context.quiet);
    const std::filesystem::path out(context.outDir);
    rm::writeFileAtomic(out / "trials.csv", rm::trialsCsv(r));
    // An interrupted or unstable search, or one where no trial broke a bond, has not chosen a
    // bond: no calibrated_bond.yaml to include.
    if (r.chosen >= 0) {
      rm::writeFileAtomic(out / "calibrated_bond.yaml", rm::chosenBondYaml(spec, r));
    }
    // The spread fit: its trials and peaks, and each distribution's bond beside the best one
    // in calibrated_bond.yaml.
    if (!r.spread.empty()) {
      rm::writeFileAtomic(out / "spread.csv", rm::spreadCsv(r));
      rm::writeFileAtomic(out / "spread_peaks.csv", rm::spreadPeaksCsv(spec, r));
      for (std::size_t k = 0; k < r.spread.size() && r.chosen >= 0; ++k) {
        if (r.spread[k].chosen < 0) continue;
        const std::string name = std::string("calibrated_bond_") +
                                 rm::strengthDistributionName(r.spread[k].distribution) + ".yaml";
        rm::writeFileAtomic(out / name, rm::chosenBondYaml(spec, r, static_cast<int>(k)));
      }
    }
    rm::writeRunSummary(context, rm::calibrationSummaryJson(spec, r));
    std::vector<rm::CalibrationPoint> pts;
    std::vector<std::string> names;
    double lastE = -1;
    for (const auto& t : r.trials) {
      if (t.youngs_modulus != lastE) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "E = %.0f MPa", t.youngs_modulus / 1e6);
        names.push_back(buf);
        lastE = t.youngs_modulus;
      }
      pts.push_back({t.strength, t.peak_force, static_cast<int>(names.size()) - 1});
    }
    rm::writeCalibrationPlot((out / "calibration.png").string(), pts, names, spec.target(),
                             spec.tolerance);
    std::printf("calibrate: target %.3f N +- %.0f %%, %zu trials\n", spec.target(),
                100 * spec.tolerance, r.trials.size());
    for (const auto& t : r.trials) {
      std::printf("  %2d  E %8.3g Pa  strength %8.4g Pa  -> %.4f N  (%+.1f %%)%s\n", t.trial,
                  t.youngs_modulus, t.strength, t.peak_force, 100 * t.relative_error,
                  !t.broke   ? "  no bond broke"
                  : t.within ? "  within"
                             : "");
    }
    std::fputs(rm::spreadReport(spec, r).c_str(), stdout);
    const char* outsideTolerance = rm::runStateName(rm::RunState::FinishedOutsideTolerance);
    if (r.unstable) {
      std::cerr << "calibrate: UNSTABLE: " << r.unstable_message << "\n";
      return rm::exit_code::kUnstable;
    }
    if (r.interrupted) {
      std::cerr << "calibrate: interrupted after " << r.trials.size()
                << " whole trials; no bond chosen (status "
                << rm::runStateName(rm::RunState::Interrupted) << ")\n";
      return rm::exit_code::kInterrupted;
    }
    if (r.chosen < 0) {
      std::cerr << "calibrate: no trial broke a bond within run.max_displacement; no bond chosen "
                   "(status "
                << outsideTolerance << ")\n";
      return rm::exit_code::kIncomplete;
    }
    if (const rm::CalibrationTrial& t = r.trials[r.chosen]; !t.within) {
      std::fprintf(stderr,
                   "calibrate: no trial within tolerance (%.3g %%); the closest, trial %d at "
                   "%+.1f %%, is written to calibrated_bond.yaml marked so (status %s)\n",
                   100 * spec.tolerance, t.trial, 100 * t.relative_error, outsideTolerance);
      return rm::exit_code::kIncomplete;
    }
    if (!r.spread.empty() && !rm::spreadAccepted(r)) {
      std::fprintf(stderr,
                   "calibrate: no spread fit has its peak CoV within the sampling band and its "
                   "mean within tolerance; the closest is written (status %s)\n",
                   outsideTolerance);
      return rm::exit_code::kIncomplete;
    }
    return rm::exit_code::kOk;
  };
  return rm::runSceneMain(argc, argv, cmd);
}
