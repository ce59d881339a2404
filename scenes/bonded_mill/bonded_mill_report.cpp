#include "bonded_mill/bonded_mill_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/formula_bond.hpp"
#include "core/paper_reference.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"

namespace rm {

std::string barSeriesCsv(const BondedMillScene& scene) {
  std::string s = "time_s,bar,max_force_N,contacts_at_max,stress_at_max_Pa,mean_force_N\n";
  const double dt = scene.dt();
  const double area = std::pow(scene.ribbonSpec().sphereDiameter(), 2);
  const auto& bars = scene.barSamples();
  if (bars.empty() || bars[0].empty()) return s;
  const long long per = std::max(1LL, std::llround(scene.spec().series_interval / dt));
  const long long n = static_cast<long long>(bars[0].size());
  for (long long start = 0; start < n; start += per) {
    const long long end = std::min(n, start + per);
    for (std::size_t b = 0; b < bars.size(); ++b) {
      float best = 0;
      int c = 0;
      double sum = 0;
      for (long long i = start; i < end; ++i) {
        const BarSample& x = bars[b][i];
        sum += x.force;
        if (x.force > best) {
          best = x.force;
          c = x.contacts;
        }
      }
      const double sigma = c > 0 ? best / (c * area) : 0.0;
      appendText(s, "%.6f,%zu,%.6g,%d,%.6g,%.6g\n", scene.firstSampleTime() + end * dt, b, best, c,
                 sigma, sum / static_cast<double>(end - start));
    }
  }
  return s;
}

std::string troughExitsCsv(const std::vector<TroughExit>& exits) {
  std::string s = "ribbon,release_time_s,exit_time_s,residence_s,spheres,mass_kg,sieve_size_m\n";
  for (const TroughExit& e : exits) {
    appendText(s, "%d,%.6f,%.6f,%.6f,%d,%.9g,%.6g\n", e.ribbon, e.release_time, e.time,
               e.time - e.release_time, e.spheres, e.mass, e.sieve_size);
  }
  return s;
}

namespace {

const char* kindName(int k) {
  return k == 0 ? "all" : k == 1 ? "impacts" : "sweeps";
}
const ShearEventStats& ofKind(const SampledEventStats& s, int k) {
  return k == 0 ? s.all : k == 1 ? s.impacts : s.sweeps;
}
// "every_step", "every_1ms", "every_5ms", ...
std::string intervalName(double interval) {
  if (interval <= 0) return "every_step";
  return formatText("every_%gms", 1e3 * interval);
}

}  // namespace

std::string eventStatisticsCsv(const std::vector<SampledEventStats>& sampled) {
  std::string s =
      "interval_s,kind,events,truncated,max_stress_kPa,average_stress_kPa,t_shear_s,strain,"
      "sd_max_stress_kPa,sd_average_stress_kPa,sd_t_shear_s\n";
  for (const SampledEventStats& x : sampled) {
    for (int k = 0; k < 3; ++k) {
      const ShearEventStats& st = ofKind(x, k);
      appendText(s, "%g,%s,%d,%d", x.interval, kindName(k), st.events, st.truncated);
      if (st.events == 0) {
        s += ",,,,,,,\n";
        continue;
      }
      appendText(s, ",%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", 1e-3 * st.max_stress,
                 1e-3 * st.average_stress, st.t_shear, st.strain, 1e-3 * st.sd_max_stress,
                 1e-3 * st.sd_average_stress, st.sd_t_shear);
    }
  }
  return s;
}

std::string millConditionsCsv(const BondedMillSpec& spec, const ShearEventStats& stats) {
  const MillCondition c =
      millCondition(stats, conditionName(spec), formulaName(spec.formula), spec.mill.speed_rpm,
                    spec.mill.bar_count, spec.resolvedRibbon().length);
  std::string s =
      "condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,"
      "avg_stress_Pa,t_shear_s,strain,shear_angle_deg\n";
  if (stats.events == 0) {
    // No shearing event: no stress, duration or strain was measured. The row keeps the
    // condition and leaves those values empty (not 0, which would read as a measured zero
    // stress); predict --conditions refuses it.
    appendText(s, "%s,%s,%.6g,%d,%.6g,,,,,\n", c.name.c_str(), c.formula.c_str(), c.speed_rpm,
               c.bars, c.ribbon_length);
  } else {
    appendText(s, "%s,%s,%.6g,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", c.name.c_str(),
               c.formula.c_str(), c.speed_rpm, c.bars, c.ribbon_length, c.max_stress, c.avg_stress,
               c.t_shear, c.strain, stats.theta_deg);
  }
  return s;
}

nlohmann::json bondedMillSummaryJson(const BondedMillSpec& spec, const BondedMillResult& r) {
  nlohmann::json j = sceneSummary("bonded_mill", r);  // the "scene" key, as every scene's
  j["condition"] = conditionName(spec);
  j["formula"] = formulaName(spec.formula);
  j["speed_rpm"] = spec.mill.speed_rpm;
  const RibbonSpec ribbon = spec.resolvedRibbon();
  const BondSpec bond = spec.resolvedBond();
  j["ribbon_length_m"] = ribbon.length;
  j["ribbon_width_m"] = ribbon.width;
  writeRibbonBondSummary(j, ribbon, bond);
  j["bar_trough_gap_m"] = spec.mill.bar_trough_gap;
  j["bar_speed_m_s"] = spec.mill.barSpeed();
  writeSolverSummary(j, spec.solver.contact_model, r.threads, spec.stepLimits());
  j["ribbons_released"] = r.ribbons_released;
  j["last_release_s"] = r.last_release;
  j["casing"] = {{"enabled", spec.casing.enabled},
                 {"roof_height_m", spec.casing.roof_height},
                 {"highest_sphere_top_m", r.highest_sphere_top},
                 {"mill_wall_top_m", 2 * spec.mill.troughRadius()},
                 {"steps_above_mill_walls", r.steps_above_mill_walls}};
  j["spheres"] = r.spheres;
  j["bonds"] = r.bonds_total;
  j["bonds_broken"] = r.bonds_broken;
  // What broke them (bond.hpp's three-way rule): a bar pinning a sphere against the trough
  // loads its bonds in shear and bending, not through the sphere.
  j["bonds_broken_by_mode"] = nlohmann::json::object();
  for (BreakMode m : {BreakMode::Tension, BreakMode::Shear, BreakMode::Compression}) {
    j["bonds_broken_by_mode"][breakModeName(m)] = r.broken_by_mode[static_cast<int>(m)];
  }
  j["energy_excess_fraction"] = r.energy_excess;
  j["fragments"] = static_cast<int>(r.fragments.size());
  j["mass_kg"] = r.total_mass;
  j["fragment_mass_kg"] = r.fragment_mass;
  j["events"] = r.stats.events;
  j["events_truncated"] = r.stats.truncated;
  j["merge_gap_s"] = spec.merge_gap;
  j["cell_height_m"] = spec.cell_height;
  // Table 8's columns; null without a shearing event (nothing was measured).
  const bool measured = r.stats.events > 0;
  auto value = [measured](double v) { return valueOrNull(measured, v); };
  j["max_stress_kPa"] = value(1e-3 * r.stats.max_stress);
  j["average_stress_kPa"] = value(1e-3 * r.stats.average_stress);
  j["t_shear_s"] = value(r.stats.t_shear);
  j["strain"] = value(r.stats.strain);
  j["theta_deg"] = value(r.stats.theta_deg);
  j["sd_max_stress_kPa"] = value(1e-3 * r.stats.sd_max_stress);
  j["sd_average_stress_kPa"] = value(1e-3 * r.stats.sd_average_stress);
  j["sd_t_shear_s"] = value(r.stats.sd_t_shear);
  nlohmann::json sens = nlohmann::json::array();
  for (const SensitivityRow& s : r.sensitivity) {
    sens.push_back({{"merge_gap_s", s.merge_gap},
                    {"events", s.stats.events},
                    {"max_stress_kPa", 1e-3 * s.stats.max_stress},
                    {"average_stress_kPa", 1e-3 * s.stats.average_stress},
                    {"t_shear_s", s.stats.t_shear}});
  }
  j["merge_gap_sensitivity"] = sens;
  // Table 8's columns per save interval and kind (campaign tables pool these by run).
  j["sample_interval_s"] = spec.sample_interval;
  nlohmann::json sampled = nlohmann::json::object();
  for (const SampledEventStats& x : r.sampled) {
    nlohmann::json at = nlohmann::json::object();
    for (int k = 0; k < 3; ++k) {
      const ShearEventStats& st = ofKind(x, k);
      auto v = [&st](double val) { return valueOrNull(st.events > 0, val); };
      at[kindName(k)] = {{"events", st.events},
                         {"max_stress_kPa", v(1e-3 * st.max_stress)},
                         {"average_stress_kPa", v(1e-3 * st.average_stress)},
                         {"t_shear_s", v(st.t_shear)},
                         {"strain", v(st.strain)}};
    }
    sampled[intervalName(x.interval)] = at;
  }
  j["sampled"] = sampled;
  // What the seed drew (release.draws).
  nlohmann::json ribbons = nlohmann::json::array();
  for (std::size_t k = 0; k < r.draws.size(); ++k) {
    ribbons.push_back({{"release_time_s", r.release_times[k]},
                       {"delay_s", r.draws[k].delay},
                       {"offset_across_m", r.draws[k].offset_across},
                       {"offset_along_m", r.draws[k].offset_along},
                       {"tilt_deg", r.draws[k].tilt_deg}});
  }
  j["release_draws"] = {{"initial_phase_deg", r.initial_phase_deg}, {"ribbons", ribbons}};
  if (spec.trough_sieve.enabled) {
    double m = 0;
    for (const TroughExit& e : r.exits) m += e.mass;
    j["trough_sieve"] = {{"aperture_m", spec.trough_sieve.aperture},
                         {"exits", static_cast<int>(r.exits.size())},
                         {"exited_mass_fraction", r.total_mass > 0 ? m / r.total_mass : 0.0}};
  }
  if (const std::optional<MillCondition> c = paperTable8Row(spec)) {
    j["paper"] = {{"max_stress_kPa", 1e-3 * c->max_stress},
                  {"average_stress_kPa", 1e-3 * c->avg_stress},
                  {"t_shear_s", c->t_shear},
                  {"strain", c->strain}};
  }
  return j;
}

std::optional<MillCondition> paperTable8Row(const BondedMillSpec& spec) {
  const RibbonSpec ribbon = spec.resolvedRibbon();
  for (const MillCondition& c : readConditionsCsv(paperDataDir() + "/table8_mill_conditions.csv")) {
    if (c.formula == formulaName(spec.formula) &&
        std::fabs(c.speed_rpm - spec.mill.speed_rpm) < 1e-9 &&
        std::fabs(c.ribbon_length - ribbon.length) < 1e-6) {
      return c;
    }
  }
  return std::nullopt;
}

void noteBondedMillSeed(const BondedMillSpec& spec) {
  const ReleaseDrawSpec& d = spec.release.draws;
  const bool draws = d.phase || (d.jitter > 0 && spec.release.ribbon_count > 1) ||
                     d.offset_across > 0 || d.offset_along > 0 || d.tilt_band_deg > 0;
  if (draws || spec.resolvedBond().strength_cov != 0) return;
  std::fprintf(stderr,
               "bonded_mill: note: no release draw and bond.strength_cov 0, so run.seed changes "
               "nothing (every seed gives this same run); for run-to-run scatter use the "
               "release draws (release.draw_phase, release.jitter, ...) or bond.strength_cov\n");
}

namespace {

void printBondedMillReport(const BondedMillSpec& spec, const BondedMillResult& r,
                           const nlohmann::json& summary) {
  printReportHeadline(
      "bonded_mill", r,
      formatText("%s, %d ribbons (%d spheres, %d of %d bonds broken, %d fragments)",
                 conditionName(spec).c_str(), r.ribbons_released, r.spheres, r.bonds_broken,
                 r.bonds_total, static_cast<int>(r.fragments.size())));
  const auto& st = r.stats;
  printReportLine(formatText(
      "simulated: %d shearing events (%d still open at the end, left out)%s", st.events,
      st.truncated,
      spec.sample_interval > 0
          ? formatText(", read from samples every %g ms", 1e3 * spec.sample_interval).c_str()
          : ""));
  if (st.events > 0) {
    printReportLine(
        formatText("max stress %.2f kPa, average stress %.3f kPa, t_shear %.4f s, strain %.1f, "
                   "theta %.1f deg (h %.2f mm)",
                   1e-3 * st.max_stress, 1e-3 * st.average_stress, st.t_shear, st.strain,
                   st.theta_deg, 1e3 * spec.cell_height));
  } else {
    printReportLine("no shearing event: no stress, t_shear or strain (null in summary.json)");
  }
  // Every reported save interval, impacts and sweeps apart (event_statistics.csv).
  for (const SampledEventStats& x : r.sampled) {
    std::string line = x.interval > 0 ? formatText("samples every %g ms:", 1e3 * x.interval)
                                      : std::string("every step:");
    for (int k = 1; k < 3; ++k) {
      const ShearEventStats& e = ofKind(x, k);
      line += formatText(" %s %d", kindName(k), e.events);
      if (e.events > 0) {
        line += formatText(" (max %.1f kPa, t_shear %.4f s)", 1e-3 * e.max_stress, e.t_shear);
      }
      if (k == 1) line += ",";
    }
    printReportLine(line);
  }
  printReportLine(
      formatText("release draws: rotor phase %.1f deg at the first release", r.initial_phase_deg));
  if (summary.contains("paper")) {
    const auto& p = summary["paper"];
    printReportLine(
        formatText("paper Table 8: max %.1f kPa, average %.3f kPa, t_shear %.2f s, strain %.0f",
                   p["max_stress_kPa"].get<double>(), p["average_stress_kPa"].get<double>(),
                   p["t_shear_s"].get<double>(), p["strain"].get<double>()));
  }
  const std::string roof =
      spec.casing.enabled ? formatText("%.3f m", spec.casing.roof_height) : std::string("none");
  printReportLine(formatText(
      "highest sphere top %.3f m (mill walls %.3f m, casing roof %s), %lld steps above the "
      "mill walls",
      r.highest_sphere_top, 2 * spec.mill.troughRadius(), roof.c_str(), r.steps_above_mill_walls));
  if (summary.contains("trough_sieve")) {
    printReportLine(
        formatText("trough sieve: %d fragments left the mill (%.1f %% of the mass)",
                   summary["trough_sieve"]["exits"].get<int>(),
                   100 * summary["trough_sieve"]["exited_mass_fraction"].get<double>()));
  }
  printReportLine(formatText("bonds broken in tension %d, shear %d, compression %d",
                             r.broken_by_mode[0], r.broken_by_mode[1], r.broken_by_mode[2]));
  printReportLine(
      formatText("mass %.6g kg made, %.6g kg in fragments; dt %.3g s, wall %.1f s, cpu %.1f s, "
                 "%.3g sphere-steps/s",
                 r.total_mass, r.fragment_mass, r.time_step, r.wall_seconds, r.cpu_seconds,
                 summary["sphere_steps_per_s"].get<double>()));
  printReportLine(solverReport(spec.solver.contact_model, r.threads, spec.stepLimits()));
}

}  // namespace

void reportBondedMill(const RunContext& context, const BondedMillSpec& spec,
                      const BondedMillResult& r) {
  std::vector<RunFile> files = {
      {kMillBarSeriesFile, r.series_csv},
      {kMillEventsFile, shearEventsCsv(r.events)},
      {kMillEventStatisticsFile, eventStatisticsCsv(r.sampled)},
      {kMillFragmentsFile, ribbonFragmentsCsv(r.fragments)},
      {kMillConditionsFile, millConditionsCsv(spec, r.stats)},
      {kMillEventHistoriesFile,
       eventHistoriesCsv(r.histories, conditionName(spec), spec.history_stride)}};
  if (spec.trough_sieve.enabled) files.push_back({kMillTroughExitsFile, troughExitsCsv(r.exits)});
  const nlohmann::json summary = bondedMillSummaryJson(spec, r);
  writeRunOutputs(context, files, summary);
  printBondedMillReport(spec, r, summary);
}

}  // namespace rm
