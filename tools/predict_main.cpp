// predict: the prediction pipeline (paper Fig. 3): stage data -> residence time and product PSD.
//   predict --from-paper --out DIR
//   predict --conditions C.csv --passing P.csv --shearable S.csv [--sieve SIEVE.csv] --out DIR
//   predict --simulate [--formula A] [--speed-rpm 50] [--ribbon-length 0.05] --out DIR
// Stage options given with --from-paper replace the paper's file for that stage. --simulate
// makes every stage's file with the scenes (chain/simulated_chain.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "chain/simulated_chain.hpp"
#include "core/csv_table.hpp"
#include "pipeline/pipeline.hpp"
#include "run/exit_codes.hpp"
#include "run/run_io.hpp"

#ifndef RIBBONMILL_DATA_DIR
#define RIBBONMILL_DATA_DIR "data"
#endif

namespace {

std::string eventCount(int n) {
  return std::to_string(n) + (n == 1 ? " event" : " events");
}

// The pipeline's results on stdout, stage by stage.
void printPrediction(const rm::Prediction& p, const std::string& out) {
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
    // t_shear in significant figures: a simulated event can be well under a millisecond,
    // which three decimals printed as 0.000 s.
    std::printf("  %-14s t_interval %.3f s, t_shear %.3g s (%s): ", c.condition.c_str(),
                c.t_interval, r.t_shear, r.shear_conditions.c_str());
    if (c.events_to_all_passed) {
      std::printf("all sheared mass out after %s, t_res %.2f s (%.0f %% of impact product)\n",
                  eventCount(c.events_to_all_passed).c_str(), c.events_to_all_passed * c.t_cycle,
                  100 * c.shearable_fraction);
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
  for (const auto& d : p.psd) {
    if (d.fines_events == 0) continue;
    std::printf("  fines %-12s W per event %.4g (%s", d.condition.c_str(), d.fines_W,
                rm::finesRuleName(d.fines_rule));
    if (d.fines_rule == rm::FinesRule::EventHistories) {
      const rm::AttritionSpread& w = d.fines_history.W;
      std::printf(": mean of %d events, sd %.3g, 5-95 %% %.3g-%.3g; one-mean rule %.4g", w.events,
                  w.sd, w.p05, w.p95, d.fines_W_one_mean);
    }
    if (d.fines_events_per_fragment) {
      std::printf("), each fragment its own events: %.2f on average by mass, at most %d\n",
                  d.fines_events_mean, d.fines_events);
    } else {
      std::printf("), every fragment %d events (an upper bound)\n", d.fines_events);
    }
  }
  for (const auto& n : p.notes) std::printf("  note: %s\n", n.c_str());
  std::printf("  outputs in %s (plot: /usr/bin/python3 render/plot_predict.py %s)\n", out.c_str(),
              out.c_str());
}

// One line per stage of the simulated chain: where its numbers came from and what they are.
// A summary's number (NaN when missing or null: a bonded mill with no shearing event writes
// null for its statistics) and count (0 when missing or not a number).
double numberIn(const nlohmann::json& j, const char* key) {
  const auto it = j.is_object() ? j.find(key) : j.end();
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}
int countIn(const nlohmann::json& j, const char* key) {
  const double v = numberIn(j, key);
  return std::isfinite(v) ? static_cast<int>(v) : 0;
}

void printChainStage(const rm::ChainStage& st, const rm::StageOutcome& o) {
  const nlohmann::json& s = o.summary;
  std::string result;
  char buf[400] = "";
  if (rm::isWholeResult(o.status)) {
    if (st.scene == "clumped_mill") {
      std::snprintf(buf, sizeof buf, "%d ribbons hit: top %.0f %% at %.2f m/s, bottom at %.2f m/s",
                    countIn(s, "n_hit"), 100 * numberIn(s, "top_fraction"),
                    numberIn(s, "mean_top_speed_m_s"), numberIn(s, "mean_bottom_speed_m_s"));
    } else if (st.scene == "drop_test") {
      const nlohmann::json t = s.contains("stats") ? s["stats"] : nlohmann::json::object();
      std::snprintf(buf, sizeof buf,
                    "%d ribbons at %.2f m/s: %.1f fragments per ribbon, %.0f %% of the mass "
                    "shearable (<= 20 mm)",
                    countIn(s, "ribbons_done"), numberIn(t, "speed_m_s"),
                    numberIn(t, "fragments_per_ribbon_mean"),
                    100 * numberIn(t, "shearable_mass_fraction"));
    } else if (st.scene == "bonded_mill") {
      std::snprintf(buf, sizeof buf,
                    "%d events: max stress %.1f kPa, average %.1f kPa, t_shear %.4f s, strain "
                    "%.2f (theta %.1f deg); %d of %d bonds broken",
                    countIn(s, "events"), numberIn(s, "max_stress_kPa"),
                    numberIn(s, "average_stress_kPa"), numberIn(s, "t_shear_s"),
                    numberIn(s, "strain"), numberIn(s, "theta_deg"), countIn(s, "bonds_broken"),
                    countIn(s, "bonds"));
    } else if (st.scene == "shear_cell") {
      const auto all = s.find("events_to_pass_all");
      std::snprintf(buf, sizeof buf,
                    "%d pieces at %.1f kPa, %.1f deg per event: event 1 passes %.0f %%, %s",
                    countIn(s, "pieces"), 1e-3 * numberIn(s, "target_normal_stress_Pa"),
                    numberIn(s, "rotation_per_event_deg"), numberIn(s, "first_event_passing_pct"),
                    all != s.end() && all->is_number()
                        ? ("all passed after " + eventCount(all->get<int>())).c_str()
                        : "not all passed");
    }
    result = buf;
  } else {
    result = o.message;
  }
  const std::string source = o.status == rm::RunState::Simulated ? "SIMULATED now"
                             : o.status == rm::RunState::Reused  ? "SIMULATED (reused)"
                                                                 : rm::runStateName(o.status);
  std::printf("  %-12s %-18s %6.0f s  %s\n", st.name.c_str(), source.c_str(), o.wall_s,
              result.c_str());
}

// One row of chainVersusPaper: quantity, simulated, paper (with its source).
void printComparisonRow(const nlohmann::json& row) {
  const std::string unit = row["unit"];
  auto show = [&unit](const nlohmann::json& v) -> std::string {
    char buf[64];
    if (v.is_null()) return "-";
    if (v.is_string()) return v.get<std::string>();
    const double x = v.get<double>();
    if (unit == "Pa") {
      std::snprintf(buf, sizeof buf, "%.1f kPa", 1e-3 * x);
    } else if (unit == "s") {
      std::snprintf(buf, sizeof buf, "%.3g s", x);
    } else if (v.is_number_integer()) {
      std::snprintf(buf, sizeof buf, "%lld", v.get<long long>());
    } else if (unit == "fraction") {
      std::snprintf(buf, sizeof buf, "%.1f %%", 100 * x);
    } else {
      std::snprintf(buf, sizeof buf, "%.3g", x);
    }
    return buf;
  };
  std::printf("    %-52s %-15s %s [%s]\n", row["quantity"].get<std::string>().c_str(),
              show(row["simulated"]).c_str(), show(row["paper"]).c_str(),
              row["paper_source"].get<std::string>().c_str());
}

// predict --simulate: every stage from the scenes, then the pipeline.
int runSimulate(const rm::ChainSpec& spec, const std::string& out, const std::string& dataDir,
                bool force, bool rerun, int jobs, bool quiet) {
  namespace fs = std::filesystem;
  const std::vector<std::string> outputs = {
      "residence_time.csv", "psd.csv", "summary.json", "residence_time.png", "psd.png",
      "chain_stages.csv",   "stages"};
  // Everything is checked before anything is written or any stage runs: the paths, the
  // options, the fines model and every stage's configuration as its scene resolves it.
  std::optional<rm::Prediction> paper;
  try {
    rm::requireUtf8Path("--out", out);
    rm::requireUtf8Path("--data-dir", dataDir);
    rm::requireUtf8Path("--fines-model", spec.fines_model);
    rm::checkChain(spec, out);
    // The paper's prediction of the same condition, from its published stage data.
    const fs::path paperDir = fs::path(dataDir) / "paper";
    if (!fs::is_directory(paperDir)) {
      throw std::invalid_argument("--data-dir " + dataDir + ": no paper/ folder in it (the " +
                                  "paper's stage data the chain is compared with)");
    }
    paper = rm::predict(rm::paperInputs(paperDir));
    // A folder holding an earlier chain is reused stage by stage; any other non-empty folder
    // follows the usual rule (refused, or cleared with --force).
    const bool earlierChain = fs::exists(fs::path(out) / "chain_stages.csv");
    if (force || !earlierChain) rm::claimOutputDir(out, outputs, force);
  } catch (const rm::DataError& e) {
    std::cerr << "predict: error: " << e.what() << "\n";
    return rm::exit_code::kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "predict: error: " << e.what() << "\n";
    return rm::exit_code::kBadInput;
  }
  rm::installInterruptHandler(false);
  rm::StageRunOptions options;
  options.jobs = jobs;
  options.rerun = rerun;
  options.progress = !quiet;  // the stage lines and progress on stderr, as the scenes' --quiet
  rm::ChainResult r;
  try {
    r = rm::runSimulatedChain(spec, out, options);
  } catch (const rm::DataError& e) {
    std::cerr << "predict: error: the simulated stages do not make a prediction: " << e.what()
              << "\n";
    return rm::exit_code::kFailure;
  } catch (const std::exception& e) {
    std::cerr << "predict: error: " << e.what() << "\n";
    return rm::exit_code::kFailure;
  }
  nlohmann::json comparison = nlohmann::json::array();
  if (r.complete) {
    nlohmann::json j = rm::predictionSummaryJson(r.prediction);
    nlohmann::json stages = nlohmann::json::array();
    for (std::size_t i = 0; i < r.stages.size(); ++i) {
      const auto& o = r.outcomes[i];
      stages.push_back({{"stage", r.stages[i].name},
                        {"scene", r.stages[i].scene},
                        {"status", rm::runStateName(o.status)},
                        {"wall_s", o.wall_s},
                        {"what", r.stages[i].what},
                        {"folder", o.dir.string()},
                        {"run_id", o.summary.value("run_id", "")},
                        {"cpu_s", o.summary.value("cpu_s", 0.0)}});
    }
    comparison = rm::chainVersusPaper(r.prediction, *paper, spec.conditionName(), spec.formula);
    j["versus_paper"] = comparison;
    j["simulated"] = {{"condition", spec.conditionName()},
                      {"formula", spec.formula},
                      {"stages", stages},
                      {"wall_s", r.wall_s}};
    try {
      rm::writeFileAtomic(fs::path(out) / "summary.json", j.dump(2) + "\n");
    } catch (const std::exception& e) {
      std::cerr << "predict: error: " << e.what() << "\n";
      return rm::exit_code::kFailure;
    }
  }
  if (!quiet || !r.complete) {
    std::printf(
        "predict --simulate: %s, every stage from the scenes (stage folders in %s/stages)\n",
        spec.conditionName().c_str(), out.c_str());
    for (std::size_t i = 0; i < r.stages.size(); ++i) printChainStage(r.stages[i], r.outcomes[i]);
  }
  if (!r.complete) {
    std::fprintf(stderr, "predict: %s: the chain did not finish; no prediction written (%s)\n",
                 rm::interruptRequested() ? "interrupted" : "a stage failed",
                 (fs::path(out) / "chain_stages.csv").c_str());
    return rm::interruptRequested() ? rm::exit_code::kInterrupted : rm::exit_code::kIncomplete;
  }
  if (!quiet) {
    printPrediction(r.prediction, out);
    if (!comparison.empty()) {
      std::printf("  against the paper (%s)%*s simulated       paper\n",
                  spec.conditionName().c_str(),
                  std::max(0, 36 - static_cast<int>(spec.conditionName().size())), "");
      for (const auto& row : comparison) printComparisonRow(row);
    }
    std::printf("  whole chain: %s of wall time\n", rm::formatDuration(r.wall_s).c_str());
  }
  return rm::exit_code::kOk;
}

}  // namespace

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
  app.add_option("--event-histories", given.event_histories,
                 "the mill's shearing events, each as its stress and strain history "
                 "(condition,bar,event,time_s,stress_Pa,strain; a bonded mill's "
                 "event_histories.csv): --fines-model's W per event is their mean W");
  app.add_option("--annulus-width", given.annulus_width,
                 "m, shear-cell annulus width: longer fragments are set aside (default 0.02)");
  // --simulate: the chain of scenes (chain/simulated_chain.hpp); its reduced defaults are
  // ChainSpec's.
  rm::ChainSpec chain;
  bool simulate = false, rerun = false;
  int jobs = 2;
  auto* sim = app.add_flag("--simulate", simulate,
                           "make every stage with the scenes: clumped mill, drop tests, bonded "
                           "mill, shear cell, then this pipeline (reuses finished stages in OUT)");
  auto simOpt = [&](CLI::Option* o) { o->needs(sim)->capture_default_str(); };
  simOpt(app.add_option("--formula", chain.formula, "--simulate: ribbon formula, A or B"));
  simOpt(app.add_option("--speed-rpm", chain.speed_rpm, "--simulate: mill speed, rpm"));
  simOpt(app.add_option("--ribbon-length", chain.ribbon_length, "--simulate: ribbon length, m"));
  simOpt(app.add_option("--seed", chain.seed, "--simulate: seed of every stage")
             ->check([](const std::string& v) {
               return !v.empty() && v.find_first_not_of("0123456789") == std::string::npos
                          ? std::string()
                          : "'" + v + "' is not a whole number in [0, 2^64)";
             }));
  simOpt(app.add_option("--clumped-ribbons", chain.clumped_ribbons,
                        "--simulate: ribbons into the clumped mill"));
  simOpt(app.add_option("--drop-ribbons", chain.drop_ribbons,
                        "--simulate: ribbons dropped per impact zone"));
  simOpt(app.add_option("--mill-ribbons", chain.mill_ribbons,
                        "--simulate: bonded ribbons in the bonded mill (paper 8)"));
  simOpt(app.add_option("--mill-duration", chain.mill_duration,
                        "--simulate: bonded mill time after the last release, s"));
  simOpt(app.add_option("--cell-pieces", chain.cell_pieces,
                        "--simulate: impact fragments laid in the shear cell"));
  simOpt(app.add_option("--cell-max-events", chain.cell_max_events,
                        "--simulate: shearing events at most"));
  simOpt(app.add_option("--stage-set", chain.stage_sets,
                        "--simulate: STAGE:key=value, an extra key of one stage (clumped_mill, "
                        "drop_top, drop_bottom, bonded_mill, shear_cell); repeatable"));
  simOpt(app.add_flag("--rerun", rerun, "--simulate: run every stage again, reuse none"));
  simOpt(app.add_option("--jobs", jobs, "--simulate: stages at a time")->check(CLI::Range(1, 64)));
  for (const char* o :
       {"--from-paper", "--impact", "--impact-summary", "--conditions", "--passing",
        "--shear-events", "--shearable", "--impact-fragments", "--product-fragments", "--sieve",
        "--event-histories",
        "--annulus-width"}) {  // the chain's cell is the Ajax cell, its annulus 20 mm
    sim->excludes(app.get_option(o));
  }
  bool force = false;
  app.add_option("--out", out, "output folder (new or empty, unless --force)")->required();
  app.add_flag("--force", force,
               "reuse a non-empty output folder: first delete what predict writes there");
  app.add_flag(
      "--quiet", quiet,
      "no summary on stdout (with --simulate: no stage or progress lines on stderr either)");
  if (const int rc = rm::exit_code::parseCommandLine(app, argc, argv); rc >= 0) return rc;
  if (simulate) {
    chain.fines_model = given.fines_model;
    return runSimulate(chain, out, dataDir, force, rerun, jobs, quiet);
  }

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
    keep(in.event_histories, given.event_histories);
    in.annulus_width = given.annulus_width;
  }

  rm::Prediction p;
  try {
    // Paths are recorded in summary.json, which is UTF-8: checked before anything is read.
    for (const auto& [option, path] : std::vector<std::pair<const char*, std::string>>{
             {"--out", out},
             {"--data-dir", dataDir},
             {"--impact", in.impact},
             {"--impact-summary", in.impact_summary},
             {"--conditions", in.conditions},
             {"--passing", in.passing},
             {"--shear-events", in.shear_events},
             {"--shearable", in.shearable},
             {"--impact-fragments", in.impact_fragments},
             {"--product-fragments", in.product_fragments},
             {"--sieve", in.sieve},
             {"--fines-model", in.fines_model},
             {"--event-histories", in.event_histories}}) {
      rm::requireUtf8Path(option, path);
    }
    p = rm::predict(in);  // reads and checks everything before anything is written
    try {
      (void)rm::predictionSummaryJson(p).dump();
    } catch (const nlohmann::json::exception& e) {
      throw rm::DataError(std::string("the stage data hold a name that is not UTF-8 text, ") +
                          "which summary.json cannot record: " + e.what());
    }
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
  printPrediction(p, out);
  return 0;
}
