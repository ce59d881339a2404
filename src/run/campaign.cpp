#include "run/campaign.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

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
    throw std::invalid_argument("--seeds: '" + s + "' is not a non-negative integer");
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
}  // namespace

std::vector<std::uint64_t> parseSeeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  for (const auto& part : split(text, ',')) {
    const auto dash = part.find('-');
    if (dash != std::string::npos && dash > 0) {
      const std::uint64_t a = parseU64(part.substr(0, dash));
      const std::uint64_t b = parseU64(part.substr(dash + 1));
      if (b < a || b - a > 100000) throw std::invalid_argument("--seeds: bad range " + part);
      for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
    } else {
      seeds.push_back(parseU64(part));
    }
  }
  if (seeds.empty()) throw std::invalid_argument("--seeds: no seed given");
  return seeds;
}

std::pair<std::string, std::vector<std::string>> parseVary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw std::invalid_argument("--vary: '" + text + "' is not of the form key=v1,v2");
  }
  return {text.substr(0, eq), split(text.substr(eq + 1), ',')};
}

std::vector<CampaignRun> expandCampaign(const CampaignPlan& plan) {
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
  std::vector<std::string> configs = plan.configs;
  if (configs.empty()) configs.push_back("");
  std::vector<CampaignRun> runs;
  for (const auto& config : configs) {
    const std::string caseName =
        config.empty() ? "default" : std::filesystem::path(config).stem().string();
    for (const auto& v : variants) {
      std::string variant;
      for (const auto& a : v) variant += (variant.empty() ? "" : ",") + a;
      for (std::uint64_t seed : plan.seeds) {
        CampaignRun r;
        r.case_name = caseName;
        r.config = config;
        r.variant = variant;
        r.sets = plan.sets;
        r.sets.insert(r.sets.end(), v.begin(), v.end());
        r.seed = seed;
        std::string dir = caseName;
        if (!variant.empty()) dir += "__" + slug(variant);
        dir += "__seed" + std::to_string(seed);
        r.out = plan.out / "runs" / dir;
        runs.push_back(r);
      }
    }
  }
  return runs;
}

std::string campaignRunsCsv(const std::vector<CampaignRun>& runs,
                            const std::vector<nlohmann::json>& summaries) {
  std::vector<std::map<std::string, double>> rows(runs.size());
  std::set<std::string> keys;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    flatten(summaries[i], "", rows[i]);
    for (const auto& [k, v] : rows[i]) keys.insert(k);
  }
  std::ostringstream out;
  out << "case,variant,seed,status";
  for (const auto& k : keys) out << "," << k;
  out << "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& s = summaries[i];
    out << runs[i].case_name << ",\"" << runs[i].variant << "\"," << runs[i].seed << ","
        << (s.contains("status") ? s["status"].get<std::string>() : "failed");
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
                                              const std::vector<nlohmann::json>& summaries) {
  struct Pool {
    int runs = 0, hit = 0, top = 0, bottom = 0;
    double topSpeedSum = 0, bottomSpeedSum = 0;
  };
  // (variant, case) in first-seen order.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, Pool> pools;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& s = summaries[i];
    if (!s.contains("n_hit")) continue;
    const auto key = std::make_pair(runs[i].variant, runs[i].case_name);
    if (!pools.count(key)) order.push_back(key);
    Pool& p = pools[key];
    ++p.runs;
    p.hit += s["n_hit"].get<int>();
    p.top += s["n_top"].get<int>();
    p.bottom += s["n_bottom"].get<int>();
    p.topSpeedSum += s["mean_top_speed_m_s"].get<double>() * s["n_top"].get<int>();
    p.bottomSpeedSum += s["mean_bottom_speed_m_s"].get<double>() * s["n_bottom"].get<int>();
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::ostringstream csv, md;
  csv << "variant,case,runs,ribbons,top_fraction,top_fraction_se,mean_top_speed_m_s,"
         "mean_bottom_speed_m_s,paper_top_fraction,paper_mean_top_speed_m_s,"
         "paper_mean_bottom_speed_m_s\n";
  md << "| release (variant) | case | ribbons | top % (± SE) | top speed m/s | bottom speed m/s |\n"
        "|---|---|---|---|---|---|\n";
  char buf[512];
  std::string currentVariant = "\x01";
  double sumTop = 0, sumTopSpeed = 0, sumBottomSpeed = 0, sumVar = 0;
  int nCases = 0;
  auto flushAverage = [&](const std::string& variant) {
    if (nCases == 0) return;
    const double top = sumTop / nCases, se = std::sqrt(sumVar) / nCases;
    std::snprintf(buf, sizeof buf,
                  "\"%s\",average of %d cases,,,%.4f,%.4f,%.4f,%.4f,0.30,2.54,4.0\n",
                  variant.c_str(), nCases, top, se, sumTopSpeed / nCases, sumBottomSpeed / nCases);
    csv << buf;
    std::snprintf(buf, sizeof buf,
                  "| %s | **average of %d cases** | | **%.1f ± %.1f** | **%.3f** | **%.3f** |\n"
                  "| | *paper (average of its 8 cases)* | 8 × 50 | *≈ 30* | *2.54* | *≈ 4* |\n",
                  variant.empty() ? "default" : variant.c_str(), nCases, 100 * top, 100 * se,
                  sumTopSpeed / nCases, sumBottomSpeed / nCases);
    md << buf;
    sumTop = sumTopSpeed = sumBottomSpeed = sumVar = 0;
    nCases = 0;
  };
  for (const auto& key : order) {
    if (key.first != currentVariant) {
      if (currentVariant != "\x01") flushAverage(currentVariant);
      currentVariant = key.first;
    }
    const Pool& p = pools[key];
    const double top = p.hit ? static_cast<double>(p.top) / p.hit : 0.0;
    const double se = p.hit ? std::sqrt(top * (1 - top) / p.hit) : 0.0;
    const double ts = p.top ? p.topSpeedSum / p.top : 0.0;
    const double bs = p.bottom ? p.bottomSpeedSum / p.bottom : 0.0;
    std::snprintf(buf, sizeof buf, "\"%s\",%s,%d,%d,%.4f,%.4f,%.4f,%.4f,,,\n", key.first.c_str(),
                  key.second.c_str(), p.runs, p.hit, top, se, ts, bs);
    csv << buf;
    std::snprintf(buf, sizeof buf, "| %s | %s | %d | %.1f ± %.1f | %.3f | %.3f |\n",
                  key.first.empty() ? "default" : key.first.c_str(), key.second.c_str(), p.hit,
                  100 * top, 100 * se, ts, bs);
    md << buf;
    sumTop += top;
    sumVar += se * se;
    sumTopSpeed += ts;
    sumBottomSpeed += bs;
    ++nCases;
  }
  flushAverage(currentVariant);
  return {csv.str(), md.str()};
}

}  // namespace rm
