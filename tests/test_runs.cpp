// Run plumbing and statistics that must not mislead: the Wilson interval, summaries of empty
// zones, the output-folder rule, and campaign plans (unique names, no duplicates, identical
// runs run and pooled once, collecting only runs that finished).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "clumped_mill/clumped_mill_report.hpp"
#include "core/stats.hpp"
#include "run/campaign.hpp"
#include "run/run_io.hpp"
#include "scratch_dir.hpp"

namespace rm {
namespace {

namespace fs = std::filesystem;
using rm::testing::scratchDir;

std::string invalidArgumentOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(Progress, TimeLeftIsShownAsAnEstimateNotABound) {
  // The rate of a growing scene falls as it runs, so the time left at the rate so far is no
  // upper bound (40 min became 1 h 08 in 12 s of a bonded mill): it reads "left ~ T".
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  Progress bar("probe", 2.0, true, 0.0);
  bar.update(0.5);
  std::cerr.rdbuf(old);
  EXPECT_HAS(captured.str(), "left ~ ");
  EXPECT_EQ(captured.str().find("<="), std::string::npos) << captured.str();
}

TEST(Stats, WilsonIntervalIsHonestAtTheEdges) {
  // Agresti & Coull (1998), Table 1 style values: 0 of 10 gives [0, 0.2775] at 95 %.
  const Interval zero = wilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(zero.low, 0.0);
  EXPECT_NEAR(zero.high, 0.2775, 1e-4);
  const Interval all = wilsonInterval(10, 10);
  EXPECT_NEAR(all.low, 1.0 - 0.2775, 1e-4);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  const Interval one = wilsonInterval(1, 1);  // one hit: far from "100 +- 0 %"
  EXPECT_LT(one.low, 0.25);
  const Interval none = wilsonInterval(0, 0);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_DOUBLE_EQ(none.high, 1.0);
  // Large n: close to p +- 1.96 SE.
  const Interval mid = wilsonInterval(300, 1000);
  const double se = std::sqrt(0.3 * 0.7 / 1000);
  EXPECT_NEAR(mid.low, 0.3 - 1.96 * se, 2e-3);
  EXPECT_NEAR(mid.high, 0.3 + 1.96 * se, 2e-3);
}

TEST(Stats, StudentTQuantileMatchesTheTables) {
  // Standard table values of t_{0.975, df} (e.g. Abramowitz & Stegun Table 26.10).
  EXPECT_NEAR(studentT975(1), 12.706, 1e-3);
  EXPECT_NEAR(studentT975(4), 2.776, 1e-3);
  EXPECT_NEAR(studentT975(9), 2.262, 1e-3);
  EXPECT_NEAR(studentT975(30), 2.042, 1e-3);
  // Beyond the table, the expansion: 40, 60, 120 and the normal limit.
  EXPECT_NEAR(studentT975(40), 2.021, 1e-3);
  EXPECT_NEAR(studentT975(60), 2.000, 1e-3);
  EXPECT_NEAR(studentT975(120), 1.980, 1e-3);
  EXPECT_NEAR(studentT975(100000), 1.960, 1e-3);
  EXPECT_THROW(studentT975(0), std::invalid_argument);
}

TEST(Stats, MeanIntervalIsTheStudentInterval) {
  // 1, 2, 3, 4, 5: mean 3, sd sqrt(2.5), half width 2.776 sqrt(2.5) / sqrt(5) = 1.963.
  const MeanInterval m = meanInterval95({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.sd, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(m.half_width, 1.963, 1e-3);
  EXPECT_TRUE(std::isnan(meanInterval95({7}).half_width));  // one run: no interval
  EXPECT_EQ(meanInterval95({}).n, 0);
}

TEST(ClumpedMillSummary, EmptyZonesAreNullAndMissesAreAStatus) {
  ClumpedMillSpec spec;
  ClumpedMillResult r;
  r.status = RunStatus::Finished;
  FirstImpact top;
  top.hit = true;
  top.zone = Zone::Top;
  top.speed = 2.5;
  FirstImpact miss;
  r.impacts = {top, miss};
  r.summary = summarize(r.impacts);
  const nlohmann::json j = clumpedMillSummaryJson(spec, r);
  EXPECT_EQ(j["status"], "finished_with_misses");
  EXPECT_HAS(j["status_message"].get<std::string>(), "1 of 2 ribbons had no contact");
  EXPECT_TRUE(j["mean_bottom_speed_m_s"].is_null());
  EXPECT_TRUE(j["sd_bottom_speed_m_s"].is_null());
  EXPECT_TRUE(j["sd_top_speed_m_s"].is_null());  // one hit has no sd
  EXPECT_DOUBLE_EQ(j["mean_top_speed_m_s"].get<double>(), 2.5);
  EXPECT_LT(j["top_fraction_ci95"][0].get<double>(), 0.25);
  r.impacts = {miss};
  r.summary = summarize(r.impacts);
  const nlohmann::json none = clumpedMillSummaryJson(spec, r);
  EXPECT_TRUE(none["top_fraction"].is_null());
  EXPECT_TRUE(none["mean_top_speed_m_s"].is_null());
}

TEST(OutputDir, NonEmptyIsRefusedAndForceClearsOnlyWhatTheSceneWrites) {
  const fs::path dir = scratchDir() / "claim";
  claimOutputDir(dir, {"summary.json", "frames"}, false);  // new: created
  ASSERT_TRUE(fs::is_directory(dir));
  claimOutputDir(dir, {"summary.json", "frames"}, false);  // empty: fine
  std::ofstream(dir / "summary.json") << "{}";
  fs::create_directories(dir / "frames" / "end");
  std::ofstream(dir / "frames" / "end" / "000000.png") << "x";
  std::ofstream(dir / "summary.json.tmp.123") << "x";
  std::ofstream(dir / "notes.txt") << "mine";
  EXPECT_HAS(invalidArgumentOf([&] {
               claimOutputDir(dir, {"summary.json", "frames"}, false);
             }),
             "is not empty (frames, notes.txt, summary.json, summary.json.tmp.123): give a new "
             "folder, or --force");
  claimOutputDir(dir, {"summary.json", "frames"}, true);
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp.123"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  std::ofstream(scratchDir() / "a_file") << "x";
  EXPECT_HAS(invalidArgumentOf([&] { claimOutputDir(scratchDir() / "a_file", {}, true); }),
             "is a file, not a folder");
}

TEST(Campaign, RepeatedSeedsValuesAndConfigsAreRefused) {
  EXPECT_HAS(invalidArgumentOf([] { parseSeeds("1,1"); }), "seed 1 is given twice");
  EXPECT_HAS(invalidArgumentOf([] { parseSeeds("1-3,2"); }), "seed 2 is given twice");
  EXPECT_HAS(invalidArgumentOf([] { parseVary("feeder.position=centre,centre"); }),
             "value 'centre' is given twice");
  CampaignPlan plan;
  plan.out = "/tmp/c";
  plan.vary = {parseVary("a=1,2"), parseVary("a=3")};
  EXPECT_HAS(invalidArgumentOf([&] { expandCampaign(plan); }), "key 'a' is varied twice");
  plan.vary.clear();
  const fs::path d = scratchDir() / "cfgs";
  fs::create_directories(d / "x");
  fs::create_directories(d / "y");
  std::ofstream(d / "x" / "case.yaml") << "{}";
  std::ofstream(d / "y" / "case.yaml") << "{}";
  plan.configs = {(d / "x" / "case.yaml").string(), (d / "x" / ".." / "x" / "case.yaml").string()};
  EXPECT_HAS(invalidArgumentOf([&] { expandCampaign(plan); }), "is given twice");
}

TEST(Campaign, ConfigsWithTheSameFileNameGetDistinctRunFolders) {
  const fs::path d = scratchDir() / "same_stem";
  fs::create_directories(d / "x");
  fs::create_directories(d / "y");
  std::ofstream(d / "x" / "case.yaml") << "{}";
  std::ofstream(d / "y" / "case.yaml") << "{}";
  CampaignPlan plan;
  plan.out = "/tmp/c";
  plan.configs = {(d / "x" / "case.yaml").string(), (d / "y" / "case.yaml").string()};
  plan.seeds = {1, 2};
  plan.vary = {parseVary("k=a b,a_b")};  // two values that slug alike
  const auto runs = expandCampaign(plan);
  ASSERT_EQ(runs.size(), 8u);
  std::set<std::string> names;
  for (const auto& r : runs) names.insert(r.out.string());
  EXPECT_EQ(names.size(), runs.size());
  EXPECT_EQ(runs[0].case_name, "x_case");
  EXPECT_EQ(runs[4].case_name, "y_case");
}

TEST(Campaign, FormulaDoesNotMakeADistinctRunBeforeTheFirstContact) {
  const std::string a =
      "ribbon:\n  formula: \"A\"\n  density: 4000\nrun:\n  mode: \"kinematic\"\n"
      "  seed: 1\nlimits:\n  max_spheres: 10\n";
  std::string b = a;
  b.replace(b.find("\"A\""), 3, "\"B\"");
  b.replace(b.find("4000"), 4, "7000");
  b.replace(b.find("max_spheres: 10"), 15, "max_spheres: 99");
  EXPECT_EQ(campaignIdentity("clumped_mill", a), campaignIdentity("clumped_mill", b));
  std::string otherSeed = a;
  otherSeed.replace(otherSeed.find("seed: 1"), 7, "seed: 2");
  EXPECT_NE(campaignIdentity("clumped_mill", a), campaignIdentity("clumped_mill", otherSeed));
  std::string keptA = a, keptB = b;  // in kept mode density matters
  keptA.replace(keptA.find("kinematic"), 9, "kept");
  keptB.replace(keptB.find("kinematic"), 9, "kept");
  EXPECT_NE(campaignIdentity("clumped_mill", keptA), campaignIdentity("clumped_mill", keptB));
  EXPECT_NE(campaignIdentity("bend_test", a), campaignIdentity("bend_test", b));
}

nlohmann::json finishedSummary(int top, int bottom) {
  return {{"status", "finished"}, {"n_hit", top + bottom},     {"n_top", top},
          {"n_bottom", bottom},   {"mean_top_speed_m_s", 2.5}, {"mean_bottom_speed_m_s", 3.7}};
}

TEST(Campaign, TablePoolsSharedRunsOnceAndOnlyFinishedRuns) {
  // Cases A and B (same runs: B shares A's), case C independent; C's second seed is missing.
  std::vector<CampaignRun> runs(6);
  const char* cases[] = {"A", "A", "B", "B", "C", "C"};
  for (int i = 0; i < 6; ++i) {
    runs[i].case_name = cases[i];
    runs[i].name = std::string(cases[i]) + std::to_string(i);
    runs[i].seed = 1 + i % 2;
  }
  runs[2].same_as = 0;
  runs[3].same_as = 1;
  std::vector<CollectedRun> c(6);
  c[0] = {RunState::Finished, finishedSummary(10, 40)};
  c[1] = {RunState::Finished, finishedSummary(20, 30)};
  c[2] = c[0];
  c[3] = c[1];
  c[4] = {RunState::Finished, finishedSummary(25, 25)};
  c[5] = {RunState::Missing, nlohmann::json::object()};
  const auto t = clumpedMillCampaignTable(runs, c);
  EXPECT_HAS(t.csv, "\"\",B,2,2,100,0.3000");
  EXPECT_HAS(t.csv, "3.7000,A,,,\n");  // B's row names the case it repeats
  EXPECT_HAS(t.csv, "\"\",C,1,2,50,0.5000");
  // Average of the two independent cases A (0.30, n 100) and C (0.50, n 50).
  const double se = std::sqrt(0.3 * 0.7 / 100 + 0.5 * 0.5 / 50) / 2;
  char expect[64];
  std::snprintf(expect, sizeof expect, "average of 2 independent cases,,,,0.4000,%.4f", se);
  EXPECT_HAS(t.csv, expect);
  EXPECT_HAS(t.markdown, "B (same runs as A)");
  EXPECT_HAS(t.markdown, "| 1 of 2 |");
  EXPECT_HAS(t.markdown, "have runs that did not finish");
}

TEST(Campaign, CollectTellsFinishedFromMissingStaleAndUnfinished) {
  const fs::path root = scratchDir() / "collect";
  auto run = [&](const std::string& name) {
    CampaignRun r;
    r.name = name;
    r.out = root / name;
    r.config_hash = textHash("resolved\n");
    return r;
  };
  auto write = [](const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  };
  const CampaignRun missing = run("missing");
  EXPECT_EQ(collectRun(missing).status, RunState::Missing);
  const CampaignRun started = run("started");
  write(started.out / "config.yaml", "# run_id: r1\nresolved\n");
  EXPECT_EQ(collectRun(started).status, RunState::NotFinished);
  const CampaignRun done = run("done");
  write(done.out / "config.yaml", "# run_id: r1\nresolved\n");
  write(done.out / "summary.json", R"({"status": "finished", "run_id": "r1", "n_hit": 1})");
  const CollectedRun ok = collectRun(done);
  EXPECT_EQ(ok.status, RunState::Finished);
  EXPECT_EQ(ok.summary["n_hit"], 1);
  const CampaignRun mixed = run("mixed");  // a killed rerun: old summary, new config
  write(mixed.out / "config.yaml", "# run_id: r2\nresolved\n");
  write(mixed.out / "summary.json", R"({"status": "finished", "run_id": "r1"})");
  EXPECT_EQ(collectRun(mixed).status, RunState::Stale);
  const CampaignRun other = run("other");  // a run of another configuration
  write(other.out / "config.yaml", "# run_id: r1\nsomething else\n");
  write(other.out / "summary.json", R"({"status": "finished", "run_id": "r1"})");
  EXPECT_EQ(collectRun(other).status, RunState::Stale);
  const CampaignRun cut = run("cut");
  write(cut.out / "config.yaml", "# run_id: r1\nresolved\n");
  write(cut.out / "summary.json", R"({"status": "interrupted", "run_id": "r1"})");
  const CollectedRun interrupted = collectRun(cut);
  EXPECT_EQ(interrupted.status, RunState::Interrupted);
  EXPECT_TRUE(interrupted.summary.empty());  // not pooled
}

TEST(Campaign, JobListQuotesAndSkipsSharedRuns) {
  std::vector<CampaignRun> runs(2);
  runs[0].name = "a";
  runs[0].out = "/tmp/it's here/a";
  runs[0].sets = {"feeder.position=spread"};
  runs[0].seed = 3;
  runs[1] = runs[0];
  runs[1].same_as = 0;
  const std::string jobs = jobsList("/opt/bin/clumped_mill", runs);
  EXPECT_EQ(jobs,
            "mkdir -p '/tmp/it'\\''s here/a' && '/opt/bin/clumped_mill' '--set' "
            "'feeder.position=spread' '--seed' '3' --out '/tmp/it'\\''s here/a' --force --quiet > "
            "'/tmp/it'\\''s here/a/log.txt' 2>&1\n");
  const std::string slurm = slurmArrayScript("/c/jobs.txt", 1, "/c");
  EXPECT_HAS(slurm, "#SBATCH --array=1-1\n");
  EXPECT_HAS(slurm, "sed -n \"${SLURM_ARRAY_TASK_ID}p\" '/c/jobs.txt'");
}

// --force deletes only the names this executable writes and its own temporaries
// (<output>.tmp.<pid>), and refuses a folder holding another executable's run.
TEST(OutputDir, ForceKeepsOthersTemporariesAndRefusesAnotherExecutablesRun) {
  const fs::path dir = scratchDir() / "claim_foreign";
  fs::create_directories(dir);
  for (const char* name :
       {"my.tmp.notes", "results.tmp.1", "summary.json.tmp.77", "frames.tmp.x"}) {
    std::ofstream(dir / name) << "x";
  }
  claimOutputDir(dir, {"summary.json", "frames"}, true);
  EXPECT_TRUE(fs::exists(dir / "my.tmp.notes"));
  EXPECT_TRUE(fs::exists(dir / "results.tmp.1"));
  EXPECT_TRUE(fs::exists(dir / "frames.tmp.x"));
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp.77"));

  const fs::path other = scratchDir() / "claim_other";
  fs::create_directories(other / "frames");
  std::ofstream(other / "config.yaml")
      << "# run_id: r1\n# bend_test resolved configuration\nx: 1\n";
  std::ofstream(other / "summary.json") << R"({"run_id": "r1"})";
  EXPECT_HAS(invalidArgumentOf([&] {
               claimOutputDir(other, {"config.yaml", "summary.json", "frames"}, true);
             }),
             "bend_test");
  EXPECT_TRUE(fs::exists(other / "config.yaml"));
  EXPECT_TRUE(fs::exists(other / "summary.json"));
  EXPECT_TRUE(fs::exists(other / "frames"));
  // A summary naming another executable, with no config beside it.
  const fs::path other2 = scratchDir() / "claim_other2";
  fs::create_directories(other2);
  std::ofstream(other2 / "summary.json") << R"({"executable": "predict"})";
  EXPECT_HAS(invalidArgumentOf([&] { claimOutputDir(other2, {"summary.json"}, true); }), "predict");
  EXPECT_TRUE(fs::exists(other2 / "summary.json"));
}

TEST(Campaign, SeedKeyIsForSeedsAndAKeyIsSetOrVariedNotBoth) {
  CampaignPlan plan;
  plan.out = "/tmp/c";
  plan.vary = {parseVary("run.seed=1,2")};
  EXPECT_HAS(invalidArgumentOf([&] { expandCampaign(plan); }), "--seeds");
  plan.vary.clear();
  plan.sets = {"run.seed=4"};
  EXPECT_HAS(invalidArgumentOf([&] { expandCampaign(plan); }), "--seeds");
  plan.sets = {"mill.speed_rpm=50"};
  plan.vary = {parseVary("mill.speed_rpm=50,65")};
  EXPECT_HAS(invalidArgumentOf([&] { expandCampaign(plan); }), "mill.speed_rpm");
  EXPECT_HAS(invalidArgumentOf([] { parseSeeds("-1"); }), "-1");
  EXPECT_HAS(invalidArgumentOf([] { parseSeeds("2--1"); }), "-1");
}

// Scenes without a table of their own get one row per (variant, case) with every numeric
// summary field, averaged over the finished, independent runs.
TEST(Campaign, SummaryTableHasEveryFieldPerCase) {
  std::vector<CampaignRun> runs(3);
  const char* cases[] = {"A", "A", "B"};
  for (int i = 0; i < 3; ++i) {
    runs[i].case_name = cases[i];
    runs[i].name = std::string(cases[i]) + std::to_string(i);
    runs[i].seed = 1 + i;
  }
  std::vector<CollectedRun> c(3);
  c[0] = {RunState::Finished,
          {{"status", "finished"}, {"events", 2}, {"stats", {{"max_kPa", 1.0}}}}};
  c[1] = {RunState::Finished,
          {{"status", "finished"}, {"events", 4}, {"stats", {{"max_kPa", 3.0}}}}};
  c[2] = {RunState::Missing, nlohmann::json::object()};
  const auto t = campaignSummaryTable(runs, c);
  EXPECT_HAS(t.csv,
             "variant,case,runs_finished,runs_planned,events,events.ci95,stats.max_kPa,"
             "stats.max_kPa.ci95\n");
  // Two runs, 2 and 4: mean 3, sd sqrt 2, 95 % half width 12.706 sqrt(2) / sqrt(2) = 12.71.
  EXPECT_HAS(t.csv, "\"\",A,2,2,3,12.71,2,12.71\n");
  EXPECT_HAS(t.csv, "\"\",B,0,1,,,,\n");
  EXPECT_HAS(t.markdown, "stats.max_kPa");
  EXPECT_HAS(t.markdown, "| 3 ± 12.71 |");
  EXPECT_HAS(t.markdown, "| A | B |");
}

}  // namespace
}  // namespace rm
