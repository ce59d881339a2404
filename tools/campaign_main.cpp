// campaign: many runs of a scene (configs x --vary values x seeds) in parallel processes, and
// one table that sets the results beside the paper.
//
//   campaign --scene clumped_mill --configs scenes/clumped_mill/configs/clumped_*.yaml --seeds 1-4
//            [--vary feeder.position=centre,spread] [--set key=value]... [--jobs N] --out DIR
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "run/campaign.hpp"
#include "run/run_io.hpp"

extern char** environ;

namespace {

std::filesystem::path selfDir() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path();
}

std::vector<std::string> sceneArgs(const std::filesystem::path& exe, const rm::CampaignRun& r) {
  std::vector<std::string> a = {exe.string()};
  if (!r.config.empty()) a.insert(a.end(), {"--config", r.config});
  for (const auto& s : r.sets) a.insert(a.end(), {"--set", s});
  a.insert(a.end(), {"--seed", std::to_string(r.seed)});
  return a;
}

pid_t spawn(const std::vector<std::string>& args, const std::string& logPath) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0].c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

int runQuiet(const std::vector<std::string>& args, std::string& output) {
  const auto tmp = std::filesystem::temp_directory_path() /
                   ("rm_campaign_check_" + std::to_string(::getpid()) + ".txt");
  const pid_t pid = spawn(args, tmp.string());
  if (pid < 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  std::ifstream in(tmp);
  output.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(tmp);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "Runs a scene over configs x varied keys x seeds in parallel processes and "
      "tabulates the results beside the paper.",
      "campaign");
  rm::CampaignPlan plan;
  std::string seeds = "1";
  std::vector<std::string> vary;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false;
  std::string out;
  plan.scene = "clumped_mill";
  app.add_option("--scene", plan.scene, "scene executable (next to campaign)");
  app.add_option("--configs", plan.configs,
                 "config files, one case each (default: the "
                 "scene's embedded case)");
  app.add_option("--seeds", seeds, "seeds: 1,2,5 or 1-8");
  app.add_option("--vary", vary, "key=v1,v2: run every value (repeatable; cartesian product)");
  app.add_option("--set", plan.sets, "key=value for every run (repeatable)");
  app.add_option("--jobs", jobs, "runs at a time (default: cores)")->check(CLI::Range(1, 256));
  app.add_option("--out", out, "output folder")->required();
  app.add_flag("--quiet", quiet, "no progress lines");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  std::vector<rm::CampaignRun> runs;
  const std::filesystem::path exe = selfDir() / plan.scene;
  try {
    if (!std::filesystem::exists(exe)) {
      throw std::invalid_argument("--scene: no scene executable " + exe.filename().string() +
                                  " next to campaign");
    }
    plan.seeds = rm::parseSeeds(seeds);
    for (const auto& v : vary) plan.vary.push_back(rm::parseVary(v));
    plan.out = out;
    runs = rm::expandCampaign(plan);
    // Check every distinct configuration before anything runs or is written.
    std::map<std::vector<std::string>, bool> checked;
    for (const auto& r : runs) {
      auto args = sceneArgs(exe, r);
      args.push_back("--print-config");
      if (checked.count(args)) continue;
      checked[args] = true;
      std::string output;
      if (runQuiet(args, output) != 0) throw std::invalid_argument(output);
    }
  } catch (const std::exception& e) {
    std::cerr << "campaign: error: " << e.what()
              << (std::string(e.what()).ends_with("\n") ? "" : "\n");
    return 2;
  }

  rm::installInterruptHandler();
  rm::prepareOutputDir(plan.out);
  rm::Progress progress("campaign", static_cast<double>(runs.size()), !quiet, 5.0);
  std::map<pid_t, std::size_t> running;
  std::vector<int> exitCodes(runs.size(), -1);
  std::size_t next = 0, finished = 0;
  while (finished < runs.size()) {
    while (!rm::interruptRequested() && next < runs.size() &&
           static_cast<int>(running.size()) < jobs) {
      const auto& r = runs[next];
      rm::prepareOutputDir(r.out);
      auto args = sceneArgs(exe, r);
      args.insert(args.end(), {"--out", r.out.string(), "--quiet"});
      const pid_t pid = spawn(args, (r.out / "log.txt").string());
      if (pid < 0) {
        exitCodes[next] = -1;
        ++finished;
      } else {
        running[pid] = next;
      }
      ++next;
    }
    if (running.empty()) break;  // interrupted with nothing left running
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) {
        for (const auto& [p, i] : running) kill(p, SIGINT);  // children keep partial results
        continue;
      }
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    exitCodes[it->second] = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    running.erase(it);
    ++finished;
    progress.update(static_cast<double>(finished),
                    std::to_string(finished) + "/" + std::to_string(runs.size()) + " runs done");
  }

  std::vector<nlohmann::json> summaries(runs.size(), nlohmann::json::object());
  std::vector<std::string> failed;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::ifstream in(runs[i].out / "summary.json");
    if (in) {
      try {
        summaries[i] = nlohmann::json::parse(in);
      } catch (const std::exception&) {
      }
    }
    if (exitCodes[i] != 0) failed.push_back(runs[i].out.string());
  }
  rm::writeFileAtomic(plan.out / "campaign_runs.csv", rm::campaignRunsCsv(runs, summaries));
  if (plan.scene == "clumped_mill") {
    const auto table = rm::clumpedMillCampaignTable(runs, summaries);
    rm::writeFileAtomic(plan.out / "campaign_table.csv", table.csv);
    rm::writeFileAtomic(plan.out / "campaign_table.md", table.markdown);
    std::cout << table.markdown;
  }
  progress.finish(static_cast<double>(finished), std::to_string(runs.size() - failed.size()) + "/" +
                                                     std::to_string(runs.size()) +
                                                     " runs succeeded");
  std::cout << "campaign: " << runs.size() << " runs, tables in " << plan.out.string() << "\n";
  if (!failed.empty()) {
    std::cerr << "campaign: " << failed.size() << " runs failed or were interrupted (see their "
              << "log.txt):\n";
    for (const auto& f : failed) std::cerr << "  " << f << "\n";
    return 1;
  }
  return 0;
}
