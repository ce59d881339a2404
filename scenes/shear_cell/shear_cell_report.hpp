// What the shear cell writes (Scene 5, shear_cell.hpp): its CSVs and summary into the run's
// folder (the file names are shear_cell_spec.hpp's), the paper's Table 9 it is compared with,
// and its console report.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "shear_cell/shear_cell.hpp"

namespace rm {

struct RunContext;

// event,rotation_deg,contents_mass_kg,passing_mass_kg,passing_pct,cumulative_pct,
// normal_stress_Pa,target_stress_Pa,...
std::string shearEventsTableCsv(const ShearCellSpec& spec, const ShearCellResult& r);
// condition,event,mass_kg,sieve_size_m: the cell's contents after each event (stage_data.hpp).
std::string shearEventsCsv(const std::string& condition, const ShearCellResult& r);
// event,piece,fragment,spheres,mass_kg,sieve_size_m,longest_m
std::string passingFragmentsCsv(const std::vector<CellFragment>& passing);
// Table 9's cumulative passing fractions (0..1) for `condition`; empty if it has none.
std::vector<double> paperCumulativePassing(const std::string& condition);
nlohmann::json shearCellSummaryJson(const ShearCellSpec& spec, const ShearCellResult& r);

// Writes events.csv, shear_events.csv, passing_fragments.csv and summary.json into
// context.outDir, then prints the console report: the status line, the load and rotation, each
// event's passing against Table 9, the energy ratio and cost, the solver, and the pieces set
// aside.
void reportShearCell(const RunContext& context, const ShearCellSpec& spec,
                     const ShearCellResult& r);

}  // namespace rm
