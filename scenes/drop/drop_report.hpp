// What the drop test writes (Scene 4, drop.hpp): its CSVs and summary into the run's folder
// (the file names are drop_spec.hpp's), and its console report.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "drop/drop.hpp"

namespace rm {

struct RunContext;

// Every fragment of every ribbon (ribbonFragmentsCsv's columns).
std::string dropFragmentsCsv(const std::vector<DropRecord>& records);
// formula,zone,mass_kg,sieve_size_m,longest_m: what predict --impact-fragments reads.
std::string impactFragmentsCsv(const DropTestSpec& spec, const std::vector<DropRecord>& records);
// ribbon,seed,impact_time_s,end_time_s,settled,ke_before_J,ke_after_J,gravity_work_J,...
std::string dropRibbonsCsv(const std::vector<DropRecord>& records);
nlohmann::json dropTestSummaryJson(const DropTestSpec& spec, const DropTestResult& r);

// Writes fragments.csv, impact_fragments.csv, ribbons.csv and summary.json into context.outDir,
// then prints the console report: the status line, then the fragments, the passing and
// shearable fractions, the energy ratio, the cost per ribbon and the solver.
void reportDropTest(const RunContext& context, const DropTestSpec& spec, const DropTestResult& r);

}  // namespace rm
