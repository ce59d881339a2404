// Campaigns: many runs of one scene (cases x variants x seeds), as separate processes, and one
// table that sets the results beside the paper. A campaign is a plan (campaign.json, one
// command per run in jobs.txt), run here, by GNU parallel or by a Slurm array, and then
// collected from whatever run folders have finished.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run/run_state.hpp"

namespace rm {

// The key every scene's --seed sets; a campaign gives it by --seeds only.
inline constexpr const char* kCampaignSeedKey = "run.seed";

struct CampaignRun {
  std::string name;               // folder under runs/, unique within the campaign
  std::string case_name;          // config file stem (made unique), or "default"
  std::string config;             // config file path ("" for the scene's embedded default)
  std::string variant;            // "key=value,key=value" from --vary ("" when none)
  std::vector<std::string> sets;  // --set assignments of this run (campaign-wide + variant)
  std::uint64_t seed = 1;
  std::filesystem::path out;  // this run's output folder
  // The run whose results this one shares (index into the campaign's runs), or -1. Two runs
  // share when their configurations give the same result (campaignIdentity).
  int same_as = -1;
  std::string config_hash;  // of the resolved configuration, checked when collecting
};

struct CampaignPlan {
  std::string scene;
  std::vector<std::string> configs;  // config files; empty = scene default
  std::vector<std::uint64_t> seeds = {1};
  std::vector<std::pair<std::string, std::vector<std::string>>> vary;  // key -> values
  std::vector<std::string> sets;                                       // applied to every run
  std::filesystem::path out;
};

// Every run of the plan: configs x (cartesian product of the varied values) x seeds. Throws
// std::invalid_argument for a config, seed, varied key or value given twice, a key both set
// and varied or set twice, and the seed key (kCampaignSeedKey) in --vary or --set. Cases are named
// by their file stem; configs with the same stem in different folders are named by as many
// parent folders as tell them apart, so run folder names are unique.
std::vector<CampaignRun> expandCampaign(const CampaignPlan& plan);

// Parses "1,2,5" (those seeds) or "1-8" (a range).
std::vector<std::uint64_t> parseSeeds(const std::string& text);
// Parses "key=v1,v2,v3".
std::pair<std::string, std::vector<std::string>> parseVary(const std::string& text);

// What decides a run's result: its resolved configuration (the scene's --print-config YAML)
// as sorted key=value lines, without the keys that cannot change it. limits.* never does. For
// clumped_mill in first_impact or kinematic mode, ribbon.formula and ribbon.density do not
// either: a ribbon falls freely until its first contact, which ends its record, and free fall
// does not depend on density. Runs with the same identity are run once.
std::string campaignIdentity(const std::string& scene, const std::string& resolvedYaml);
// Sets same_as from the identities (one per run): each run points at the first run with its
// identity. Returns the number of runs that share.
int markSharedRuns(std::vector<CampaignRun>& runs, const std::vector<std::string>& identities);

// A 64-bit FNV-1a hash as 16 hex digits.
std::string textHash(const std::string& text);

// campaign.json: the plan as written by `campaign` and read by `campaign --collect`.
nlohmann::json campaignJson(const std::string& scene, const std::vector<CampaignRun>& runs);
std::vector<CampaignRun> campaignRunsFromJson(const nlohmann::json& j);

// One shell command per run that is run (same_as < 0), in order: jobs.txt.
std::string jobsList(const std::filesystem::path& exe, const std::vector<CampaignRun>& runs);
// A Slurm array script running line $SLURM_ARRAY_TASK_ID of jobsFile.
std::string slurmArrayScript(const std::filesystem::path& jobsFile, int jobs,
                             const std::filesystem::path& campaignDir);
std::string shellQuote(const std::string& s);
// s as one shell word: as it is when it has nothing the shell would read, else shellQuote(s).
std::string shellWord(const std::string& s);
// The scene's arguments for one run (without the executable).
std::vector<std::string> sceneArguments(const CampaignRun& r);

// The state of one run's folder (run/run_state.hpp): finished (with its summary), or missing
// (never started), not_finished (started: running, killed or crashed), stale (its summary or
// config is from another run or another plan), or the state its summary's status names
// (interrupted, unstable, finished_with_misses, ...).
struct CollectedRun {
  RunState status = RunState::Missing;
  nlohmann::json summary = nlohmann::json::object();
};
CollectedRun collectRun(const CampaignRun& run);
// Every run of the campaign; a sharing run takes its representative's state.
std::vector<CollectedRun> collectCampaign(const std::vector<CampaignRun>& runs);

// One row per run: name, case, variant, seed, status, same_as and every numeric field of
// its summary.json (flattened with '.').
std::string campaignRunsCsv(const std::vector<CampaignRun>& runs,
                            const std::vector<CollectedRun>& collected);

// Clumped mill: per (variant, case) results pooled over the finished, independent runs, the
// average over the independent cases, and the paper's averages beside it; CSV and Markdown.
struct CampaignTable {
  std::string csv;
  std::string markdown;
};
using ClumpedCampaignTable = CampaignTable;
ClumpedCampaignTable clumpedMillCampaignTable(const std::vector<CampaignRun>& runs,
                                              const std::vector<CollectedRun>& collected);

// Any scene: per (variant, case) the runs finished of planned and the mean of every numeric
// summary field (flattened with '.') over the finished, independent runs. CSV: a row per
// (variant, case); Markdown: per variant a column per case and a row per field.
CampaignTable campaignSummaryTable(const std::vector<CampaignRun>& runs,
                                   const std::vector<CollectedRun>& collected);

}  // namespace rm
