// Calibration of the bond strength (and optionally the modulus) to a measured breakage force
// (paper 3.2-3.3, Tables 5-7): for each modulus in a list, run bend tests and update the
// strength until the simulated peak is within a tolerance of the target.
//
// The search uses that the peak force is proportional to the strength when the modulus is
// fixed (the elastic response does not depend on it, and a bond breaks when its stress
// reaches it: F = n_w sigma pi R_b^3 / L for a beam), so each trial rescales the strength by
// target / peak; it converges in one or two trials and the table records every one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bend/bend.hpp"

namespace rm {

class ParamSet;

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
  void registerParams(ParamSet& params);
  // The bend test of every trial (bend.validate(), on the strip when rows > 0) and
  // calibration.rows against the ribbon's rows, without building anything; throws
  // std::invalid_argument naming the keys.
  void validate() const;
};

struct CalibrationTrial {
  int trial = 0;
  double youngs_modulus = 0;  // Pa
  double strength = 0;        // Pa
  double peak_force = 0;      // N, for the whole ribbon width
  double elastic_slope = 0;   // N/m, whole width
  double relative_error = 0;  // (peak - target) / target
  bool broke = false;         // a bond broke: peak_force is a breakage force. Else it is the
                              // force where the blade stopped, never within or chosen
  bool within = false;
};

// One trial of the spread fit: the ribbons' peaks at one bond CoV and strength.
struct SpreadTrial {
  int trial = 0;
  double bond_cov = 0;         // -, bond.strength_cov
  double weibull_modulus = 0;  // -, m for the Weibull (0 for the normal)
  double strength = 0;         // Pa, the mean bond strength
  std::vector<double> peaks;   // N, whole width, one per ribbon (seed order)
  double mean = 0, sd = 0, cov = 0, min = 0, max = 0;  // N (cov -) of the peaks
  double relative_error = 0;                           // (mean - target) / target
  bool mean_within = false;                            // |relative_error| <= calibration.tolerance
  bool cov_in_band = false;  // cov within the sampling band of the target CoV
  bool all_broke = false;    // every ribbon broke a bond (its peak is a breakage force)
};

struct SpreadFit {
  StrengthDistribution distribution = StrengthDistribution::Normal;
  std::vector<SpreadTrial> trials;
  int chosen = -1;  // the best trial: in band with the mean within tolerance, closest to the
                    // target CoV; else the closest in CoV among those that broke
  // A measure of how far the chosen trial's min and max lie from Table 5's:
  // (|min - min_T5| + |max - max_T5|) / mean_T5.
  double min_max_error = 0;
  std::string message;  // why the search stopped
};

// The 95 % sampling band of a CoV from n ribbons whose distribution has CoV `cov`: the chi-
// square interval of a sample variance, (n - 1) s^2 / sigma^2 ~ chi^2_{n-1}, taken for the
// CoV with the mean's own scatter neglected (its relative error cov / sqrt(n) is small next
// to the sd's):
//   cov * sqrt(chi^2_{0.025, n-1} / (n - 1))  <=  s / mean  <=  cov * sqrt(chi^2_{0.975, n-1} / (n
//   - 1)).
// n = 10: factors 0.548 and 1.454; Table 5's A 0.242 -> 0.133-0.352, B 0.217 -> 0.119-0.315.
struct CovBand {
  double low = 0, high = 0;
};
CovBand covSamplingBand(double cov, int n);
// The quantile of the chi-square distribution with df degrees of freedom at probability p
// (0 < p < 1): bisection on the regularized lower incomplete gamma P(df/2, x/2), series and
// continued fraction, to 1e-12 relative.
double chiSquareQuantile(double p, int df);

struct CalibrationResult {
  std::vector<CalibrationTrial> trials;
  int chosen = -1;  // index into trials (the best within tolerance, else the closest that
                    // broke); -1 when none broke, or the search was interrupted or unstable
  std::vector<double> replicate_peaks;  // N
  std::vector<SpreadFit> spread;        // one per distribution asked, in the key's order
  int spread_best = -1;                 // index into spread: the fit with a chosen trial in
                                        // band whose min and max lie closest to Table 5's
  double wall_seconds = 0;
  // A signal stopped the search: only whole bend tests are in trials and replicate_peaks.
  bool interrupted = false;
  // A bend test went unstable: the search stopped there (message says where).
  bool unstable = false;
  std::string unstable_message;
};

CalibrationResult runCalibration(const CalibrationSpec& spec, bool progress);

// How the search ended, as the summary's status: "interrupted", "unstable", "finished" (a
// trial within tolerance), or "finished_outside_tolerance" (none within: the closest is
// written, marked so; exit 4).
// With a spread fit, "finished" also needs spreadAccepted.
std::string calibrationStatus(const CalibrationResult& r);
// The best spread fit's chosen trial has its peak CoV in the sampling band and its mean within
// calibration.tolerance.
bool spreadAccepted(const CalibrationResult& r);

std::string trialsCsv(const CalibrationResult& r);
// The spread fit's trials, one row per distribution and trial (the peaks in spread_peaks.csv:
// one row per distribution, trial and ribbon).
std::string spreadCsv(const CalibrationResult& r);
std::string spreadPeaksCsv(const CalibrationSpec& spec, const CalibrationResult& r);
// The console table of the spread fit beside Table 5 ("" without one).
std::string spreadReport(const CalibrationSpec& spec, const CalibrationResult& r);
// The chosen bond as a YAML config fragment other scenes can include: the calibrated keys
// only (bond.youngs_modulus and the three strengths), so a scene keeps its own
// bond.strength_cov and the rest; its header says how close it came, and if it is outside the
// tolerance, by how much. "" if no bond is chosen. With a spread fit, `spread` >= 0 selects
// that fit's chosen trial instead (-1: the result's spread_best, if any): its strengths and
// bond.strength_distribution and bond.strength_cov, which then travel with it.
std::string chosenBondYaml(const CalibrationSpec& spec, const CalibrationResult& r,
                           int spread = -1);
nlohmann::json calibrationSummaryJson(const CalibrationSpec& spec, const CalibrationResult& r);

}  // namespace rm
