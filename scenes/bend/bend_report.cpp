#include "bend/bend_report.hpp"

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/formula_bond.hpp"
#include "core/paper_reference.hpp"
#include "run/run_io.hpp"
#include "run/scene_cli.hpp"
#include "run/scene_report.hpp"

namespace rm {

double paperSimulatedPeak(Formula f) {
  return paperAdoptedBond(formulaName(f)).breakage_force;
}
double paperMeasuredMean(Formula f) {
  return paperBreakageForces(formulaName(f)).mean;
}

std::string forceCsv(const std::vector<ForceSample>& samples) {
  std::string s = "time_s,displacement_m,force_N,support_force_N,bonds_broken\n";
  for (const ForceSample& f : samples) {
    appendText(s, "%.7f,%.9e,%.6e,%.6e,%d\n", f.time, f.displacement, f.force, f.support_force,
               f.bonds_broken);
  }
  return s;
}

std::string brokenBondsCsv(const std::vector<BrokenBond>& broken) {
  std::string s =
      "time_s,bond,sphere_a,sphere_b,mode,x_m,y_m,z_m,normal_N,shear_N,bending_Nm,"
      "torsion_Nm,tensile_stress_Pa,shear_stress_Pa,compressive_stress_Pa\n";
  for (const BrokenBond& b : broken) {
    appendText(s, "%.7f,%d,%d,%d,%s,%.6e,%.6e,%.6e,%.5e,%.5e,%.5e,%.5e,%.5e,%.5e,%.5e\n", b.time,
               b.bond, b.a, b.b, breakModeName(b.mode), b.position.x(), b.position.y(),
               b.position.z(), b.load.normal, b.load.shear, b.load.bending, b.load.torsion,
               b.stress.tensile, b.stress.shear, b.stress.compressive);
  }
  return s;
}

nlohmann::json bendTestSummaryJson(const BendTestSpec& spec, const BendTestResult& r) {
  nlohmann::json j = sceneSummary("bend_test", r);
  j["formula"] = formulaName(spec.formula);
  // Without a broken bond the largest force is where the blade stopped, not a breakage force:
  // the peak and the break are null (status_message says so), never a number that reads like
  // a measurement.
  const bool broke = !r.broken.empty();
  j["peak_force_N"] = valueOrNull(broke, r.peak_force);
  j["displacement_at_peak_m"] = valueOrNull(broke, r.displacement_at_peak);
  j["largest_force_N"] = r.peak_force;
  j["contact_transient_N"] = r.contact_transient;
  j["transient_travel_m"] = spec.transientTravel();
  j["quasi_static"] = r.quasi_static;
  j["elastic_slope_N_per_m"] = r.elastic_slope;
  j["first_break_displacement_m"] = valueOrNull(broke, r.first_break_displacement);
  int modes[3] = {0, 0, 0};
  for (const BrokenBond& b : r.broken) ++modes[static_cast<int>(b.mode)];
  j["bonds_total"] = r.bonds_total;
  j["bonds_broken"] = static_cast<int>(r.broken.size());
  j["bonds_broken_by_mode"] = {
      {"tension", modes[0]}, {"shear", modes[1]}, {"compression", modes[2]}};
  j["fragments"] = r.fragments;
  j["spheres"] = r.spheres;
  const RibbonSpec ribbon = spec.resolvedRibbon();
  const BondSpec bond = spec.resolvedBond();
  j["spheres_long"] = ribbon.spheresLong();
  j["spheres_wide"] = ribbon.spheresWide();
  writeRibbonBondSummary(j, ribbon, bond);
  j["bond_time_step_s"] = r.bond_time_step;
  writeSolverSummary(j, spec.solver.contact_model, r.threads, spec.stepLimits());
  j["bond_backend"] = bond.backend == BondBackend::Kernel ? "kernel" : "constraint";
  j["bond_substeps"] = bond.substeps;
  j["effective_span_m"] = r.effective_span;
  j["reference"] = {
      {"euler_bernoulli_slope_nominal_span_N_per_m", eulerBernoulliSlope(spec, spec.support.span)},
      {"euler_bernoulli_slope_effective_span_N_per_m",
       r.effective_span > 0 ? eulerBernoulliSlope(spec, r.effective_span) : 0.0},
      {"beam_estimate_peak_nominal_span_N", beamEstimatePeak(spec, spec.support.span)},
      {"beam_estimate_peak_effective_span_N",
       r.effective_span > 0 ? beamEstimatePeak(spec, r.effective_span) : 0.0},
      {"paper_simulated_peak_N", paperSimulatedPeak(spec.formula)},
      {"paper_measured_mean_N", paperMeasuredMean(spec.formula)},
      {"source", "paper Tables 5-7 (data/paper)"}};
  return j;
}

namespace {

void printBendTestReport(const BendTestSpec& spec, const BendTestResult& r,
                         const nlohmann::json& summary) {
  const auto& ref = summary["reference"];
  printReportHeadline(
      "bend_test", r,
      formatText("formula %s, %d spheres, %d bonds", summary["formula"].get<std::string>().c_str(),
                 r.spheres, r.bonds_total));
  if (r.broken.empty()) {
    printReportLine(
        formatText("no bond broke within the blade's travel: no peak (largest force %.3f N); beam "
                   "estimate %.3f N (span %.1f mm), paper %.2f N",
                   r.peak_force, ref["beam_estimate_peak_nominal_span_N"].get<double>(),
                   1e3 * spec.support.span, ref["paper_simulated_peak_N"].get<double>()));
  } else {
    printReportLine(formatText(
        "peak %.3f N at %.3f mm; beam estimate %.3f N (span %.1f mm), paper %.2f N", r.peak_force,
        1e3 * r.displacement_at_peak, ref["beam_estimate_peak_nominal_span_N"].get<double>(),
        1e3 * spec.support.span, ref["paper_simulated_peak_N"].get<double>()));
  }
  printReportLine(formatText(
      "elastic slope %.1f N/m; Euler-Bernoulli %.1f N/m (span %.1f mm), %.1f N/m "
      "(effective span %.2f mm)",
      r.elastic_slope, ref["euler_bernoulli_slope_nominal_span_N_per_m"].get<double>(),
      1e3 * spec.support.span, ref["euler_bernoulli_slope_effective_span_N_per_m"].get<double>(),
      1e3 * r.effective_span));
  printReportLine(
      formatText("%d bonds broken, %d fragments; dt %.3g s, wall %.1f s, %.3g sphere-steps/s",
                 static_cast<int>(r.broken.size()), r.fragments, r.bond_time_step, r.wall_seconds,
                 summary["sphere_steps_per_s"].get<double>()));
  printReportLine(solverReport(spec.solver.contact_model, r.threads, spec.stepLimits()));
}

}  // namespace

void reportBendTest(const RunContext& context, const BendTestSpec& spec, const BendTestResult& r) {
  const nlohmann::json summary = bendTestSummaryJson(spec, r);
  writeRunOutputs(
      context,
      {{kBendForceFile, forceCsv(r.samples)}, {kBendBrokenBondsFile, brokenBondsCsv(r.broken)}},
      summary);
  printBendTestReport(spec, r, summary);
}

}  // namespace rm
