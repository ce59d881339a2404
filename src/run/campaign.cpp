#include "run/campaign.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "core/paper_reference.hpp"
#include "core/stats.hpp"
#include "run/run_io.hpp"

namespace rm {

namespace {
std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return out;
}

std::uint64_t parseU64(const std::string& s) {
  std::uint64_t v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) {
    throw std::invalid_argument("--seeds: '" + echoValue(s) +
                                "' is not a non-negative integer (seeds are 0 or more)");
  }
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, sep);) out.push_back(item);
  return out;
}

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::map<std::string, double>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
    }
  } else if (j.is_number()) {
    out[prefix] = j.get<double>();
  }
}

void flattenYaml(const YAML::Node& node, const std::string& prefix,
                 std::map<std::string, std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string name = kv.first.Scalar();
      flattenYaml(kv.second, prefix.empty() ? name : prefix + "." + name, out);
    }
  } else if (node.IsScalar()) {
    out[prefix] = node.Scalar();
  }
}

// Case names from config paths: the stem, or for stems shared by several configs as many
// parent folders as tell them apart ("a_clumped_A" and "b_clumped_A").
std::vector<std::string> caseNames(const std::vector<std::string>& configs) {
  std::vector<std::filesystem::path> paths;
  for (const auto& c : configs) {
    paths.push_back(c.empty() ? std::filesystem::path()
                              : std::filesystem::weakly_canonical(std::filesystem::path(c)));
  }
  auto nameAt = [&](std::size_t i, int depth) {
    if (configs[i].empty()) return std::string("default");
    std::string name = paths[i].stem().string();
    std::filesystem::path p = paths[i].parent_path();
    for (int d = 0; d < depth && !p.empty() && p != p.root_path(); ++d) {
      name = p.filename().string() + "_" + name;
      p = p.parent_path();
    }
    return slug(name);
  };
  std::vector<std::string> names(configs.size());
  std::vector<int> depth(configs.size(), 0);
  for (int round = 0; round < 64; ++round) {
    std::map<std::string, std::vector<std::size_t>> byName;
    for (std::size_t i = 0; i < configs.size(); ++i) {
      names[i] = nameAt(i, depth[i]);
      byName[names[i]].push_back(i);
    }
    bool clash = false;
    for (const auto& [name, idx] : byName) {
      if (idx.size() < 2) continue;
      clash = true;
      for (std::size_t i : idx) ++depth[i];
    }
    if (!clash) return names;
  }
  throw std::invalid_argument("--configs: cannot give the configs distinct case names");
}
}  // namespace

std::vector<std::uint64_t> parseSeeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  for (const auto& part : split(text, ',')) {
    const auto dash = part.find('-');
    if (dash != std::string::npos && dash > 0) {
      const std::uint64_t a = parseU64(part.substr(0, dash));
      const std::uint64_t b = parseU64(part.substr(dash + 1));
      if (b < a || b - a > 100000) {
        throw std::invalid_argument("--seeds: bad range " + echoValue(part));
      }
      for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
    } else {
      seeds.push_back(parseU64(part));
    }
  }
  if (seeds.empty()) throw std::invalid_argument("--seeds: no seed given");
  std::set<std::uint64_t> seen;
  for (std::uint64_t s : seeds) {
    if (!seen.insert(s).second) {
      throw std::invalid_argument("--seeds: seed " + std::to_string(s) +
                                  " is given twice (a repeated run is not an independent sample)");
    }
  }
  return seeds;
}

std::pair<std::string, std::vector<std::string>> parseVary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw std::invalid_argument("--vary: '" + echoValue(text) + "' is not of the form key=v1,v2");
  }
  const std::string key = text.substr(0, eq);
  const auto values = split(text.substr(eq + 1), ',');
  std::set<std::string> seen;
  for (const auto& v : values) {
    if (v.empty()) throw std::invalid_argument("--vary " + key + ": an empty value");
    if (!seen.insert(v).second) {
      throw std::invalid_argument("--vary " + key + ": value '" + v + "' is given twice");
    }
  }
  return {key, values};
}

std::vector<CampaignRun> expandCampaign(const CampaignPlan& plan) {
  std::set<std::string> varied;
  for (const auto& [key, values] : plan.vary) {
    if (key == kCampaignSeedKey) {
      throw std::invalid_argument("--vary " + key +
                                  ": a campaign's seeds are given by --seeds (e.g. --seeds 1-8), "
                                  "which would override it");
    }
    if (!varied.insert(key).second) {
      throw std::invalid_argument("--vary: key '" + key + "' is varied twice");
    }
  }
  std::map<std::string, std::string> setOnce;
  for (const auto& s : plan.sets) {
    const std::string key = s.substr(0, s.find('='));
    if (key == kCampaignSeedKey) {
      throw std::invalid_argument("--set " + echoValue(s) +
                                  ": a campaign's seeds are given by --seeds (e.g. --seeds 1-8), "
                                  "which would override it");
    }
    if (varied.count(key)) {
      throw std::invalid_argument("key '" + key + "' is given twice: --set " + echoValue(s) +
                                  " and --vary " + key + "=...; give it in one of them");
    }
    const auto [it, added] = setOnce.emplace(key, s);
    if (!added) {
      throw std::invalid_argument("key '" + key + "' is given twice: --set " +
                                  echoValue(it->second) + " and --set " + echoValue(s));
    }
  }
  std::vector<std::string> configs = plan.configs;
  if (configs.empty()) configs.push_back("");
  std::map<std::filesystem::path, std::string> seenConfig;
  for (const auto& c : configs) {
    if (c.empty()) continue;
    const auto canonical = std::filesystem::weakly_canonical(std::filesystem::path(c));
    const auto [it, added] = seenConfig.emplace(canonical, c);
    if (!added) {
      throw std::invalid_argument("--configs: " + c + " is given twice" +
                                  (it->second != c ? " (also as " + it->second + ")" : ""));
    }
  }
  const std::vector<std::string> names = caseNames(configs);
  // Cartesian product of the varied values.
  std::vector<std::vector<std::string>> variants = {{}};
  for (const auto& [key, values] : plan.vary) {
    std::vector<std::vector<std::string>> next;
    for (const auto& v : variants) {
      for (const auto& value : values) {
        auto w = v;
        w.push_back(key + "=" + value);
        next.push_back(w);
      }
    }
    variants = next;
  }
  std::vector<CampaignRun> runs;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    for (std::size_t vi = 0; vi < variants.size(); ++vi) {
      const auto& v = variants[vi];
      std::string variant;
      for (const auto& a : v) variant += (variant.empty() ? "" : ",") + a;
      for (std::uint64_t seed : plan.seeds) {
        CampaignRun r;
        r.case_name = names[c];
        r.config = configs[c];
        r.variant = variant;
        r.sets = plan.sets;
        r.sets.insert(r.sets.end(), v.begin(), v.end());
        r.seed = seed;
        r.name = names[c];
        if (!variant.empty()) r.name += "__" + slug(variant);
        r.name += "__seed" + std::to_string(seed);
        runs.push_back(r);
      }
    }
  }
  // Different variants can slug alike ("k=a b" and "k=a_b"): those get the variant's number.
  std::map<std::string, int> count;
  for (const auto& r : runs) ++count[r.name];
  std::map<std::string, int> variantIndex;
  for (const auto& r : runs) variantIndex.emplace(r.variant, static_cast<int>(variantIndex.size()));
  for (auto& r : runs) {
    if (count[r.name] > 1) {
      r.name = r.case_name + "__v" + std::to_string(variantIndex[r.variant]) + "__seed" +
               std::to_string(r.seed);
    }
  }
  std::set<std::string> unique;
  for (auto& r : runs) {
    if (!unique.insert(r.name).second) {
      throw std::logic_error("campaign: run name " + r.name + " is not unique");
    }
    r.out = plan.out / "runs" / r.name;
  }
  return runs;
}

std::string campaignIdentity(const std::string& scene, const std::string& resolvedYaml) {
  std::map<std::string, std::string> keys;
  flattenYaml(YAML::Load(resolvedYaml), "", keys);
  for (auto it = keys.begin(); it != keys.end();) {
    it = it->first.rfind("limits.", 0) == 0 ? keys.erase(it) : std::next(it);
  }
  if (scene == "clumped_mill" && keys.count("run.mode") &&
      (keys["run.mode"] == "first_impact" || keys["run.mode"] == "kinematic")) {
    keys.erase("ribbon.formula");
    keys.erase("ribbon.density");
  }
  std::string id;
  for (const auto& [k, v] : keys) id += k + "=" + v + "\n";
  return id;
}

int markSharedRuns(std::vector<CampaignRun>& runs, const std::vector<std::string>& identities) {
  std::map<std::string, int> first;
  int shared = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto [it, added] = first.emplace(identities[i], static_cast<int>(i));
    runs[i].same_as = added ? -1 : it->second;
    shared += added ? 0 : 1;
  }
  return shared;
}

std::string textHash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json campaignJson(const std::string& scene, const std::vector<CampaignRun>& runs) {
  nlohmann::json j;
  j["scene"] = scene;
  j["runs"] = nlohmann::json::array();
  for (const auto& r : runs) {
    j["runs"].push_back({{"name", r.name},
                         {"case", r.case_name},
                         {"config", r.config},
                         {"variant", r.variant},
                         {"sets", r.sets},
                         {"seed", r.seed},
                         {"out", r.out.string()},
                         {"same_as", r.same_as},
                         {"config_hash", r.config_hash}});
  }
  return j;
}

std::vector<CampaignRun> campaignRunsFromJson(const nlohmann::json& j) {
  std::vector<CampaignRun> runs;
  for (const auto& x : j.at("runs")) {
    CampaignRun r;
    r.name = x.at("name").get<std::string>();
    r.case_name = x.at("case").get<std::string>();
    r.config = x.at("config").get<std::string>();
    r.variant = x.at("variant").get<std::string>();
    r.sets = x.at("sets").get<std::vector<std::string>>();
    r.seed = x.at("seed").get<std::uint64_t>();
    r.out = x.at("out").get<std::string>();
    r.same_as = x.at("same_as").get<int>();
    r.config_hash = x.at("config_hash").get<std::string>();
    if (r.same_as >= static_cast<int>(runs.size())) {
      throw std::invalid_argument("run " + r.name + ": same_as points forward");
    }
    runs.push_back(r);
  }
  return runs;
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shellWord(const std::string& s) {
  const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("/._-+=:,@%", c) != nullptr;
  });
  return plain ? s : shellQuote(s);
}

std::vector<std::string> sceneArguments(const CampaignRun& r) {
  std::vector<std::string> a;
  if (!r.config.empty()) a.insert(a.end(), {"--config", r.config});
  for (const auto& s : r.sets) a.insert(a.end(), {"--set", s});
  a.insert(a.end(), {"--seed", std::to_string(r.seed)});
  return a;
}

std::string jobsList(const std::filesystem::path& exe, const std::vector<CampaignRun>& runs) {
  std::string out;
  for (const auto& r : runs) {
    if (r.same_as >= 0) continue;
    const std::string dir = shellQuote(r.out.string());
    out += "mkdir -p " + dir + " && " + shellQuote(exe.string());
    for (const auto& a : sceneArguments(r)) out += " " + shellQuote(a);
    out += " --out " + dir + " --force --quiet > " + shellQuote((r.out / "log.txt").string()) +
           " 2>&1\n";
  }
  return out;
}

std::string slurmArrayScript(const std::filesystem::path& jobsFile, int jobs,
                             const std::filesystem::path& campaignDir) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# One Slurm array task per line of " << jobsFile.filename().string()
    << " (each run writes its own log.txt).\n"
    << "# Submit: sbatch " << shellWord((campaignDir / "slurm_array.sh").string()) << "\n"
    << "# then, when the tasks are done (or any time): campaign --collect "
    << shellWord(campaignDir.string()) << "\n"
    << "# Add --time, --mem, --partition as your cluster needs; %N after the range limits how\n"
    << "# many tasks run at once.\n"
    << "#SBATCH --job-name=ribbonmill\n"
    << "#SBATCH --array=1-" << jobs << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=/dev/null\n"
    << "set -euo pipefail\n"
    << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << shellQuote(jobsFile.string()) << ")\n"
    << "exec bash -c \"$line\"\n";
  return s.str();
}

CollectedRun collectRun(const CampaignRun& run) {
  CollectedRun c;
  namespace fs = std::filesystem;
  const fs::path config = run.out / "config.yaml", summary = run.out / "summary.json";
  if (!fs::exists(config)) {
    c.status = RunState::Missing;
    return c;
  }
  // config.yaml is "# run_id: <id>\n" and then the resolved configuration.
  const std::string text = readFileText(config);
  const std::string tag = "# run_id: ";
  const auto eol = text.find('\n');
  if (text.rfind(tag, 0) != 0 || eol == std::string::npos) {
    c.status = RunState::Stale;
    return c;
  }
  const std::string runId = text.substr(tag.size(), eol - tag.size());
  if (!run.config_hash.empty() && textHash(text.substr(eol + 1)) != run.config_hash) {
    c.status = RunState::Stale;  // a run of another configuration than the plan's
    return c;
  }
  if (!fs::exists(summary)) {
    c.status = RunState::NotFinished;
    return c;
  }
  try {
    c.summary = nlohmann::json::parse(readFileText(summary));
  } catch (const std::exception&) {
    c.status = RunState::NotFinished;
    c.summary = nlohmann::json::object();
    return c;
  }
  if (c.summary.value("run_id", "") != runId) {
    c.status = RunState::Stale;
  } else {
    // A status the table does not name is not a run of these scenes: not finished.
    c.status = runStateFromName(c.summary.value("status", "")).value_or(RunState::NotFinished);
  }
  if (c.status != RunState::Finished) c.summary = nlohmann::json::object();
  return c;
}

std::vector<CollectedRun> collectCampaign(const std::vector<CampaignRun>& runs) {
  std::vector<CollectedRun> out(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out[i] = runs[i].same_as >= 0 ? out[runs[i].same_as] : collectRun(runs[i]);
  }
  return out;
}

std::string campaignRunsCsv(const std::vector<CampaignRun>& runs,
                            const std::vector<CollectedRun>& collected) {
  std::vector<std::map<std::string, double>> rows(runs.size());
  std::set<std::string> keys;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    flatten(collected[i].summary, "", rows[i]);
    for (const auto& [k, v] : rows[i]) keys.insert(k);
  }
  std::ostringstream out;
  out << "run,case,variant,seed,status,same_as";
  for (const auto& k : keys) out << "," << k;
  out << "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out << runs[i].name << "," << runs[i].case_name << ",\"" << runs[i].variant << "\","
        << runs[i].seed << "," << runStateName(collected[i].status) << ","
        << (runs[i].same_as >= 0 ? runs[runs[i].same_as].name : "");
    for (const auto& k : keys) {
      out << ",";
      auto it = rows[i].find(k);
      if (it != rows[i].end()) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.10g", it->second);
        out << buf;
      }
    }
    out << "\n";
  }
  return out.str();
}

ClumpedCampaignTable clumpedMillCampaignTable(const std::vector<CampaignRun>& runs,
                                              const std::vector<CollectedRun>& collected) {
  struct Pool {
    int planned = 0;
    std::set<int> independent;  // finished runs, by the index of the run that ran
    int hit = 0, top = 0, bottom = 0;
    double topSpeedSum = 0, bottomSpeedSum = 0;
  };
  // (variant, case) in first-seen order.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, Pool> pools;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto key = std::make_pair(runs[i].variant, runs[i].case_name);
    if (!pools.count(key)) order.push_back(key);
    Pool& p = pools[key];
    ++p.planned;
    const auto& s = collected[i].summary;
    if (collected[i].status != RunState::Finished || !s.contains("n_hit")) continue;
    const int rep = runs[i].same_as >= 0 ? runs[i].same_as : static_cast<int>(i);
    if (!p.independent.insert(rep).second) continue;  // the same run already pooled
    const int nTop = s["n_top"].get<int>(), nBottom = s["n_bottom"].get<int>();
    p.hit += s["n_hit"].get<int>();
    p.top += nTop;
    p.bottom += nBottom;
    if (nTop > 0) p.topSpeedSum += s["mean_top_speed_m_s"].get<double>() * nTop;
    if (nBottom > 0) p.bottomSpeedSum += s["mean_bottom_speed_m_s"].get<double>() * nBottom;
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  auto num = [](double v, bool defined, const char* fmt) {
    if (!defined) return std::string();
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return std::string(buf);
  };
  std::ostringstream csv, md;
  csv << "variant,case,runs_finished,runs_planned,ribbons,top_fraction,top_fraction_se,"
         "top_fraction_ci95_low,top_fraction_ci95_high,mean_top_speed_m_s,mean_bottom_speed_m_s,"
         "same_runs_as,paper_top_fraction,paper_mean_top_speed_m_s,paper_mean_bottom_speed_m_s\n";
  md << "| release (variant) | case | runs | ribbons | top % (95 % CI) | top speed m/s | bottom "
        "speed m/s |\n|---|---|---|---|---|---|---|\n";
  std::vector<std::string> notes;
  std::size_t k = 0;
  while (k < order.size()) {
    const std::string variant = order[k].first;
    const std::string shown = variant.empty() ? "default" : variant;
    // Cases whose finished runs are the same runs as an earlier case's count once.
    std::map<std::set<int>, std::string> caseOf;
    double sumTop = 0, sumVar = 0, sumTopSpeed = 0, sumBottomSpeed = 0;
    int nCases = 0, nTopCases = 0, nBottomCases = 0, nSame = 0, nIncomplete = 0;
    for (; k < order.size() && order[k].first == variant; ++k) {
      const Pool& p = pools[order[k]];
      const std::string& name = order[k].second;
      const int finished = static_cast<int>(p.independent.size());
      std::string sameAs;
      if (!p.independent.empty()) {
        const auto [it, added] = caseOf.emplace(p.independent, name);
        if (!added) sameAs = it->second;
      }
      if (finished < p.planned && sameAs.empty()) ++nIncomplete;
      const bool any = p.hit > 0;
      const double top = any ? static_cast<double>(p.top) / p.hit : 0.0;
      const double se = any ? std::sqrt(top * (1 - top) / p.hit) : 0.0;
      const Interval ci = wilsonInterval(p.top, p.hit);
      const double ts = p.top ? p.topSpeedSum / p.top : 0.0;
      const double bs = p.bottom ? p.bottomSpeedSum / p.bottom : 0.0;
      csv << "\"" << variant << "\"," << name << "," << finished << "," << p.planned << "," << p.hit
          << "," << num(top, any, "%.4f") << "," << num(se, any, "%.4f") << ","
          << num(ci.low, any, "%.4f") << "," << num(ci.high, any, "%.4f") << ","
          << num(ts, p.top > 0, "%.4f") << "," << num(bs, p.bottom > 0, "%.4f") << "," << sameAs
          << ",,,\n";
      md << "| " << shown << " | " << name
         << (sameAs.empty() ? "" : " (same runs as " + sameAs + ")") << " | " << finished;
      if (finished < p.planned) md << " of " << p.planned;
      md << " | " << p.hit << " | "
         << (any ? num(100 * top, true, "%.1f") + " (" + num(100 * ci.low, true, "%.1f") + "–" +
                       num(100 * ci.high, true, "%.1f") + ")"
                 : std::string("–"))
         << " | " << (p.top > 0 ? num(ts, true, "%.3f") : "–") << " | "
         << (p.bottom > 0 ? num(bs, true, "%.3f") : "–") << " |\n";
      if (!sameAs.empty()) {
        ++nSame;
        continue;  // not an independent case
      }
      if (!any) continue;
      sumTop += top;
      sumVar += se * se;
      ++nCases;
      if (p.top > 0) {
        sumTopSpeed += ts;
        ++nTopCases;
      }
      if (p.bottom > 0) {
        sumBottomSpeed += bs;
        ++nBottomCases;
      }
    }
    if (nCases > 0) {
      const PaperFirstImpacts& paper = paperFirstImpacts();
      const double top = sumTop / nCases, se = std::sqrt(sumVar) / nCases;
      csv << "\"" << variant << "\",average of " << nCases << " independent cases,,,,"
          << num(top, true, "%.4f") << "," << num(se, true, "%.4f") << ",,,"
          << num(sumTopSpeed / nTopCases, nTopCases > 0, "%.4f") << ","
          << num(sumBottomSpeed / nBottomCases, nBottomCases > 0, "%.4f") << ",,"
          << num(paper.top_fraction, true, "%.2f") << "," << num(paper.mean_top_speed, true, "%.2f")
          << "," << num(paper.mean_bottom_speed, true, "%.1f") << "\n";
      md << "| " << shown << " | **average of " << nCases << " independent cases** | | | **"
         << num(100 * top, true, "%.1f") << " ± " << num(100 * se, true, "%.1f") << "** (± SE) | **"
         << (nTopCases ? num(sumTopSpeed / nTopCases, true, "%.3f") : "–") << "** | **"
         << (nBottomCases ? num(sumBottomSpeed / nBottomCases, true, "%.3f") : "–") << "** |\n"
         << "| | *paper (average of its 8 cases)* | | 8 × 50 | *≈ "
         << num(100 * paper.top_fraction, true, "%.0f") << "* | *"
         << num(paper.mean_top_speed, true, "%.2f") << "* | *≈ "
         << num(paper.mean_bottom_speed, true, "%.0f") << "* |\n";
    }
    if (nSame > 0) {
      notes.push_back(shown + ": " + std::to_string(nSame) +
                      " case(s) ran the same runs as another case (their configurations differ "
                      "only in keys that cannot change the result, e.g. the formula in "
                      "first_impact and kinematic modes); they are shown but averaged once");
    }
    if (nIncomplete > 0) {
      notes.push_back(shown + ": " + std::to_string(nIncomplete) +
                      " case(s) have runs that did not finish; see campaign_runs.csv");
    }
  }
  for (const auto& n : notes) md << "\n- " << n;
  if (!notes.empty()) md << "\n";
  return {csv.str(), md.str()};
}

CampaignTable campaignSummaryTable(const std::vector<CampaignRun>& runs,
                                   const std::vector<CollectedRun>& collected) {
  struct Pool {
    int planned = 0;
    std::set<int> independent;                          // finished runs, by the run that ran
    std::map<std::string, std::vector<double>> values;  // field -> one value per run with it
  };
  std::vector<std::pair<std::string, std::string>> order;  // (variant, case), first seen
  std::map<std::pair<std::string, std::string>, Pool> pools;
  std::set<std::string> fields;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto key = std::make_pair(runs[i].variant, runs[i].case_name);
    if (!pools.count(key)) order.push_back(key);
    Pool& p = pools[key];
    ++p.planned;
    if (collected[i].status != RunState::Finished) continue;
    const int rep = runs[i].same_as >= 0 ? runs[i].same_as : static_cast<int>(i);
    if (!p.independent.insert(rep).second) continue;  // the same run already pooled
    std::map<std::string, double> row;
    flatten(collected[i].summary, "", row);
    for (const auto& [k, v] : row) {
      fields.insert(k);
      p.values[k].push_back(v);
    }
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  // The mean over the runs and the half width of its 95 % interval between runs (Student's t;
  // empty for fewer than two runs).
  auto interval = [](const Pool& p, const std::string& field) {
    const auto it = p.values.find(field);
    if (it == p.values.end() || it->second.empty())
      return std::make_pair(std::string(), std::string());
    const MeanInterval m = meanInterval95(it->second);
    char mean[64], half[64] = "";
    std::snprintf(mean, sizeof mean, "%.10g", m.mean);
    if (m.n >= 2) std::snprintf(half, sizeof half, "%.4g", m.half_width);
    return std::make_pair(std::string(mean), std::string(half));
  };
  std::ostringstream csv, md;
  csv << "variant,case,runs_finished,runs_planned";
  for (const auto& f : fields) csv << "," << f << "," << f << ".ci95";
  csv << "\n";
  for (const auto& key : order) {
    const Pool& p = pools[key];
    csv << "\"" << key.first << "\"," << key.second << "," << p.independent.size() << ","
        << p.planned;
    for (const auto& f : fields) {
      const auto [m, h] = interval(p, f);
      csv << "," << m << "," << h;
    }
    csv << "\n";
  }
  // Markdown: one table per variant, a column per case, a row per summary field.
  std::size_t k = 0;
  while (k < order.size()) {
    const std::string variant = order[k].first;
    std::size_t end = k;
    while (end < order.size() && order[end].first == variant) ++end;
    if (!variant.empty() || k > 0) md << (k > 0 ? "\n" : "") << "**" << variant << "**\n\n";
    md << "| summary field (mean of the finished runs ± 95 % interval between them) |";
    for (std::size_t c = k; c < end; ++c) md << " " << order[c].second << " |";
    md << "\n|---|";
    for (std::size_t c = k; c < end; ++c) md << "---|";
    md << "\n| runs finished |";
    for (std::size_t c = k; c < end; ++c) {
      const Pool& p = pools[order[c]];
      md << " " << p.independent.size();
      if (static_cast<int>(p.independent.size()) < p.planned) md << " of " << p.planned;
      md << " |";
    }
    md << "\n";
    for (const auto& f : fields) {
      md << "| " << f << " |";
      for (std::size_t c = k; c < end; ++c) {
        const auto [m, h] = interval(pools[order[c]], f);
        md << " " << (m.empty() ? "–" : m) << (h.empty() ? "" : " ± " + h) << " |";
      }
      md << "\n";
    }
    k = end;
  }
  return {csv.str(), md.str()};
}

}  // namespace rm
