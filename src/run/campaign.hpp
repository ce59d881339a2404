// Campaigns: many runs of one scene (cases x variants x seeds), run in parallel as separate
// processes, and one table that sets the results beside the paper.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rm {

struct CampaignRun {
  std::string case_name;          // config file stem, or "default"
  std::string config;             // config file path ("" for the scene's embedded default)
  std::string variant;            // "key=value,key=value" from --vary ("" when none)
  std::vector<std::string> sets;  // --set assignments of this run (campaign-wide + variant)
  std::uint64_t seed = 1;
  std::filesystem::path out;  // this run's output folder
};

struct CampaignPlan {
  std::string scene;
  std::vector<std::string> configs;  // config files; empty = scene default
  std::vector<std::uint64_t> seeds = {1};
  std::vector<std::pair<std::string, std::vector<std::string>>> vary;  // key -> values
  std::vector<std::string> sets;                                       // applied to every run
  std::filesystem::path out;
};

// Every run of the plan: configs x (cartesian product of the varied values) x seeds.
std::vector<CampaignRun> expandCampaign(const CampaignPlan& plan);

// Parses "1,2,5" (those seeds) or "1-8" (a range).
std::vector<std::uint64_t> parseSeeds(const std::string& text);
// Parses "key=v1,v2,v3".
std::pair<std::string, std::vector<std::string>> parseVary(const std::string& text);

// One row per run, every numeric field of its summary.json (flattened with '.').
std::string campaignRunsCsv(const std::vector<CampaignRun>& runs,
                            const std::vector<nlohmann::json>& summaries);

// Clumped mill: per (variant, case) results pooled over seeds, the average over cases, and
// the paper's averages beside it; CSV and Markdown.
struct ClumpedCampaignTable {
  std::string csv;
  std::string markdown;
};
ClumpedCampaignTable clumpedMillCampaignTable(const std::vector<CampaignRun>& runs,
                                              const std::vector<nlohmann::json>& summaries);

}  // namespace rm
