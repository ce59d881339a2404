#include "bend/calibration_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bend/calibration_plot.hpp"
#include "core/config.hpp"
#include "core/paper_reference.hpp"
#include "core/stats.hpp"
#include "run/exit_codes.hpp"
#include "run/run_state.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"

namespace rm {

std::string trialsCsv(const CalibrationResult& r) {
  std::ostringstream out;
  out << "trial,youngs_modulus_Pa,bond_strength_Pa,peak_force_N,elastic_slope_N_per_m,"
         "relative_error,bond_broke,within_tolerance,chosen\n";
  char buf[256];
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const CalibrationTrial& t = r.trials[i];
    std::snprintf(buf, sizeof buf, "%d,%.6g,%.6g,%.5f,%.4f,%.5f,%d,%d,%d\n", t.trial,
                  t.youngs_modulus, t.strength, t.peak_force, t.elastic_slope, t.relative_error,
                  t.broke ? 1 : 0, t.within ? 1 : 0, static_cast<int>(i) == r.chosen ? 1 : 0);
    out << buf;
  }
  return out.str();
}

std::string spreadCsv(const CalibrationResult& r) {
  std::ostringstream out;
  out << "distribution,trial,bond_strength_cov,weibull_modulus,bond_strength_Pa,ribbons,"
         "peak_mean_N,peak_sd_N,peak_cov,peak_min_N,peak_max_N,relative_error,mean_within,"
         "cov_in_band,all_broke,chosen\n";
  for (const SpreadFit& f : r.spread) {
    for (std::size_t i = 0; i < f.trials.size(); ++i) {
      const SpreadTrial& t = f.trials[i];
      out << formatText("%s,%d,%.6g,%.6g,%.6g,%zu,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%d,%d,%d,%d\n",
                        strengthDistributionName(f.distribution), t.trial, t.bond_cov,
                        t.weibull_modulus, t.strength, t.peaks.size(), t.mean, t.sd, t.cov, t.min,
                        t.max, t.relative_error, t.mean_within ? 1 : 0, t.cov_in_band ? 1 : 0,
                        t.all_broke ? 1 : 0, static_cast<int>(i) == f.chosen ? 1 : 0);
    }
  }
  return out.str();
}

std::string spreadPeaksCsv(const CalibrationSpec& c, const CalibrationResult& r) {
  std::ostringstream out;
  out << "distribution,trial,seed,peak_force_N\n";
  for (const SpreadFit& f : r.spread) {
    for (const SpreadTrial& t : f.trials) {
      for (std::size_t i = 0; i < t.peaks.size(); ++i) {
        out << formatText("%s,%d,%llu,%.5f\n", strengthDistributionName(f.distribution), t.trial,
                          static_cast<unsigned long long>(c.bend.seed + i), t.peaks[i]);
      }
    }
  }
  return out.str();
}

std::string spreadReport(const CalibrationSpec& c, const CalibrationResult& r) {
  if (r.spread.empty()) return "";
  const PaperBreakageForces& t5 = paperBreakageForces(formulaName(c.bend.formula));
  const int n = c.spreadRibbons();
  const CovBand band = covSamplingBand(c.targetCov(), n);
  std::string s;
  appendText(s,
             "spread fit: peak-force CoV over %d ribbons, target %.3f, 95 %% sampling band "
             "%.3f-%.3f (chi-square, n = %d)\n",
             n, c.targetCov(), band.low, band.high, n);
  appendText(s, "  %-8s %8s %8s %10s %8s %7s %7s %7s %7s\n", "", "bond CoV", "m", "strength",
             "mean N", "CoV", "min N", "max N", "minmax");
  for (const SpreadFit& f : r.spread) {
    if (f.chosen < 0) {
      appendText(s, "  %-8s no trial chosen (%s)\n", strengthDistributionName(f.distribution),
                 f.message.c_str());
      continue;
    }
    const SpreadTrial& t = f.trials[f.chosen];
    appendText(s, "  %-8s %8.4f %8.3g %10.4g %8.3f %7.3f %7.3f %7.3f %7.3f  trial %d/%zu%s%s\n",
               strengthDistributionName(f.distribution), t.bond_cov, t.weibull_modulus, t.strength,
               t.mean, t.cov, t.min, t.max, f.min_max_error, t.trial, f.trials.size(),
               t.cov_in_band ? ", CoV in band" : ", CoV OUTSIDE band",
               t.mean_within ? "" : ", mean outside tolerance");
  }
  appendText(s, "  %-8s %8s %8s %10s %8.3f %7.3f %7.3f %7.3f\n", "Table 5", "", "", "", t5.mean,
             t5.sd / t5.mean, t5.min, t5.max);
  appendText(s,
             "  minmax: (|min - %.2f| + |max - %.2f|) / %.2f N, Table 5's; smaller reproduces its "
             "range better\n",
             t5.min, t5.max, t5.mean);
  if (r.spread_best >= 0) {
    const SpreadFit& b = r.spread[r.spread_best];
    appendText(s, "  %s reproduces Table 5's min and max best (minmax %.3f)%s\n",
               strengthDistributionName(b.distribution), b.min_max_error,
               r.spread.size() > 1 ? "" : " (the only distribution fitted)");
  }
  return s;
}

namespace {
std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f %%", 100 * fraction);
  return buf;
}
}  // namespace

std::string chosenBondYaml(const CalibrationSpec& c, const CalibrationResult& r, int spread) {
  if (r.chosen < 0) return "";
  if (spread < 0) spread = r.spread_best;
  const SpreadFit* fit = nullptr;
  if (spread >= 0 && spread < static_cast<int>(r.spread.size()) && r.spread[spread].chosen >= 0) {
    fit = &r.spread[spread];
  }
  CalibrationTrial t = r.trials[r.chosen];
  if (fit != nullptr) {  // the spread fit's strength, re-fitted to the mean with the spread
    const SpreadTrial& st = fit->trials[fit->chosen];
    t.strength = st.strength;
    t.peak_force = st.mean;
    t.relative_error = st.relative_error;
    t.within = st.mean_within;
    t.trial = st.trial;
  }
  const std::string target = formatReal(c.target()) + " N +- " + formatReal(100 * c.tolerance) +
                             " % (formula " + formulaName(c.bend.formula) + ")";
  std::ostringstream out;
  if (t.within) {
    out << "# Bond calibrated by `calibrate` to a breakage force of " << target << ": simulated "
        << formatReal(t.peak_force) << " N (" << percent(t.relative_error) << ", trial " << t.trial
        << ").\n";
  } else {
    out << "# OUTSIDE TOLERANCE: `calibrate` found no bond within " << target
        << ". This is its closest trial (" << t.trial << "): simulated " << formatReal(t.peak_force)
        << " N, " << percent(t.relative_error)
        << " off the target, outside calibration.tolerance by "
        << formatReal(std::round(1000 * (std::fabs(t.relative_error) - c.tolerance)) / 10)
        << " percentage points.\n";
  }
  if (fit != nullptr) {
    const SpreadTrial& st = fit->trials[fit->chosen];
    const CovBand band = covSamplingBand(c.targetCov(), static_cast<int>(st.peaks.size()));
    out << "# With the spread fitted: " << strengthDistributionName(fit->distribution)
        << " bond strengths of CoV " << formatReal(st.bond_cov) << " give a peak-force CoV of "
        << formatReal(std::round(1e4 * st.cov) / 1e4) << " over " << st.peaks.size()
        << " ribbons (target " << formatReal(std::round(1e4 * c.targetCov()) / 1e4)
        << ", 95 % sampling band " << formatReal(std::round(1e3 * band.low) / 1e3) << "-"
        << formatReal(std::round(1e3 * band.high) / 1e3) << (st.cov_in_band ? "" : ": OUTSIDE it")
        << "), mean " << formatReal(std::round(1e4 * st.mean) / 1e4) << " N, min "
        << formatReal(std::round(1e3 * st.min) / 1e3) << ", max "
        << formatReal(std::round(1e3 * st.max) / 1e3) << " N (spread trial " << st.trial << ").\n";
  }
  const BondSpec bond = c.bend.resolvedBond();
  // Only what was calibrated: without a spread fit a scene including this keeps its own
  // bond.strength_cov (the drop test's 0.2 scatter) and the rest of its bond keys; with one,
  // the fitted distribution and CoV come with the strengths they were fitted with.
  out << "# The calibrated keys only. Calibrated with bond.poisson_ratio "
      << formatReal(bond.poisson_ratio) << ", bond.radius_multiplier "
      << formatReal(bond.radius_multiplier)
      << " (the breakage force depends on them: keep them in the scene that includes this).\n";
  out << "bond:\n";
  out << "  youngs_modulus: " << formatReal(t.youngs_modulus) << "  # Pa\n";
  out << "  tensile_strength: " << formatReal(t.strength) << "  # Pa\n";
  const double ratioS =
      bond.set_strengths_equal ? 1.0 : bond.shear_strength / bond.tensile_strength;
  const double ratioC =
      bond.set_strengths_equal ? 1.0 : bond.compressive_strength / bond.tensile_strength;
  out << "  shear_strength: " << formatReal(t.strength * ratioS) << "  # Pa\n";
  out << "  compressive_strength: " << formatReal(t.strength * ratioC) << "  # Pa\n";
  if (fit != nullptr) {
    const SpreadTrial& st = fit->trials[fit->chosen];
    out << "  strength_distribution: " << strengthDistributionName(fit->distribution) << "\n";
    out << "  strength_cov: " << formatReal(st.bond_cov) << "  # -";
    if (fit->distribution == StrengthDistribution::Weibull) {
      out << ", Weibull modulus " << formatReal(std::round(1e4 * st.weibull_modulus) / 1e4);
    }
    out << "\n";
  }
  return out.str();
}

nlohmann::json calibrationSummaryJson(const CalibrationSpec& c, const CalibrationResult& r) {
  nlohmann::json j;
  j["scene"] = "calibrate";
  const std::string status = calibrationStatus(r);
  j["status"] = status;
  if (r.unstable) {
    j["status_message"] =
        r.unstable_message + "; no bond chosen, no calibrated_bond.yaml is written";
  } else if (r.interrupted) {
    j["status_message"] =
        "interrupted by a signal: the search is incomplete; trials and replicates hold only "
        "whole bend tests; no bond chosen, no calibrated_bond.yaml is written";
  } else if (r.chosen < 0) {
    j["status_message"] =
        "no trial broke a bond within run.max_displacement: no breakage force, no bond chosen, "
        "no calibrated_bond.yaml is written (raise run.max_displacement or lower the start "
        "strength)";
  } else {
    const CalibrationTrial& t = r.trials[r.chosen];
    j["status_message"] =
        (t.within ? "trial " + std::to_string(t.trial) + " is within calibration.tolerance: "
                  : "no trial within calibration.tolerance (" + formatReal(100 * c.tolerance) +
                        " %); the closest, trial " + std::to_string(t.trial) + ", is written: ") +
        formatReal(t.peak_force) + " N, " + percent(t.relative_error) + " off the target " +
        formatReal(c.target()) + " N";
    if (!r.spread.empty()) {
      j["status_message"] =
          j["status_message"].get<std::string>() +
          (spreadAccepted(r) ? "; the spread fit is within its sampling band"
                             : "; no spread fit has its peak CoV within the sampling band "
                               "and its mean within calibration.tolerance");
    }
  }
  j["formula"] = formulaName(c.bend.formula);
  j["target_force_N"] = c.target();
  j["tolerance"] = c.tolerance;
  j["rows_simulated"] = c.rows;
  j["trials"] = static_cast<int>(r.trials.size());
  j["wall_s"] = r.wall_seconds;
  if (r.chosen >= 0) {
    const CalibrationTrial& t = r.trials[r.chosen];
    j["chosen"] = {{"youngs_modulus_Pa", t.youngs_modulus},
                   {"bond_strength_Pa", t.strength},
                   {"peak_force_N", t.peak_force},
                   {"relative_error", t.relative_error},
                   {"bond_broke", t.broke},
                   {"within_tolerance", t.within}};
  }
  if (!r.replicate_peaks.empty()) {
    const auto& p = r.replicate_peaks;
    j["replicates"] = {{"n", static_cast<int>(p.size())},
                       {"mean_N", mean(p)},
                       {"min_N", *std::min_element(p.begin(), p.end())},
                       {"max_N", *std::max_element(p.begin(), p.end())},
                       {"sd_N", sampleSd(p)},
                       {"peaks_N", p}};
  }
  const PaperBreakageForces& t5 = paperBreakageForces(formulaName(c.bend.formula));
  j["paper_table5"] = {{"mean_N", t5.mean},
                       {"min_N", t5.min},
                       {"max_N", t5.max},
                       {"sd_N", t5.sd},
                       {"cov", t5.sd / t5.mean}};
  if (!r.spread.empty()) {
    const int n = c.spreadRibbons();
    const CovBand band = covSamplingBand(c.targetCov(), n);
    nlohmann::json sp;
    sp["ribbons"] = n;
    sp["target_cov"] = c.targetCov();
    sp["band_low"] = band.low;
    sp["band_high"] = band.high;
    sp["best"] =
        r.spread_best >= 0
            ? nlohmann::json(strengthDistributionName(r.spread[r.spread_best].distribution))
            : nlohmann::json(nullptr);
    nlohmann::json fits = nlohmann::json::array();
    for (const SpreadFit& f : r.spread) {
      nlohmann::json fj;
      fj["distribution"] = strengthDistributionName(f.distribution);
      fj["trials"] = static_cast<int>(f.trials.size());
      fj["message"] = f.message;
      if (f.chosen >= 0) {
        const SpreadTrial& t = f.trials[f.chosen];
        fj["chosen"] = {{"trial", t.trial},
                        {"bond_strength_cov", t.bond_cov},
                        {"weibull_modulus", valueOrNull(t.weibull_modulus > 0, t.weibull_modulus)},
                        {"bond_strength_Pa", t.strength},
                        {"peak_mean_N", t.mean},
                        {"peak_sd_N", t.sd},
                        {"peak_cov", t.cov},
                        {"peak_min_N", t.min},
                        {"peak_max_N", t.max},
                        {"relative_error", t.relative_error},
                        {"mean_within", t.mean_within},
                        {"cov_in_band", t.cov_in_band},
                        {"min_max_error", f.min_max_error},
                        {"peaks_N", t.peaks}};
      } else {
        fj["chosen"] = nullptr;
      }
      fits.push_back(fj);
    }
    sp["fits"] = fits;
    j["spread"] = sp;
  }
  return j;
}

namespace {

// calibration.png: the trials' force against strength, one series per modulus.
void writeTrialsPlot(const std::string& path, const CalibrationSpec& spec,
                     const CalibrationResult& r) {
  std::vector<CalibrationPoint> pts;
  std::vector<std::string> names;
  double lastE = -1;
  for (const CalibrationTrial& t : r.trials) {
    if (t.youngs_modulus != lastE) {
      names.push_back(formatText("E = %.0f MPa", t.youngs_modulus / 1e6));
      lastE = t.youngs_modulus;
    }
    pts.push_back({t.strength, t.peak_force, static_cast<int>(names.size()) - 1});
  }
  writeCalibrationPlot(path, pts, names, spec.target(), spec.tolerance);
}

void printCalibrationReport(const CalibrationSpec& spec, const CalibrationResult& r) {
  std::fputs(formatText("calibrate: target %.3f N +- %.0f %%, %zu trials\n", spec.target(),
                        100 * spec.tolerance, r.trials.size())
                 .c_str(),
             stdout);
  for (const CalibrationTrial& t : r.trials) {
    printReportLine(formatText("%2d  E %8.3g Pa  strength %8.4g Pa  -> %.4f N  (%+.1f %%)%s",
                               t.trial, t.youngs_modulus, t.strength, t.peak_force,
                               100 * t.relative_error,
                               !t.broke   ? "  no bond broke"
                               : t.within ? "  within"
                                          : ""));
  }
  std::fputs(spreadReport(spec, r).c_str(), stdout);
}

}  // namespace

void reportCalibration(const RunContext& context, const CalibrationSpec& spec,
                       const CalibrationResult& r) {
  std::vector<RunFile> files = {{kCalibrationTrialsFile, trialsCsv(r)}};
  // An interrupted or unstable search, or one where no trial broke a bond, has not chosen a
  // bond: no calibrated_bond.yaml to include.
  if (r.chosen >= 0) files.push_back({kCalibratedBondFile, chosenBondYaml(spec, r)});
  // The spread fit: its trials and peaks, and each distribution's bond beside the best one in
  // calibrated_bond.yaml.
  if (!r.spread.empty()) {
    files.push_back({kSpreadFile, spreadCsv(r)});
    files.push_back({kSpreadPeaksFile, spreadPeaksCsv(spec, r)});
    for (std::size_t k = 0; k < r.spread.size() && r.chosen >= 0; ++k) {
      if (r.spread[k].chosen < 0) continue;
      files.push_back({calibratedBondFile(r.spread[k].distribution),
                       chosenBondYaml(spec, r, static_cast<int>(k))});
    }
  }
  writeRunOutputs(context, files, calibrationSummaryJson(spec, r));
  writeTrialsPlot((std::filesystem::path(context.outDir) / kCalibrationPlotFile).string(), spec, r);
  printCalibrationReport(spec, r);
}

int calibrationExitCode(const CalibrationSpec& spec, const CalibrationResult& r) {
  const char* outsideTolerance = runStateName(RunState::FinishedOutsideTolerance);
  if (r.unstable) {
    std::cerr << "calibrate: UNSTABLE: " << r.unstable_message << "\n";
    return exit_code::kUnstable;
  }
  if (r.interrupted) {
    std::cerr << "calibrate: interrupted after " << r.trials.size()
              << " whole trials; no bond chosen (status " << runStateName(RunState::Interrupted)
              << ")\n";
    return exit_code::kInterrupted;
  }
  if (r.chosen < 0) {
    std::cerr << "calibrate: no trial broke a bond within run.max_displacement; no bond chosen "
                 "(status "
              << outsideTolerance << ")\n";
    return exit_code::kIncomplete;
  }
  if (const CalibrationTrial& t = r.trials[r.chosen]; !t.within) {
    std::cerr << formatText(
        "calibrate: no trial within tolerance (%.3g %%); the closest, trial %d at %+.1f %%, is "
        "written to calibrated_bond.yaml marked so (status %s)\n",
        100 * spec.tolerance, t.trial, 100 * t.relative_error, outsideTolerance);
    return exit_code::kIncomplete;
  }
  if (!r.spread.empty() && !spreadAccepted(r)) {
    std::cerr << "calibrate: no spread fit has its peak CoV within the sampling band and its "
                 "mean within tolerance; the closest is written (status "
              << outsideTolerance << ")\n";
    return exit_code::kIncomplete;
  }
  return exit_code::kOk;
}

}  // namespace rm
