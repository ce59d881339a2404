#include "bend_test/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/paper_reference.hpp"
#include "core/stats.hpp"

namespace rm {

double CalibrationSpec::target() const {
  return target_force > 0 ? target_force : paperMeasuredMean(bend.formula);
}

void CalibrationSpec::registerParams(ParamSet& p) {
  bend.registerParams(p);
  p.real("calibration.target_force", &target_force, "N",
         "breakage force to match; 0 = Table 5's mean (A 2.85 N, B 1.13 N)", 0.0, 1e4);
  p.real("calibration.tolerance", &tolerance, "-", "relative tolerance on the force", 1e-3, 1.0);
  p.integer("calibration.modulus_count", &modulus_count, "-",
            "moduli tried: bond.youngs_modulus * modulus_ratio^k, k = 0..count-1", 1, 20);
  p.real("calibration.modulus_ratio", &modulus_ratio, "-", "ratio between successive moduli", 0.01,
         100.0);
  p.integer("calibration.max_trials", &max_trials, "-", "strength trials per modulus", 1, 50);
  p.integer("calibration.rows", &rows, "-",
            "sphere rows simulated (0: whole width); force scaled by n_w / rows", 0, 1000);
  p.integer("calibration.replicates", &replicates, "-",
            "ribbons run with the chosen bond and seeds seed..seed+n-1 (use bond.strength_cov)", 0,
            100);
}

namespace {

BendTestSpec trialSpec(const CalibrationSpec& c, double E, double sigma, std::uint64_t seed) {
  BendTestSpec s = c.bend;
  s.bond_overrides.youngs_modulus = E;
  s.bond_overrides.tensile_strength = sigma;
  if (s.bond.set_strengths_equal) {
    s.bond_overrides.shear_strength = s.bond_overrides.compressive_strength = sigma;
  }
  if (c.rows > 0) s.ribbon.width = c.rows * 2 * s.resolvedRibbon().sphere_radius;
  s.seed = seed;
  return s;
}

double rowScale(const CalibrationSpec& c) {
  return c.rows > 0 ? static_cast<double>(c.bend.resolvedRibbon().spheresWide()) / c.rows : 1.0;
}

}  // namespace

CalibrationResult runCalibration(const CalibrationSpec& c, bool progress) {
  CalibrationResult r;
  const double target = c.target();
  BendRunOptions o;
  o.progress = false;
  double wall = 0;
  double bestErr = 1e300;
  const BondSpec start = c.bend.resolvedBond();
  for (int k = 0; k < c.modulus_count; ++k) {
    const double E = start.youngs_modulus * std::pow(c.modulus_ratio, k);
    double sigma = start.tensile_strength;
    for (int t = 0; t < c.max_trials; ++t) {
      const BendTestResult b = runBendTest(trialSpec(c, E, sigma, c.bend.seed), o);
      wall += b.wall_seconds;
      if (b.status == RunStatus::Running) {  // cut short by a signal: not a trial
        r.interrupted = true;
        r.wall_seconds = wall;
        return r;
      }
      if (b.status == RunStatus::Unstable) {
        r.unstable = true;
        r.unstable_message = "bend test unstable at E = " + formatReal(E) +
                             " Pa, strength = " + formatReal(sigma) + " Pa: " + b.message;
        r.wall_seconds = wall;
        return r;
      }
      CalibrationTrial tr;
      tr.trial = static_cast<int>(r.trials.size()) + 1;
      tr.youngs_modulus = E;
      tr.strength = sigma;
      tr.peak_force = b.peak_force * rowScale(c);
      tr.elastic_slope = b.elastic_slope * rowScale(c);
      tr.relative_error = (tr.peak_force - target) / target;
      tr.within = std::fabs(tr.relative_error) <= c.tolerance;
      if (progress) {
        std::fprintf(stderr,
                     "[calibrate] trial %d: E %.4g Pa, strength %.4g Pa -> %.4f N (%+.1f %%)\n",
                     tr.trial, E, sigma, tr.peak_force, 100 * tr.relative_error);
      }
      r.trials.push_back(tr);
      // Prefer a trial within tolerance; among those (or failing that) the closest.
      const double err = std::fabs(tr.relative_error) - (tr.within ? 1e6 : 0.0);
      if (err < bestErr) {
        bestErr = err;
        r.chosen = static_cast<int>(r.trials.size()) - 1;
      }
      if (tr.within || !(tr.peak_force > 0)) break;
      sigma *= target / tr.peak_force;  // peak proportional to strength at fixed modulus
    }
  }
  if (c.replicates > 0 && r.chosen >= 0) {
    const CalibrationTrial& ch = r.trials[r.chosen];
    for (int i = 0; i < c.replicates; ++i) {
      const BendTestResult b =
          runBendTest(trialSpec(c, ch.youngs_modulus, ch.strength, c.bend.seed + i), o);
      wall += b.wall_seconds;
      if (b.status == RunStatus::Running) {
        r.interrupted = true;
        break;
      }
      r.replicate_peaks.push_back(b.peak_force * rowScale(c));
      if (progress) {
        std::fprintf(stderr, "[calibrate] replicate %d: %.4f N\n", i + 1, r.replicate_peaks.back());
      }
    }
  }
  r.wall_seconds = wall;
  return r;
}

std::string trialsCsv(const CalibrationResult& r) {
  std::ostringstream out;
  out << "trial,youngs_modulus_Pa,bond_strength_Pa,peak_force_N,elastic_slope_N_per_m,"
         "relative_error,within_tolerance,chosen\n";
  char buf[256];
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const CalibrationTrial& t = r.trials[i];
    std::snprintf(buf, sizeof buf, "%d,%.6g,%.6g,%.5f,%.4f,%.5f,%d,%d\n", t.trial, t.youngs_modulus,
                  t.strength, t.peak_force, t.elastic_slope, t.relative_error, t.within ? 1 : 0,
                  static_cast<int>(i) == r.chosen ? 1 : 0);
    out << buf;
  }
  return out.str();
}

std::string chosenBondYaml(const CalibrationSpec& c, const CalibrationResult& r) {
  if (r.chosen < 0) return "";
  const CalibrationTrial& t = r.trials[r.chosen];
  std::ostringstream out;
  out << "# Bond calibrated by `calibrate` to a breakage force of " << formatReal(c.target())
      << " N (formula " << formulaName(c.bend.formula) << "): simulated "
      << formatReal(t.peak_force) << " N.\n";
  const BondSpec bond = c.bend.resolvedBond();
  out << "bond:\n";
  out << "  youngs_modulus: " << formatReal(t.youngs_modulus) << "  # Pa\n";
  out << "  poisson_ratio: " << formatReal(bond.poisson_ratio) << "  # -\n";
  out << "  radius_multiplier: " << formatReal(bond.radius_multiplier) << "  # -\n";
  out << "  tensile_strength: " << formatReal(t.strength) << "  # Pa\n";
  const double ratioS =
      bond.set_strengths_equal ? 1.0 : bond.shear_strength / bond.tensile_strength;
  const double ratioC =
      bond.set_strengths_equal ? 1.0 : bond.compressive_strength / bond.tensile_strength;
  out << "  shear_strength: " << formatReal(t.strength * ratioS) << "  # Pa\n";
  out << "  compressive_strength: " << formatReal(t.strength * ratioC) << "  # Pa\n";
  out << "  strength_cov: " << formatReal(bond.strength_cov) << "  # -\n";
  return out.str();
}

nlohmann::json calibrationSummaryJson(const CalibrationSpec& c, const CalibrationResult& r) {
  nlohmann::json j;
  j["scene"] = "calibrate";
  j["status"] = r.interrupted ? "interrupted" : r.unstable ? "unstable" : "finished";
  if (r.unstable) j["status_message"] = r.unstable_message + "; no calibrated_bond.yaml is written";
  if (r.interrupted) {
    j["status_message"] =
        "interrupted by a signal: the search is incomplete; trials and replicates hold only "
        "whole bend tests, and no calibrated_bond.yaml is written";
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
  j["paper_table5"] = {{"mean_N", t5.mean}, {"min_N", t5.min}, {"max_N", t5.max}, {"sd_N", t5.sd}};
  return j;
}

}  // namespace rm
