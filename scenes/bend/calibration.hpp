// Calibration of the bond strength (and optionally the modulus) to a measured breakage force
// (paper 3.2-3.3, Tables 5-7): for each modulus in a list, run bend tests and update the
// strength until the simulated peak is within a tolerance of the target.
//
// The search uses that the peak force is proportional to the strength when the modulus is
// fixed (the elastic response does not depend on it, and a bond breaks when its stress
// reaches it: F = n_w sigma pi R_b^3 / L for a beam), so each trial rescales the strength by
// target / peak; it converges in one or two trials and the table records every one.
//
// This file is the run: the search and its result. Its definition and keys are
// calibration_spec.hpp's; the files and console lines it writes are calibration_report.hpp's.
#pragma once

#include <string>
#include <vector>

#include "bend/bend.hpp"
#include "bend/calibration_spec.hpp"

namespace rm {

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

// The search: the mean fit, the replicates, then the spread fit. With `progress`, one line per
// trial on stderr ("[calibrate] trial ...").
CalibrationResult runCalibration(const CalibrationSpec& spec, bool progress);

// How the search ended, as the summary's status: "interrupted", "unstable", "finished" (a
// trial within tolerance), or "finished_outside_tolerance" (none within: the closest is
// written, marked so; exit 4).
// With a spread fit, "finished" also needs spreadAccepted.
std::string calibrationStatus(const CalibrationResult& r);
// The best spread fit's chosen trial has its peak CoV in the sampling band and its mean within
// calibration.tolerance.
bool spreadAccepted(const CalibrationResult& r);

}  // namespace rm
