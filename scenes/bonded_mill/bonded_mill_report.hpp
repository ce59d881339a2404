// What the bonded mill writes (Scene 3, bonded_mill.hpp): its CSVs and summary into the run's
// folder (the names are bonded_mill_spec.hpp's), the paper's Table 8 row it is compared with,
// and its console report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bonded_mill/bonded_mill.hpp"
#include "pipeline/stage_data.hpp"

namespace rm {

struct RunContext;

// Per-bar time series: per series_interval and bar, the step of largest F in it with its c
// and sigma (Eq. 1), and the mean F over the interval.
// time_s,bar,max_force_N,contacts_at_max,stress_at_max_Pa,mean_force_N
std::string barSeriesCsv(const BondedMillScene& scene);
// ribbon,release_time_s,exit_time_s,residence_s,spheres,mass_kg,sieve_size_m
std::string troughExitsCsv(const std::vector<TroughExit>& exits);
// interval_s,kind,events,truncated,max_stress_kPa,average_stress_kPa,t_shear_s,strain,
// sd_max_stress_kPa,sd_average_stress_kPa,sd_t_shear_s: per reported save interval (0: every
// step) and kind (all, impacts, sweeps); empty values where a kind had no complete event.
std::string eventStatisticsCsv(const std::vector<SampledEventStats>& sampled);
// condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,avg_stress_Pa,t_shear_s,
// strain,shear_angle_deg: the row `predict --conditions` reads.
std::string millConditionsCsv(const BondedMillSpec& spec, const ShearEventStats& stats);
nlohmann::json bondedMillSummaryJson(const BondedMillSpec& spec, const BondedMillResult& r);
// The paper's Table 8 row for the case (formula, speed and ribbon length), if it has one.
std::optional<MillCondition> paperTable8Row(const BondedMillSpec& spec);

// Before the run, on stderr: with no release draw and bond.strength_cov 0 the seed changes
// nothing, so a "seed study" would be the same run again and again.
void noteBondedMillSeed(const BondedMillSpec& spec);
// Writes bar_series.csv, events.csv, event_statistics.csv, fragments.csv, trough_exits.csv
// (trough sieve on), mill_conditions.csv, event_histories.csv and summary.json into
// context.outDir, then prints the console report: the status line, the shearing events and
// Table 8's columns against the paper's, the highest sphere, the trough sieve, the mass and
// cost, and the solver.
void reportBondedMill(const RunContext& context, const BondedMillSpec& spec,
                      const BondedMillResult& r);

}  // namespace rm
