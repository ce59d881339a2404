#include "bend/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bend/bend_report.hpp"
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
            "sphere rows simulated, force scaled by n_w / rows: 0 = the whole width, else at most "
            "the ribbon's n_w = round(ribbon.width / sphere diameter) (A 11, B 29)",
            0, 1000);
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

void CalibrationSpec::validate() const {
  const RibbonSpec rb = bend.resolvedRibbon();
  rb.check("ribbon");
  const int nw = rb.spheresWide();
  if (rows > nw) {
    throw std::invalid_argument("calibration.rows, ribbon.width: " + std::to_string(rows) +
                                " rows is more than the " + std::to_string(nw) +
                                " of the ribbon (round(ribbon.width " + formatReal(rb.width) +
                                " m / sphere diameter " + formatReal(rb.sphereDiameter()) +
                                " m)); allowed: 0 (the whole width) to " + std::to_string(nw));
  }
  const BondSpec start = bend.resolvedBond();
  trialSpec(*this, start.youngs_modulus, start.tensile_strength, bend.seed).validate();
}

std::string calibrationStatus(const CalibrationResult& r) {
  if (r.interrupted) return "interrupted";
  if (r.unstable) return "unstable";
  return r.chosen >= 0 && r.trials[r.chosen].within ? "finished" : "finished_outside_tolerance";
}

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
        r.chosen = -1;  // an incomplete search chooses nothing
        r.wall_seconds = wall;
        return r;
      }
      if (b.status == RunStatus::Unstable) {
        r.unstable = true;
        r.chosen = -1;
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
      tr.broke = !b.broken.empty();
      tr.within = tr.broke && std::fabs(tr.relative_error) <= c.tolerance;
      if (progress) {
        std::fprintf(stderr,
                     "[calibrate] trial %d: E %.4g Pa, strength %.4g Pa -> %.4f N (%+.1f %%)%s\n",
                     tr.trial, E, sigma, tr.peak_force, 100 * tr.relative_error,
                     tr.broke ? "" : ", no bond broke");
      }
      r.trials.push_back(tr);
      // Prefer a trial within tolerance; among those (or failing that) the closest. A trial
      // without a break has no breakage force to compare.
      const double err = std::fabs(tr.relative_error) - (tr.within ? 1e6 : 0.0);
      if (tr.broke && err < bestErr) {
        bestErr = err;
        r.chosen = static_cast<int>(r.trials.size()) - 1;
      }
      if (tr.within || !(tr.peak_force > 0)) break;
      if (tr.broke) {
        sigma *= target / tr.peak_force;  // peak proportional to strength at fixed modulus
      } else {
        // No break within the travel: the breakage force is above the largest force reached,
        // so the bond is too strong by at least target / largest when that is below 1; else
        // the direction is unknown, and halving brings the break within the travel.
        sigma *= tr.peak_force > target ? target / tr.peak_force : 0.5;
      }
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
        r.chosen = -1;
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

namespace {
std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f %%", 100 * fraction);
  return buf;
}
}  // namespace

std::string chosenBondYaml(const CalibrationSpec& c, const CalibrationResult& r) {
  if (r.chosen < 0) return "";
  const CalibrationTrial& t = r.trials[r.chosen];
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
  const BondSpec bond = c.bend.resolvedBond();
  // Only what was calibrated: a scene including this keeps its own bond.strength_cov (the drop
  // test's 0.2 scatter) and the rest of its bond keys.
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
  j["paper_table5"] = {{"mean_N", t5.mean}, {"min_N", t5.min}, {"max_N", t5.max}, {"sd_N", t5.sd}};
  return j;
}

}  // namespace rm
