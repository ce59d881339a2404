#include "bend/calibration_spec.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/config.hpp"
#include "core/paper_reference.hpp"

namespace rm {

double CalibrationSpec::target() const {
  return target_force > 0 ? target_force : paperBreakageForces(formulaName(bend.formula)).mean;
}

double CalibrationSpec::targetCov() const {
  if (target_cov > 0) return target_cov;
  const PaperBreakageForces& t5 = paperBreakageForces(formulaName(bend.formula));
  return t5.sd / t5.mean;
}

std::vector<StrengthDistribution> CalibrationSpec::spreadDistributions() const {
  std::vector<StrengthDistribution> out;
  std::string item;
  auto flush = [&] {
    if (item.empty()) return;
    StrengthDistribution d;
    if (item == "normal") {
      d = StrengthDistribution::Normal;
    } else if (item == "weibull") {
      d = StrengthDistribution::Weibull;
    } else {
      throw std::invalid_argument("calibration.spread_distributions: '" + item +
                                  "' is not a distribution (allowed: normal, weibull, "
                                  "comma-separated, or empty for no spread fit)");
    }
    if (std::find(out.begin(), out.end(), d) != out.end()) {
      throw std::invalid_argument("calibration.spread_distributions: '" + item +
                                  "' is listed twice");
    }
    out.push_back(d);
    item.clear();
  };
  for (char ch : spread_distributions) {
    if (ch == ',') {
      flush();
    } else if (ch != ' ') {
      item += ch;
    }
  }
  flush();
  return out;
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
            "ribbons run with the chosen bond and seeds seed..seed+n-1 (use bond.strength_cov); "
            "also the ribbons per spread-fit trial (0 there: 10, Table 5's)",
            0, 100);
  p.text("calibration.spread_distributions", &spread_distributions,
         "bond-strength distributions whose CoV is fitted to the peak force's CoV over ribbons: "
         "normal, weibull, comma-separated; empty: no spread fit");
  p.real("calibration.target_cov", &target_cov, "-",
         "peak-force CoV over ribbons to match; 0 = Table 5's sd / mean (A 0.242, B 0.217)", 0.0,
         1.0);
  p.real("calibration.spread_tolerance", &spread_tolerance, "-",
         "relative tolerance on the peak CoV where the spread search stops (acceptance: the "
         "CoV's 95 % sampling band for the ribbons run)",
         1e-3, 1.0);
  p.integer("calibration.spread_trials", &spread_trials, "-",
            "bond-CoV trials per distribution in the spread fit", 1, 20);
  p.real("calibration.spread_start_cov", &spread_start_cov, "-",
         "first bond.strength_cov of the spread search; 0 = twice the target peak CoV", 0.0, 2.0);
}

BendTestSpec CalibrationSpec::trialSpec(double E, double sigma, std::uint64_t seed,
                                        const StrengthDistribution* dist, double cov) const {
  BendTestSpec s = bend;
  if (dist != nullptr) {
    s.bond.strength_distribution = *dist;
    s.bond.strength_cov = cov;
  }
  s.bond_overrides.youngs_modulus = E;
  s.bond_overrides.tensile_strength = sigma;
  if (s.bond.set_strengths_equal) {
    s.bond_overrides.shear_strength = s.bond_overrides.compressive_strength = sigma;
  }
  if (rows > 0) s.ribbon.width = rows * 2 * s.resolvedRibbon().sphere_radius;
  s.seed = seed;
  return s;
}

double CalibrationSpec::rowScale() const {
  return rows > 0 ? static_cast<double>(bend.resolvedRibbon().spheresWide()) / rows : 1.0;
}

double CalibrationSpec::trialSphereCount() const {
  const RibbonSpec ribbon = bend.resolvedRibbon();
  const int simulated = rows > 0 ? std::min(rows, ribbon.spheresWide()) : ribbon.spheresWide();
  return static_cast<double>(ribbon.spheresLong()) * simulated * ribbon.layers;
}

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
  trialSpec(start.youngs_modulus, start.tensile_strength, bend.seed).validate();
  const std::vector<StrengthDistribution> dists = spreadDistributions();
  if (!dists.empty() && spreadRibbons() < 3) {
    throw std::invalid_argument("calibration.replicates: " + std::to_string(replicates) +
                                " ribbons cannot give a CoV for the spread fit (allowed: 0, "
                                "meaning 10, or 3 to 100)");
  }
  for (StrengthDistribution d : dists) {
    if (spread_start_cov > maxStrengthCov(d)) {
      throw std::invalid_argument("calibration.spread_start_cov: " + formatReal(spread_start_cov) +
                                  " is above the " + formatReal(maxStrengthCov(d)) +
                                  " bond.strength_cov allows for " + strengthDistributionName(d));
    }
  }
}

}  // namespace rm
