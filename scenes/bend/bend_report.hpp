// What the bend test writes (Scene 2, bend.hpp): its CSVs and summary into the run's folder
// (the file names are bend_spec.hpp's), the paper's values it is compared with, and its console
// report.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bend/bend.hpp"

namespace rm {

struct RunContext;

// The paper's simulated breakage force for its calibrated bonds (Tables 6/7): A 2.98 N,
// B 1.06 N; and the measured means of Table 5: A 2.85 N, B 1.13 N.
double paperSimulatedPeak(Formula f);
double paperMeasuredMean(Formula f);

std::string forceCsv(const std::vector<ForceSample>& samples);
std::string brokenBondsCsv(const std::vector<BrokenBond>& broken);
nlohmann::json bendTestSummaryJson(const BendTestSpec& spec, const BendTestResult& r);

// Writes force_displacement.csv, broken_bonds.csv and summary.json into context.outDir, then
// prints the console report: the status line, the peak against the beam estimate and the paper,
// the elastic slope against Euler-Bernoulli, the broken bonds and cost, and the solver.
void reportBendTest(const RunContext& context, const BendTestSpec& spec, const BendTestResult& r);

}  // namespace rm
