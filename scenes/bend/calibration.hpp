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
                       // bond.strength_cov > 0) to compare the spread with Table 5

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

struct CalibrationResult {
  std::vector<CalibrationTrial> trials;
  int chosen = -1;  // index into trials (the best within tolerance, else the closest that
                    // broke); -1 when none broke, or the search was interrupted or unstable
  std::vector<double> replicate_peaks;  // N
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
std::string calibrationStatus(const CalibrationResult& r);

std::string trialsCsv(const CalibrationResult& r);
// The chosen bond as a YAML config fragment other scenes can include: the calibrated keys
// only (bond.youngs_modulus and the three strengths), so a scene keeps its own
// bond.strength_cov and the rest; its header says how close it came, and if it is outside the
// tolerance, by how much. "" if no bond is chosen.
std::string chosenBondYaml(const CalibrationSpec& spec, const CalibrationResult& r);
nlohmann::json calibrationSummaryJson(const CalibrationSpec& spec, const CalibrationResult& r);

}  // namespace rm
