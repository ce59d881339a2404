// campaign: many runs of a scene (configs x --vary values x seeds) as separate processes, and
// one table that sets the results beside the paper.
//
//   campaign [--scene clumped_mill] --configs F.yaml... --seeds 1-4 [--vary key=v1,v2]...
//            [--set key=value]... [--jobs N] [--plan] [--force] --out DIR
//   campaign --collect DIR
//
// The plan (DIR/campaign.json, DIR/jobs.txt with one command per run, DIR/slurm_array.sh) is
// always written first; --plan stops there, so the runs can go to GNU parallel or Slurm, and
// --collect builds the tables from whatever run folders have finished.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "pipeline/stage_data.hpp"
#include "run/campaign.hpp"
#include "run/child_process.hpp"
#include "run/exit_codes.hpp"
#include "run/process_pool.hpp"
#include "run/run_io.hpp"

namespace {

namespace fs = std::filesystem;

// Writes the tables from whatever runs have finished; returns how many runs did not.
int writeTables(const fs::path& dir, const std::string& scene,
                const std::vector<rm::CampaignRun>& runs, bool quiet) {
  const auto collected = rm::collectCampaign(runs);
  rm::writeFileAtomic(dir / "campaign_runs.csv", rm::campaignRunsCsv(runs, collected));
  // The clumped mill's table sets the pooled impact split beside the paper; any other scene's
  // gives every summary field per case.
  const auto table = scene == "clumped_mill" ? rm::clumpedMillCampaignTable(runs, collected)
                                             : rm::campaignSummaryTable(runs, collected);
  rm::writeFileAtomic(dir / "campaign_table.csv", table.csv);
  rm::writeFileAtomic(dir / "campaign_table.md", table.markdown);
  if (!quiet) std::cout << table.markdown;
  int notFinished = 0;
  std::map<std::string, int> byStatus;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].same_as >= 0) continue;
    ++byStatus[rm::runStateName(collected[i].status)];
    if (collected[i].status != rm::RunState::Finished) {
      ++notFinished;
      std::cerr << "campaign: " << runs[i].name << ": " << rm::runStateName(collected[i].status)
                << "\n";
    }
  }
  int distinct = 0;
  for (const auto& r : runs) distinct += r.same_as < 0 ? 1 : 0;
  std::cout << "campaign: " << runs.size() << " runs, " << distinct << " distinct (";
  bool first = true;
  for (const auto& [status, n] : byStatus) {
    std::cout << (first ? "" : ", ") << n << " " << status;
    first = false;
  }
  std::cout << "), tables in " << dir.string() << "\n";
  return notFinished;
}

const std::vector<std::string> kCampaignOutputs = {"runs",
                                                   "campaign.json",
                                                   "jobs.txt",
                                                   "slurm_array.sh",
                                                   "campaign_runs.csv",
                                                   "campaign_table.csv",
                                                   "campaign_table.md"};

}  // namespace

int main(int argc, char** argv) {
  // First thing: signals are counted from here on (a parent must reap its children), so a
  // signal while the campaign plans does not kill it half-way.
  rm::installInterruptHandler(false);
  CLI::App app(
      "Runs a scene over configs x varied keys x seeds in parallel processes and "
      "tabulates the results beside the paper.",
      "campaign");
  rm::CampaignPlan plan;
  std::string seeds = "1";
  std::vector<std::string> vary;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false, planOnly = false, force = false;
  std::string out, collect;
  plan.scene = "clumped_mill";
  app.add_option("--scene", plan.scene, "scene executable (next to campaign)");
  app.add_option("--configs", plan.configs,
                 "config files, one case each (default: the scene's embedded case)");
  app.add_option("--seeds", seeds, "seeds: 1,2,5 or 1-8, each once");
  app.add_option("--vary", vary, "key=v1,v2: run every value (repeatable; cartesian product)");
  app.add_option("--set", plan.sets, "key=value for every run (repeatable)");
  app.add_option("--jobs", jobs, "runs at a time (default: cores)")->check(CLI::Range(1, 256));
  app.add_option("--out", out, "campaign folder (new or empty, unless --force)");
  app.add_flag("--force", force, "reuse a non-empty campaign folder: first delete its runs");
  app.add_flag("--plan", planOnly,
               "only write the plan: campaign.json, jobs.txt (one command per run) and "
               "slurm_array.sh");
  app.add_option("--collect", collect,
                 "build the tables of the campaign in DIR from the runs that have finished");
  app.add_flag("--quiet", quiet, "no progress lines");
  if (const int rc = rm::exit_code::parseCommandLine(app, argc, argv); rc >= 0) return rc;

  if (!collect.empty()) {
    std::vector<rm::CampaignRun> runs;
    std::string scene;
    try {
      const fs::path file = fs::path(collect) / "campaign.json";
      if (!fs::is_regular_file(file)) {
        throw std::invalid_argument(file.string() + ": no campaign plan here");
      }
      const auto j = nlohmann::json::parse(rm::readFileText(file));
      scene = j.at("scene").get<std::string>();
      runs = rm::campaignRunsFromJson(j);
      // The runs are read where they are now, so a campaign folder copied back from a
      // cluster or moved can still be collected.
      for (auto& r : runs) r.out = fs::path(collect) / "runs" / r.name;
    } catch (const std::exception& e) {
      std::cerr << "campaign: error: --collect " << collect << ": " << e.what() << "\n";
      return rm::exit_code::kBadInput;
    }
    try {
      const int notFinished = writeTables(collect, scene, runs, quiet);
      return notFinished > 0 ? rm::exit_code::kIncomplete : rm::exit_code::kOk;
    } catch (const std::exception& e) {
      std::cerr << "campaign: error: " << e.what() << "\n";
      return rm::exit_code::kFailure;
    }
  }

  std::vector<rm::CampaignRun> runs;
  const fs::path exe = rm::executableDir() / plan.scene;
  int shared = 0;
  try {
    if (out.empty()) throw std::invalid_argument("--out DIR is required (or --collect DIR)");
    // The plan records its paths in campaign.json (JSON text is UTF-8 only): a path that is
    // not UTF-8 is refused here, before any folder is made.
    rm::requireUtf8Path("--out", out);
    for (const auto& c : plan.configs) rm::requireUtf8Path("--configs", c);
    if (!fs::exists(exe)) {
      throw std::invalid_argument("--scene: no scene executable " + exe.filename().string() +
                                  " next to campaign");
    }
    plan.seeds = rm::parseSeeds(seeds);
    for (const auto& v : vary) plan.vary.push_back(rm::parseVary(v));
    for (auto& c : plan.configs) {
      if (!fs::is_regular_file(c)) throw std::invalid_argument("--configs: " + c + ": not a file");
      c = fs::absolute(c).lexically_normal().string();  // the job list runs from anywhere
    }
    plan.out = fs::absolute(out).lexically_normal();
    runs = rm::expandCampaign(plan);
    if (fs::exists(plan.out) && !fs::is_directory(plan.out)) {
      throw std::invalid_argument("--out " + out + " is a file, not a folder");
    }
    // Check every run's configuration before anything runs or is written; the resolved
    // configurations also tell which runs are the same run.
    std::vector<std::string> identities;
    for (auto& r : runs) {
      if (rm::interruptRequested()) break;
      std::vector<std::string> args = {exe.string()};
      for (const auto& a : rm::sceneArguments(r)) args.push_back(a);
      args.push_back("--print-config");
      std::string output;
      if (rm::runCapture(args, output) != 0) {
        throw std::invalid_argument("run " + r.name + ": " + output);
      }
      r.config_hash = rm::textHash(output);
      identities.push_back(rm::campaignIdentity(plan.scene, output));
    }
    if (rm::interruptRequested()) {
      std::cerr << "campaign: interrupted while planning; nothing run or written\n";
      return rm::exit_code::kInterrupted;
    }
    shared = rm::markSharedRuns(runs, identities);
    rm::claimOutputDir(plan.out, kCampaignOutputs, force, "--force", "campaign");
    for (const auto& r : runs) {
      if (r.same_as >= 0) continue;
      std::error_code ec;
      fs::create_directories(r.out, ec);
      if (ec || !fs::is_directory(r.out)) {
        throw std::invalid_argument("cannot create run folder " + r.out.string() +
                                    (ec ? ": " + ec.message() : ""));
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "campaign: error: " << e.what()
              << (std::string(e.what()).ends_with("\n") ? "" : "\n");
    return rm::exit_code::kBadInput;
  }

  const int toRun = static_cast<int>(runs.size()) - shared;
  try {
    rm::writeFileAtomic(plan.out / "campaign.json", rm::campaignJson(plan.scene, runs).dump(2));
    rm::writeFileAtomic(plan.out / "jobs.txt", rm::jobsList(exe, runs));
    rm::writeFileAtomic(plan.out / "slurm_array.sh",
                        rm::slurmArrayScript(plan.out / "jobs.txt", toRun, plan.out));
  } catch (const std::exception& e) {
    std::cerr << "campaign: error: " << e.what() << "\n";
    return rm::exit_code::kFailure;
  }
  if (shared > 0) {
    std::cerr << "campaign: " << shared << " of " << runs.size()
              << " runs are the same run as another (their configurations differ only in keys "
                 "that cannot change the result); each is run once and pooled once\n";
  }
  if (planOnly) {
    std::cout << "campaign: planned " << toRun << " runs in " << plan.out.string() << "\n"
              << "  run them: parallel -j N < " << rm::shellWord((plan.out / "jobs.txt").string())
              << "\n"
              << "       or: sbatch " << rm::shellWord((plan.out / "slurm_array.sh").string())
              << "\n"
              << "  then:     campaign --collect " << rm::shellWord(plan.out.string()) << "\n";
    return rm::exit_code::kOk;
  }

  // Run locally. Signals (SIGINT, SIGTERM, SIGHUP) are counted, not fatal: the first is
  // forwarded to every running run (which stops and writes what it has), a second is forwarded
  // again (the runs exit at once); either way every child is reaped and the tables cover the
  // finished runs.
  rm::Progress progress("campaign", static_cast<double>(toRun), !quiet, 5.0, "runs");
  std::vector<std::size_t> toStart;  // the runs that run (the others share their results)
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].same_as < 0) toStart.push_back(i);
  }
  int finished = 0, failedToStart = 0;
  rm::ProcessPoolJobs pool;
  pool.after.assign(toStart.size(), {});  // the runs are independent
  pool.jobs = jobs;
  pool.launch = [&](std::size_t k) {
    const auto& r = runs[toStart[k]];
    std::vector<std::string> args = {exe.string()};
    for (const auto& a : rm::sceneArguments(r)) args.push_back(a);
    args.insert(args.end(), {"--out", r.out.string(), "--force", "--quiet"});
    return std::optional<rm::ChildCommand>(rm::ChildCommand{args, r.out / "log.txt"});
  };
  pool.ended = [&](std::size_t k, const rm::ChildEnd& e) {
    if (e.started) {
      ++finished;
      progress.update(static_cast<double>(finished));
    } else if (e.state == rm::RunState::Failed) {
      ++failedToStart;
      std::cerr << "campaign: cannot start " << exe.string() << " for " << runs[toStart[k]].name
                << "\n";
    }
  };
  rm::runProcessPool(pool);
  progress.finish(static_cast<double>(finished));
  int notFinished = 0;
  try {
    notFinished = writeTables(plan.out, plan.scene, runs, quiet);
  } catch (const std::exception& e) {
    std::cerr << "campaign: error: " << e.what() << "\n";
    return rm::exit_code::kFailure;
  }
  if (rm::interruptRequested()) {
    std::cerr << "campaign: interrupted; the tables cover the finished runs, the others are "
                 "marked in campaign_runs.csv\n";
    return rm::exit_code::kInterrupted;
  }
  if (failedToStart > 0) return rm::exit_code::kFailure;
  return notFinished > 0 ? rm::exit_code::kIncomplete : rm::exit_code::kOk;
}
