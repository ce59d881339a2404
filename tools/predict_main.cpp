// predict: the prediction pipeline (paper Fig. 3): stage data -> residence time and product PSD.
//   predict --from-paper --out DIR
//   predict --conditions C.csv --passing P.csv --shearable S.csv [--sieve SIEVE.csv] --out DIR
// Stage options given with --from-paper replace the paper's file for that stage.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/csv_table.hpp"
#include "pipeline/pipeline.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"

#ifndef RIBBONMILL_DATA_DIR
#define RIBBONMILL_DATA_DIR "data"
#endif

int main(int argc, char** argv) {
  CLI::App app(
      "Prediction pipeline (paper Fig. 3, Eqs 5-7): residence time and product size "
      "distribution from impact, mill-condition, shear-event and sieve stage data. Formats: "
      "data/README.md.",
      "predict");
  rm::PredictInputs given;
  bool fromPaper = false, quiet = false;
  std::string dataDir = RIBBONMILL_DATA_DIR, out;
  app.add_flag("--from-paper", fromPaper,
               "use the paper's published stage data (data/paper: Tables 8, 9, shearable "
               "fractions, drop-test plan)");
  app.add_option("--data-dir", dataDir, "folder holding paper/ (default: the source tree's data)");
  app.add_option("--impact", given.impact, "impact split and speeds: zone,fraction,speed_m_s");
  app.add_option("--impact-summary", given.impact_summary,
                 "or the impact stage from a clumped_mill summary.json");
  app.add_option("--conditions", given.conditions, "mill conditions per case (Table 8 style)");
  app.add_option("--passing", given.passing,
                 "cumulative passing of 3.35 mm after each shearing event (Table 9 style)");
  app.add_option("--shear-events", given.shear_events,
                 "or the shear cell's fragments after each event (condition,event,mass_kg,"
                 "sieve_size_m), sieved here at 3.35 mm between events");
  app.add_option("--shearable", given.shearable, "shearable mass percentage per formula");
  app.add_option("--impact-fragments", given.impact_fragments,
                 "or impact fragments (formula,zone,mass_kg,sieve_size_m,longest_m)");
  app.add_option("--product-fragments", given.product_fragments,
                 "product fragments per condition (condition,mass_kg,sieve_size_m)");
  app.add_option("--sieve", given.sieve,
                 "or sieve analyses per condition (condition,mesh_m,mass_kg)");
  app.add_option("--fines-model", given.fines_model,
                 "YAML attrition law for sub-sphere fines, applied to product fragments "
                 "(no calibrated law ships with ribbonmill)");
  app.add_option("--annulus-width", given.annulus_width,
                 "m, shear-cell annulus width: longer fragments are set aside (default 0.02)");
  bool force = false;
  app.add_option("--out", out, "output folder (new or empty, unless --force)")->required();
  app.add_flag("--force", force,
               "reuse a non-empty output folder: first delete what predict writes there");
  app.add_flag("--quiet", quiet, "no summary on stdout");
  if (const int rc = rm::exit_code::parseCommandLine(app, argc, argv); rc >= 0) return rc;

  rm::PredictInputs in = given;
  if (fromPaper) {
    in = rm::paperInputs(std::filesystem::path(dataDir) / "paper");
    auto keep = [](std::string& dst, const std::string& src) {
      if (!src.empty()) dst = src;
    };
    keep(in.impact, given.impact);
    if (!given.impact_summary.empty()) {
      in.impact.clear();
      in.impact_summary = given.impact_summary;
    }
    keep(in.conditions, given.conditions);
    if (!given.shear_events.empty()) {  // replaces Table 9, as fragments replace 55 %/39 %
      in.passing.clear();
      in.shear_events = given.shear_events;
    }
    keep(in.passing, given.passing);
    if (!given.impact_fragments.empty()) {
      in.shearable.clear();
      in.impact_fragments = given.impact_fragments;
    }
    keep(in.shearable, given.shearable);
    keep(in.product_fragments, given.product_fragments);
    keep(in.sieve, given.sieve);
    keep(in.fines_model, given.fines_model);
    in.annulus_width = given.annulus_width;
  }

  rm::Prediction p;
  try {
    p = rm::predict(in);  // reads and checks everything before anything is written
    // The plots are drawn into the folder by render/plot_predict.py.
    rm::claimOutputDir(
        out, {"residence_time.csv", "psd.csv", "summary.json", "residence_time.png", "psd.png"},
        force);
  } catch (const rm::DataError& e) {
    std::cerr << "predict: error: " << e.what() << "\n";
    return rm::exit_code::kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "predict: error: " << e.what() << "\n";
    return rm::exit_code::kBadInput;
  }
  try {
    rm::writePrediction(p, out);
  } catch (const std::exception& e) {
    std::cerr << "predict: error: " << e.what() << "\n";
    return rm::exit_code::kFailure;
  }
  if (quiet) return rm::exit_code::kOk;
  std::printf("predict: %s\n", fromPaper ? "paper's stage data (data/paper)" : "given stage data");
  if (p.impact) {
    std::printf("  impact: top %.1f %% at %.2f m/s, bottom %.1f %% at %.2f m/s (%s)\n",
                100 * p.impact->top_fraction, p.impact->top_speed,
                100 * (1 - p.impact->top_fraction), p.impact->bottom_speed,
                p.impact->source.c_str());
  }
  for (const auto& [f, s] : p.shearable) {
    std::printf("  formula %s: %.1f %% of the impact product shearable (%s)\n", f.c_str(),
                100 * s.fraction, s.source.c_str());
  }
  for (const auto& r : p.residence) {
    const auto& c = r.curve;
    std::printf("  %-14s t_interval %.3f s, t_shear %.3f s (%s): ", c.condition.c_str(),
                c.t_interval, r.t_shear, r.shear_conditions.c_str());
    if (c.events_to_all_passed) {
      std::printf(
          "all sheared mass out after %d events, t_res %.2f s (%.0f %% of impact product)\n",
          c.events_to_all_passed, c.events_to_all_passed * c.t_cycle, 100 * c.shearable_fraction);
    } else {
      std::printf("%.0f %% exited after %zu events\n", 100 * c.points.back().fraction_exited,
                  c.points.size());
    }
  }
  for (const auto& d : p.psd) {
    std::printf("  PSD %-14s above 1 mm %.1f %%, below 250 um %.1f %% (%s)\n", d.condition.c_str(),
                100 * rm::fractionRetainedAbove(d.analysis, 1e-3),
                100 * rm::fractionPassing(d.analysis, 250e-6), d.source.c_str());
  }
  for (const auto& n : p.notes) std::printf("  note: %s\n", n.c_str());
  std::printf("  outputs in %s (plot: /usr/bin/python3 render/plot_predict.py %s)\n", out.c_str(),
              out.c_str());
  return 0;
}
