#include "clumped_mill/clumped_mill_report.hpp"

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/paper_reference.hpp"
#include "core/stats.hpp"
#include "run/run_io.hpp"
#include "run/run_state.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"

namespace rm {

std::string missesMessage(const ClumpedMillSummary& s) {
  return std::to_string(s.n_missed) + " of " + std::to_string(s.n_released) +
         " ribbons had no contact within run.follow_time: the split and speeds are of the " +
         std::to_string(s.n_hit) + " that hit, and may be biased";
}

std::string impactsCsv(const std::vector<FirstImpact>& impacts) {
  std::string s =
      "ribbon,release_time_s,release_y_m,yaw_deg,hit,time_s,partner,partner_index,zone,"
      "x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,speed_m_s,partner_surface_speed_m_s\n";
  for (const auto& r : impacts) {
    appendText(s, "%d,%.6f,%.6f,%.3f,%d,%.6f,%s,%d,%s,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f,%.5f,%.5f\n",
               r.ribbon, r.release_time, r.release_y, r.yaw_deg, r.hit ? 1 : 0, r.time,
               partnerName(r.partner), r.partner_index, r.hit ? zoneName(r.zone) : "none",
               r.point.x(), r.point.y(), r.point.z(), r.velocity.x(), r.velocity.y(),
               r.velocity.z(), r.speed, r.partner_speed);
  }
  return s;
}

nlohmann::json clumpedMillSummaryJson(const ClumpedMillSpec& spec, const ClumpedMillResult& r) {
  const ClumpedMillSummary& s = r.summary;
  const bool misses = r.status == RunStatus::Finished && s.n_missed > 0;
  nlohmann::json j =
      sceneSummary("clumped_mill", r, misses ? runStateName(RunState::FinishedWithMisses) : "");
  if (misses) j["status_message"] = missesMessage(s);
  if (r.status == RunStatus::Finished && !misses) {
    j["status_message"] = "every ribbon had its first impact within run.follow_time (" +
                          std::to_string(s.n_hit) + " of " + std::to_string(s.n_released) + ")";
  }
  j["mode"] = spec.mode == ImpactMode::Kept          ? "kept"
              : spec.mode == ImpactMode::FirstImpact ? "first_impact"
                                                     : "kinematic";
  j["ribbon_density_kg_m3"] = spec.resolvedRibbon().density;
  j["n_released"] = s.n_released;
  j["n_hit"] = s.n_hit;
  j["n_missed"] = s.n_missed;
  j["n_top"] = s.n_top;
  j["n_bottom"] = s.n_bottom;
  // No value is written as null, never as a 0 that reads like a measurement: the split needs
  // a hit, a mean speed a hit in its zone, a standard deviation two.
  j["top_fraction"] = valueOrNull(s.n_hit > 0, s.top_fraction);
  j["top_fraction_se"] = valueOrNull(s.n_hit > 0, s.top_fraction_se);
  const Interval ci = wilsonInterval(s.n_top, s.n_hit);
  j["top_fraction_ci95"] = {ci.low, ci.high};
  j["top_fraction_ci95_method"] = "Wilson score";
  j["mean_top_speed_m_s"] = valueOrNull(s.n_top > 0, s.mean_top_speed);
  j["sd_top_speed_m_s"] = valueOrNull(s.n_top > 1, s.sd_top_speed);
  j["mean_bottom_speed_m_s"] = valueOrNull(s.n_bottom > 0, s.mean_bottom_speed);
  j["sd_bottom_speed_m_s"] = valueOrNull(s.n_bottom > 1, s.sd_bottom_speed);
  j["first_partner_counts"] = {
      {"bar", s.n_bar}, {"trough", s.n_trough}, {"wall", s.n_wall}, {"ribbon", s.n_ribbon}};
  j["bar_speed_m_s"] = spec.mill.barSpeed();
  const PaperFirstImpacts& paper = paperFirstImpacts();
  j["paper_average_over_8_cases"] = {{"top_fraction", paper.top_fraction},
                                     {"mean_top_speed_m_s", paper.mean_top_speed},
                                     {"mean_bottom_speed_m_s", paper.mean_bottom_speed},
                                     {"source", "section 3.1 (data/paper)"}};
  return j;
}

namespace {

void printClumpedMillReport(const RunContext& context, const ClumpedMillResult& r,
                            const nlohmann::json& summary) {
  const ClumpedMillSummary& s = r.summary;
  printReportHeadline(
      "clumped_mill", r,
      formatText("%s mode, %d ribbons (%d hit, %d missed)",
                 summary["mode"].get<std::string>().c_str(), s.n_released, s.n_hit, s.n_missed),
      summary["status"].get<std::string>());
  const Interval ci = wilsonInterval(s.n_top, s.n_hit);
  auto speed = [](int n, double mean, double sd) {
    if (n == 0) return std::string("none");
    return n > 1 ? formatText("%.3f m/s (sd %.3f)", mean, sd)
                 : formatText("%.3f m/s (one hit)", mean);
  };
  if (s.n_hit > 0) {
    printReportLine(
        formatText("top impacts    %3d  (%.1f %%, 95 %% CI %.1f-%.1f %%), mean speed %s", s.n_top,
                   100 * s.top_fraction, 100 * ci.low, 100 * ci.high,
                   speed(s.n_top, s.mean_top_speed, s.sd_top_speed).c_str()));
    printReportLine(formatText("bottom impacts %3d  (%.1f %%), mean speed %s", s.n_bottom,
                               100 * (1 - s.top_fraction),
                               speed(s.n_bottom, s.mean_bottom_speed, s.sd_bottom_speed).c_str()));
  } else {
    printReportLine("no ribbon hit anything: no split, no speeds");
  }
  const PaperFirstImpacts& paper = paperFirstImpacts();
  printReportLine(formatText(
      "paper (average of its 8 cases): top %.0f %%, top speed %.2f m/s, bottom ~%.0f m/s",
      100 * paper.top_fraction, paper.mean_top_speed, paper.mean_bottom_speed));
  printReportLine(formatText("wall %.1f s, %.3g sphere-steps/s; outputs in %s", r.wall_seconds,
                             summary["sphere_steps_per_s"].get<double>(), context.outDir.c_str()));
}

}  // namespace

void reportClumpedMill(const RunContext& context, const ClumpedMillSpec& spec,
                       const ClumpedMillResult& r) {
  const nlohmann::json summary = clumpedMillSummaryJson(spec, r);
  writeRunOutputs(context, {{kClumpedImpactsFile, impactsCsv(r.impacts)}}, summary);
  printClumpedMillReport(context, r, summary);
}

}  // namespace rm
