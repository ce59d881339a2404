// What calibrate writes (calibration.hpp): its CSVs, the calibrated bond as YAML, its plot and
// summary into the run's folder (the file names are calibration_spec.hpp's), and its console
// report and exit code.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bend/calibration.hpp"

namespace rm {

struct RunContext;

// One row per trial of the mean fit (the paper's Tables 6 and 7), the chosen one marked.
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

// Writes trials.csv, calibrated_bond.yaml (when a bond is chosen), with a spread fit
// spread.csv, spread_peaks.csv and each fit's calibrated_bond_<distribution>.yaml, then
// summary.json and calibration.png into context.outDir; then prints the console report on
// stdout: the target and the number of trials, one indented line per trial, and the spread
// fit's table.
void reportCalibration(const RunContext& context, const CalibrationSpec& spec,
                       const CalibrationResult& r);
// The exit code (run/exit_codes.hpp) of the search: unstable 3, interrupted 130, no bond chosen,
// none within tolerance or no spread fit accepted 4, else 0; says why on stderr, as
// "calibrate: ...".
int calibrationExitCode(const CalibrationSpec& spec, const CalibrationResult& r);

}  // namespace rm
