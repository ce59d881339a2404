#include "shear_cell/shear_cell_report.hpp"

#include <cstdio>
#include <filesystem>
#include <numbers>

#include <nlohmann/json.hpp>

#include "core/paper_reference.hpp"
#include "pipeline/stage_data.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"

namespace rm {

std::string shearEventsTableCsv(const ShearCellSpec& spec, const ShearCellResult& r) {
  std::string s =
      "event,rotation_deg,contents_mass_kg,passing_mass_kg,passing_pct,cumulative_pct,"
      "normal_stress_Pa,target_stress_Pa,lid_on_base_fraction,lid_rise_m,work_J,kinetic_mean_J,"
      "kinetic_max_J,bonds_broken,fragments_after,wall_s,cpu_s,sphere_steps,"
      "stress_off_target\n";
  for (const ShearEventRecord& e : r.events) {
    appendText(s,
               "%d,%.4f,%.6e,%.6e,%.4f,%.4f,%.6e,%.6e,%.5e,%.5e,%.5e,%.5e,%.5e,%d,%d,%.3f,"
               "%.3f,%lld,%d\n",
               e.event, e.rotation_deg, e.contents_mass, e.passing_mass, 100 * e.passing_fraction,
               100 * e.cumulative_fraction, e.normal_stress, spec.targetStress(), e.lid_on_base,
               e.lid_rise, e.work, e.kinetic_mean, e.kinetic_max, static_cast<int>(e.bonds_broken),
               e.contents_fragments, e.wall_s, e.cpu_s, e.sphere_steps,
               e.stress_off_target ? 1 : 0);
  }
  return s;
}

std::string shearEventsCsv(const std::string& condition, const ShearCellResult& r) {
  std::string s = "condition,event,mass_kg,sieve_size_m\n";
  for (const ShearEventRecord& e : r.events) {
    for (const CellFragment& f : e.contents) {
      appendText(s, "%s,%d,%.9e,%.6e\n", condition.c_str(), e.event, f.mass, f.sieve_size);
    }
  }
  return s;
}

std::string passingFragmentsCsv(const std::vector<CellFragment>& passing) {
  std::string s = "event,piece,fragment,spheres,mass_kg,sieve_size_m,longest_m\n";
  for (const CellFragment& f : passing) {
    appendText(s, "%d,%d,%d,%d,%.9e,%.6e,%.6e\n", f.event, f.piece, f.fragment, f.spheres, f.mass,
               f.sieve_size, f.longest);
  }
  return s;
}

std::vector<double> paperCumulativePassing(const std::string& condition) {
  static const std::vector<PassingSeries> series =
      readPassingCsv(paperDataDir() + "/table9_passing.csv");
  for (const PassingSeries& s : series) {
    if (s.condition == condition) return s.cumulative;
  }
  return {};
}

nlohmann::json shearCellSummaryJson(const ShearCellSpec& spec, const ShearCellResult& r) {
  nlohmann::json j = sceneSummary("shear_cell", r);
  j["formula"] = formulaName(spec.formula);
  writeSolverSummary(j, spec.solver.contact_model, r.threads, spec.stepLimits());
  j["condition"] = spec.load.condition;
  j["shear_conditions"] = spec.shearConditionName();
  j["target_normal_stress_Pa"] = r.target_stress;
  j["lid_force_N"] = r.lid_force;
  j["load_area_m2"] = r.load_area;
  j["feed_sector_deg"] = spec.feedSectorAngle() * 180 / std::numbers::pi;
  j["strain_per_event"] = r.strain;
  j["rotation_per_event_deg"] = r.rotation_deg;
  j["base_speed_m_s"] = spec.load.speed;
  j["pieces"] = r.pieces;
  j["spheres"] = r.spheres;
  j["sheared_mass_kg"] = r.sheared_mass;
  j["set_aside_mass_kg"] = r.set_aside_mass;
  j["set_aside_pieces"] = r.set_aside_count;
  j["mass_scale"] = spec.mass_scale;
  j["lid_mass_kg_scaled"] = r.lid_mass;
  j["energy_ratio"] = r.energy_ratio;
  j["energy_excess_fraction"] = r.energy_excess;
  j["bonds_broken"] = r.bonds_broken;
  j["bonds_broken_settling"] = r.bonds_broken_settling;
  j["events_off_target"] = r.events_off_target;
  j["stress_tolerance"] = kStressTolerance;
  j["inertial_number"] = r.inertial_number;
  j["events_to_pass_all"] =
      r.events_to_pass_all > 0 ? nlohmann::json(r.events_to_pass_all) : nlohmann::json(nullptr);
  j["first_event_passing_pct"] = r.events.empty()
                                     ? nlohmann::json(nullptr)
                                     : nlohmann::json(100 * r.events[0].passing_fraction);
  nlohmann::json ev = nlohmann::json::array();
  double stressSum = 0;
  for (const ShearEventRecord& e : r.events) {
    stressSum += e.normal_stress;
    ev.push_back({{"event", e.event},
                  {"rotation_deg", e.rotation_deg},
                  {"passing_mass_kg", e.passing_mass},
                  {"passing_pct", 100 * e.passing_fraction},
                  {"cumulative_pct", 100 * e.cumulative_fraction},
                  {"normal_stress_Pa", e.normal_stress},
                  {"lid_on_base_fraction", e.lid_on_base},
                  {"work_J", e.work},
                  {"kinetic_max_J", e.kinetic_max},
                  {"bonds_broken", e.bonds_broken},
                  {"stress_off_target", e.stress_off_target},
                  {"wall_s", e.wall_s},
                  {"cpu_s", e.cpu_s},
                  {"sphere_steps", e.sphere_steps}});
  }
  j["events"] = ev;
  j["mean_normal_stress_Pa"] =
      r.events.empty() ? nlohmann::json(nullptr) : nlohmann::json(stressSum / r.events.size());
  const std::vector<double> paper = paperCumulativePassing(spec.load.condition);
  nlohmann::json ref;
  ref["source"] = "paper Table 9 (data/paper/table9_passing.csv)";
  if (!paper.empty()) {
    nlohmann::json pct = nlohmann::json::array();
    int all = -1;
    for (std::size_t k = 0; k < paper.size(); ++k) {
      pct.push_back(100 * paper[k]);
      if (all < 0 && paper[k] >= 1.0 - 1e-12) all = static_cast<int>(k) + 1;
    }
    ref["cumulative_pct"] = pct;
    ref["first_event_passing_pct"] = 100 * paper[0];
    ref["events_to_pass_all"] = all > 0 ? nlohmann::json(all) : nlohmann::json(nullptr);
    nlohmann::json diff = nlohmann::json::array();
    for (std::size_t k = 0; k < r.events.size() && k < paper.size(); ++k) {
      diff.push_back(100 * (r.events[k].cumulative_fraction - paper[k]));
    }
    ref["cumulative_difference_pct_points"] = diff;
  }
  j["paper"] = ref;
  return j;
}

namespace {

void printShearCellReport(const ShearCellSpec& spec, const ShearCellResult& r,
                          const nlohmann::json& summary) {
  printReportHeadline("shear_cell", r,
                      formatText("formula %s, condition %s, %d pieces, %d spheres",
                                 summary["formula"].get<std::string>().c_str(),
                                 spec.load.condition.c_str(), r.pieces, r.spheres));
  printReportLine(formatText("%.1f kPa on %.0f mm^2 (%.1f N), %.0f deg per event (strain %.0f)",
                             1e-3 * r.target_stress, 1e6 * r.load_area, r.lid_force, r.rotation_deg,
                             r.strain));
  const std::vector<double> paper = paperCumulativePassing(spec.load.condition);
  for (const ShearEventRecord& e : r.events) {
    const std::size_t k = static_cast<std::size_t>(e.event - 1);
    printReportLine(formatText(
        "event %d: %5.1f %% passed, cumulative %5.1f %% (paper %s), lid %.1f kPa", e.event,
        100 * e.passing_fraction, 100 * e.cumulative_fraction,
        k < paper.size() ? std::to_string(static_cast<int>(100 * paper[k])).c_str() : "-",
        1e-3 * e.normal_stress));
  }
  printReportLine(formatText("energy ratio %.2g, dt %.3g s, wall %.1f s, %.3g sphere-steps/s",
                             r.energy_ratio, r.time_step, r.wall_seconds,
                             summary["sphere_steps_per_s"].get<double>()));
  printReportLine(solverReport(spec.solver.contact_model, r.threads, spec.stepLimits()));
  if (r.set_aside_count > 0) {
    printReportLine(formatText("%d pieces (%.3g kg) set aside: longer than %.0f mm",
                               r.set_aside_count, r.set_aside_mass, 1e3 * spec.feed.max_longest));
  }
}

}  // namespace

void reportShearCell(const RunContext& context, const ShearCellSpec& spec,
                     const ShearCellResult& r) {
  const nlohmann::json summary = shearCellSummaryJson(spec, r);
  writeRunOutputs(context,
                  {{kCellEventsFile, shearEventsTableCsv(spec, r)},
                   {kCellShearEventsFile, shearEventsCsv(spec.load.condition, r)},
                   {kCellPassingFile, passingFragmentsCsv(r.passing)}},
                  summary);
  printShearCellReport(spec, r, summary);
}

}  // namespace rm
