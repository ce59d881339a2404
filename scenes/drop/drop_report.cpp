#include "drop/drop_report.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/formula_bond.hpp"
#include "core/paper_reference.hpp"
#include "pipeline/shearable.hpp"
#include "pipeline/stage_data.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"

namespace rm {

std::string dropFragmentsCsv(const std::vector<DropRecord>& records) {
  std::vector<RibbonFragment> all;
  for (const DropRecord& d : records) all.insert(all.end(), d.fragments.begin(), d.fragments.end());
  return ribbonFragmentsCsv(all);
}

std::string impactFragmentsCsv(const DropTestSpec& spec, const std::vector<DropRecord>& records) {
  std::string s = "formula,zone,mass_kg,sieve_size_m,longest_m\n";
  for (const DropRecord& d : records) {
    for (const RibbonFragment& f : d.fragments) {
      appendText(s, "%s,%s,%.9g,%.6g,%.6g\n", formulaName(spec.formula), spec.zoneName(), f.mass,
                 f.sieve_size, f.longest);
    }
  }
  return s;
}

std::string dropRibbonsCsv(const std::vector<DropRecord>& records) {
  std::string s =
      "ribbon,seed,impact_time_s,end_time_s,settled,ke_before_J,ke_after_J,gravity_work_J,"
      "energy_ratio,bonds_total,bonds_broken,fragments,largest_mass_fraction,steps,wall_s,"
      "cpu_s,angle_deg,shearable_mass_fraction\n";
  for (const DropRecord& d : records) {
    double largest = 0;
    for (const RibbonFragment& f : d.fragments) largest = std::max(largest, f.mass);
    appendText(
        s, "%d,%llu,%.7f,%.7f,%d,%.6e,%.6e,%.6e,%.5f,%d,%d,%d,%.5f,%lld,%.3f,%.3f,%.4f,%.5f\n",
        d.ribbon, static_cast<unsigned long long>(d.seed), d.impact_time, d.end_time,
        d.settled ? 1 : 0, d.ke_before, d.ke_after, d.gravityWork(), d.energyRatio(), d.bonds_total,
        d.bonds_broken, static_cast<int>(d.fragments.size()), largest / d.mass, d.steps,
        d.wall_seconds, d.cpu_seconds, d.angle_deg, d.shearableFraction());
  }
  return s;
}

nlohmann::json dropTestSummaryJson(const DropTestSpec& spec, const DropTestResult& r) {
  nlohmann::json j = sceneSummary("drop_test", r);
  j["formula"] = formulaName(spec.formula);
  j["zone"] = spec.zoneName();
  j["impact_speed_m_s"] = spec.impact.speed;
  j["impact_angle_deg"] = spec.impact.angle_deg;
  j["impact_angle_sd_deg"] = spec.impact.angle_sd_deg;
  j["ribbons"] = spec.ribbons;
  j["ribbons_done"] = static_cast<int>(r.records.size());
  j["ribbons_settled"] = static_cast<int>(std::count_if(
      r.records.begin(), r.records.end(), [](const DropRecord& d) { return d.settled; }));
  j["spheres_per_ribbon"] = r.spheres;
  j["spheres_long"] = spec.resolvedRibbon().spheresLong();
  j["spheres_wide"] = spec.resolvedRibbon().spheresWide();
  j["ribbon_mass_kg"] = spec.resolvedRibbon().mass();
  writeRibbonBondSummary(j, spec.resolvedRibbon(), spec.resolvedBond());
  j["bond_time_step_s"] = r.bond_time_step;
  writeSolverSummary(j, spec.solver.contact_model, r.threads, spec.stepLimits());
  j["bond_strength_cov"] = spec.bond.strength_cov;
  const DropStats& s = r.stats;
  j["stats"] = {{"speed_m_s", spec.impact.speed},
                {"fragments_per_ribbon_mean", s.fragments_mean},
                {"fragments_per_ribbon_sd", s.fragments_sd},
                {"largest_fragment_mass_fraction_mean", s.largest_fraction_mean},
                {"passing_3350um_mass_fraction", s.passing_3350},
                {"passing_1000um_mass_fraction", s.passing_1000},
                {"shearable_mass_fraction", s.shearable},
                {"shearable_per_ribbon", intervalJson(s.shearable_per_ribbon)},
                {"fragments_per_ribbon", intervalJson(s.fragments_per_ribbon)},
                {"impact_angle_deg", intervalJson(s.angle_deg)},
                {"energy_ratio_mean", s.energy_ratio_mean},
                {"energy_ratio_sd", s.energy_ratio_sd},
                {"bonds_broken_fraction", s.bonds_broken_fraction}};
  double wall = 0, cpu = 0;
  long long ss = 0;
  for (const DropRecord& d : r.records) {
    wall += d.wall_seconds;
    cpu += d.cpu_seconds;
    ss += d.sphere_steps;
  }
  const double n = std::max<std::size_t>(1, r.records.size());
  j["cost_per_ribbon"] = {
      {"wall_s", wall / n}, {"cpu_s", cpu / n}, {"sphere_steps", static_cast<double>(ss) / n}};
  nlohmann::json ribbons = nlohmann::json::array();
  for (const DropRecord& d : r.records) {
    ribbons.push_back({{"ribbon", d.ribbon},
                       {"settled", d.settled},
                       {"angle_deg", d.angle_deg},
                       {"impact_time_s", d.impact_time},
                       {"end_time_s", d.end_time},
                       {"ke_before_J", d.ke_before},
                       {"ke_after_J", d.ke_after},
                       {"gravity_work_J", d.gravityWork()},
                       {"energy_ratio", d.energyRatio()},
                       {"bonds_broken", d.bonds_broken},
                       {"energy_excess_fraction", d.energy_excess},
                       {"fragments", static_cast<int>(d.fragments.size())}});
  }
  j["per_ribbon"] = ribbons;
  const auto shear = readShearableCsv(paperDataDir() + "/shearable_fraction.csv");
  const double e = spec.contact.pair(Material::Ribbon, Material::Steel).restitution;
  j["reference"] = {
      {"bond_wave_stress_per_speed_Pa_s_per_m", bondWaveStressPerSpeed(spec)},
      {"wave_critical_speed_m_s", {waveCriticalSpeed(spec, e), waveCriticalSpeed(spec, 0.0)}},
      {"paper_shearable_fraction", shear.at(formulaName(spec.formula))},
      {"paper_fig15",
       "qualitative: formula B breaks more than A, and 4 m/s much more than 2.75 m/s"},
      {"source", "paper 2.6, 3.5 (data/paper/shearable_fraction.csv)"}};
  return j;
}

namespace {

void printDropTestReport(const DropTestSpec& spec, const DropTestResult& r,
                         const nlohmann::json& summary) {
  const DropStats& s = r.stats;
  printReportHeadline(
      "drop_test", r,
      formatText("formula %s at %.2f m/s (%s), %d ribbons of %d spheres", formulaName(spec.formula),
                 spec.impact.speed, spec.zoneName(), s.ribbons, r.spheres));
  printReportLine(
      formatText("fragments per ribbon %.2f +- %.2f; largest fragment %.1f %% of the ribbon; "
                 "bonds broken %.2f %%",
                 s.fragments_mean, s.fragments_sd, 100 * s.largest_fraction_mean,
                 100 * s.bonds_broken_fraction));
  printReportLine(
      formatText("passing 3.35 mm %.2f %%, 1 mm %.2f %% by mass; shearable (<= 20 mm) %.1f %%%s",
                 100 * s.passing_3350, 100 * s.passing_1000, 100 * s.shearable,
                 intervalText(s.shearable_per_ribbon, 100, " over the ribbons").c_str()));
  if (spec.impact.angle_sd_deg > 0) {
    printReportLine(formatText("impact angles %.1f +- %.1f deg (drawn about %.1f, sd %.1f)",
                               s.angle_deg.mean, s.angle_deg.sd, spec.impact.angle_deg,
                               spec.impact.angle_sd_deg));
  }
  printReportLine(formatText("kinetic energy after / before %.3f +- %.3f", s.energy_ratio_mean,
                             s.energy_ratio_sd));
  const auto& cost = summary["cost_per_ribbon"];
  printReportLine(formatText("dt %.3g s; per ribbon wall %.2f s, CPU %.2f s; %.3g sphere-steps/s",
                             r.bond_time_step, cost["wall_s"].get<double>(),
                             cost["cpu_s"].get<double>(),
                             summary["sphere_steps_per_s"].get<double>()));
  printReportLine(solverReport(spec.solver.contact_model, r.threads, spec.stepLimits()));
}

}  // namespace

void reportDropTest(const RunContext& context, const DropTestSpec& spec, const DropTestResult& r) {
  const nlohmann::json summary = dropTestSummaryJson(spec, r);
  writeRunOutputs(context,
                  {{kDropFragmentsFile, dropFragmentsCsv(r.records)},
                   {kDropImpactFragmentsFile, impactFragmentsCsv(spec, r.records)},
                   {kDropRibbonsFile, dropRibbonsCsv(r.records)}},
                  summary);
  printDropTestReport(spec, r, summary);
}

}  // namespace rm
