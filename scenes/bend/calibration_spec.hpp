// The calibration's definition (calibrate, calibration.hpp): the bend test every trial runs, the
// target breakage force and its tolerance, the moduli and strengths searched, the strip
// simulated, and the spread fit; its keys, its checks, the values derived from it (the target,
// each trial's bend test, the strip's force scale), and the names of the files a run writes.
// Plain data: no Bullet and no world.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bend/bend_spec.hpp"
#include "engine/bond.hpp"

namespace rm {

class ParamSet;

// calibrate's output files, in the run's folder (calibration_report.hpp writes them).
inline constexpr const char* kCalibrationTrialsFile = "trials.csv";  // one row per trial
inline constexpr const char* kCalibratedBondFile =
    "calibrated_bond.yaml";  // the chosen bond, for other scenes' --config
inline constexpr const char* kCalibrationPlotFile = "calibration.png";  // force against strength
inline constexpr const char* kSpreadFile = "spread.csv";  // one row per distribution and trial
inline constexpr const char* kSpreadPeaksFile = "spread_peaks.csv";  // one row per ribbon
// Each spread fit's chosen bond, beside the best one in kCalibratedBondFile.
inline constexpr const char* kCalibratedBondNormalFile = "calibrated_bond_normal.yaml";
inline constexpr const char* kCalibratedBondWeibullFile = "calibrated_bond_weibull.yaml";
inline const char* calibratedBondFile(StrengthDistribution d) {
  return d == StrengthDistribution::Weibull ? kCalibratedBondWeibullFile
                                            : kCalibratedBondNormalFile;
}

struct CalibrationSpec {
  BendTestSpec bend;           // the test (formula, ribbon, bond start values, ...)
  double target_force = 0;     // N; 0: Table 5's mean for the formula (A 2.85, B 1.13)
  double tolerance = 0.10;     // -, relative (the paper's criterion, 3.3)
  int modulus_count = 1;       // -, moduli tried: bond.youngs_modulus * modulus_ratio^k
  double modulus_ratio = 2.0;  // -
  int max_trials = 6;          // - per modulus
  int rows = 0;        // sphere rows of the strip simulated (0: the whole width, the default
                       // now that a whole A test takes ~13 s); > 0: a strip, its force scaled
                       // by n_w / rows (every row is loaded alike; tests/test_bend_test.cpp).
                       // One row is within 0.3 % of the whole width for A (2.946 against
                       // 2.953 N, notes/bonds-and-bend-test.md).
  int replicates = 0;  // - ribbons run with the chosen bond and different seeds (with
                       // bond.strength_cov > 0) to compare the spread with Table 5; also the
                       // ribbons per trial of the spread fit (0 there: kDefaultSpreadRibbons)
  // The spread fit (after the mean fit): for each distribution listed ("normal", "weibull",
  // comma-separated; "" none), search bond.strength_cov until the peak force's CoV over the
  // ribbons (seeds seed..seed+n-1, the same in every trial) is within spread_tolerance of
  // target_cov, re-fitting the mean strength in the same trials.
  std::string spread_distributions;
  double target_cov = 0;          // -, 0: Table 5's sd / mean (A 0.242, B 0.217)
  double spread_tolerance = 0.1;  // -, relative, on the peak CoV: where the search stops
  int spread_trials = 5;          // - per distribution
  double spread_start_cov = 0;    // -, first bond CoV tried; 0: 2 x the target peak CoV

  static constexpr int kDefaultSpreadRibbons = 10;  // Table 5's ten ribbons
  int spreadRibbons() const { return replicates > 0 ? replicates : kDefaultSpreadRibbons; }
  double targetCov() const;
  std::vector<StrengthDistribution> spreadDistributions() const;  // throws naming the key

  double target() const;
  // The bend test of one trial: modulus E and strength sigma (Pa; the shear and compressive
  // strengths follow with bond.set_strengths_equal), the strip when rows > 0, bonds drawn from
  // `seed`, and with `dist` that distribution of the strengths at CoV `cov`.
  BendTestSpec trialSpec(double E, double sigma, std::uint64_t seed,
                         const StrengthDistribution* dist = nullptr, double cov = 0) const;
  // -, what a strip's force is multiplied by for the whole width: n_w / rows (1 for rows 0).
  double rowScale() const;
  // The spheres of one trial's ribbon (the strip when rows > 0), for limits.max_spheres.
  double trialSphereCount() const;
  void registerParams(ParamSet& params);
  // The bend test of every trial (bend.validate(), on the strip when rows > 0) and
  // calibration.rows against the ribbon's rows, without building anything; throws
  // std::invalid_argument naming the keys.
  void validate() const;
};

}  // namespace rm
