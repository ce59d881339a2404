#include "core/config.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

namespace rm {
namespace {

double parseReal(const std::string& text) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || !std::isfinite(v)) {
    throw std::invalid_argument("'" + text + "' is not a finite number");
  }
  return v;
}

// An integer too large for any range is reported as out of range, not as "not an integer".
long long parseInteger(const std::string& text, const std::string& range) {
  long long v = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec == std::errc::result_out_of_range && ptr == last) {
    throw std::invalid_argument(text + " is out of range " + range);
  }
  if (ec != std::errc() || ptr != last) {
    throw std::invalid_argument("'" + text + "' is not an integer");
  }
  return v;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string lineOf(const YAML::Node& node) {
  return std::to_string(node.Mark().line + 1);
}

void flatten(const YAML::Node& node, const std::string& prefix, const std::string& path,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (node.IsMap()) {
    std::map<std::string, std::string> lineOfKey;  // duplicate keys: yaml-cpp keeps both
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {
        throw ConfigError(path + ":line " + lineOf(kv.first) + ": a key must be a plain name" +
                          (prefix.empty() ? "" : " (under '" + prefix + "')") +
                          ", not a list or a map");
      }
      const std::string name = kv.first.Scalar();
      const std::string key = prefix.empty() ? name : prefix + "." + name;
      const auto [it, added] = lineOfKey.emplace(name, lineOf(kv.first));
      if (!added) {
        throw ConfigError(path + ":line " + lineOf(kv.first) + ": key '" + key +
                          "' is given twice (first on line " + it->second + ")");
      }
      flatten(kv.second, key, path, out);
    }
  } else if (node.IsScalar()) {
    out.emplace_back(prefix, node.Scalar());
  } else if (node.IsNull()) {
    throw ConfigError(path + ": key '" + prefix + "' has no value");
  } else {
    throw ConfigError(path + ":line " + lineOf(node) + ": key '" + prefix +
                      "' must be a single value, not a list");
  }
}

}  // namespace

std::string formatReal(double v) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, ptr);
}

void ParamSet::add(Param p) {
  if (find(p.key) != nullptr) throw std::logic_error("duplicate config key " + p.key);
  params_.push_back(std::move(p));
}

const ParamSet::Param* ParamSet::find(const std::string& key) const {
  for (const auto& p : params_) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

ParamSet::Param* ParamSet::find(const std::string& key) {
  for (auto& p : params_) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

bool ParamSet::has(const std::string& key) const {
  return find(key) != nullptr;
}

std::string ParamSet::valueText(const std::string& key) const {
  const Param* p = find(key);
  if (p == nullptr) throw std::logic_error("no config key " + key);
  return p->format();
}

void ParamSet::real(const std::string& key, double* value, const std::string& unit,
                    const std::string& help, double min, double max) {
  Param p;
  p.key = key;
  p.unit = unit;
  p.help = help;
  p.allowed = "[" + formatReal(min) + ", " + formatReal(max) + "]";
  p.readReal = [min, max, unit](const std::string& text) {
    const double v = parseReal(text);
    if (v < min || v > max) {
      throw std::invalid_argument(text + " is out of range [" + formatReal(min) + ", " +
                                  formatReal(max) + "] " + unit);
    }
    return v;
  };
  p.parse = [value, read = p.readReal](const std::string& text) { *value = read(text); };
  p.format = [value]() { return formatReal(*value); };
  add(std::move(p));
}

void ParamSet::derive(const std::string& key, std::optional<double>* value,
                      std::function<double()> derived, const std::string& from) {
  Param* p = find(key);
  if (p == nullptr || !p->readReal) throw std::logic_error("derive: no real key " + key);
  p->parse = [value, read = p->readReal](const std::string& text) { *value = read(text); };
  p->format = [value, derived = std::move(derived)]() {
    return formatReal(value->has_value() ? **value : derived());
  };
  p->isSet = [value]() { return value->has_value(); };
  p->from = from;
}

void ParamSet::integer(const std::string& key, int* value, const std::string& unit,
                       const std::string& help, int min, int max) {
  Param p;
  p.key = key;
  p.unit = unit;
  p.help = help;
  p.allowed = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  p.parse = [value, min, max](const std::string& text) {
    const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
    const long long v = parseInteger(text, range);
    if (v < min || v > max) throw std::invalid_argument(text + " is out of range " + range);
    *value = static_cast<int>(v);
  };
  p.format = [value]() { return std::to_string(*value); };
  add(std::move(p));
}

void ParamSet::flag(const std::string& key, bool* value, const std::string& help) {
  Param p;
  p.key = key;
  p.unit = "-";
  p.help = help;
  p.allowed = "true | false";
  p.parse = [value](const std::string& text) {
    if (text == "true") {
      *value = true;
    } else if (text == "false") {
      *value = false;
    } else {
      throw std::invalid_argument("'" + text + "' is not true or false");
    }
  };
  p.format = [value]() { return std::string(*value ? "true" : "false"); };
  add(std::move(p));
}

void ParamSet::text(const std::string& key, std::string* value, const std::string& help) {
  Param p;
  p.key = key;
  p.unit = "-";
  p.help = help;
  p.allowed = "text";
  p.quoted = true;
  p.parse = [value](const std::string& text) {
    if (text.find_first_of("\"\n\r") != std::string::npos) {
      throw std::invalid_argument("quotes and line breaks are not allowed");
    }
    *value = text;
  };
  p.format = [value]() { return *value; };
  add(std::move(p));
}

void ParamSet::seed(const std::string& key, std::uint64_t* value, const std::string& help) {
  Param p;
  p.key = key;
  p.unit = "-";
  p.help = help;
  p.allowed = "[0, 2^64)";
  p.parse = [value](const std::string& text) {
    std::uint64_t v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size()) {
      throw std::invalid_argument("'" + text + "' is not a non-negative integer");
    }
    *value = v;
  };
  p.format = [value]() { return std::to_string(*value); };
  add(std::move(p));
}

void ParamSet::unknownKey(const std::string& key, const std::string& source) const {
  std::string best;
  std::size_t bestDistance = 4;  // suggest only near misses
  for (const auto& p : params_) {
    const std::size_t d = editDistance(key, p.key);
    if (d < bestDistance) {
      bestDistance = d;
      best = p.key;
    }
  }
  std::string msg = source + ": unknown key '" + key + "'";
  if (!best.empty()) msg += " (did you mean '" + best + "'?)";
  throw ConfigError(msg);
}

void ParamSet::readYamlFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw ConfigError(path + ": config file not found");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  }
  if (root.IsNull()) return;  // an empty file sets nothing
  if (!root.IsMap()) throw ConfigError(path + ": the top level must be a map of keys");
  std::vector<std::pair<std::string, std::string>> leaves;
  flatten(root, "", path, leaves);
  for (const auto& [key, text] : leaves) {
    if (find(key) == nullptr) unknownKey(key, path);
    pending_[key] = Pending{text, path};
  }
}

void ParamSet::readAssignment(const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(source + ": '" + assignment + "' is not of the form key.path=value");
  }
  const std::string key = assignment.substr(0, eq);
  if (find(key) == nullptr) unknownKey(key, source);
  pending_[key] = Pending{assignment.substr(eq + 1), source};
}

void ParamSet::then(std::function<void()> hook) {
  if (params_.empty()) throw std::logic_error("ParamSet::then with no key registered");
  params_.back().hook = std::move(hook);
}

void ParamSet::apply() {
  std::map<std::string, Pending> pending;
  pending.swap(pending_);  // consumed whether or not a value is bad
  for (const auto& p : params_) {
    auto it = pending.find(p.key);
    if (it == pending.end()) continue;
    try {
      p.parse(it->second.text);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(it->second.source + ": key '" + p.key + "': " + e.what());
    }
    if (p.hook) p.hook();
  }
}

std::string ParamSet::toYaml(const std::string& title) const {
  std::ostringstream out;
  out << "# " << title << "\n# Every key with its resolved value; comment: unit, allowed values, "
      << "meaning.\n";
  std::vector<std::string> open;  // the map path currently open
  for (const auto& p : params_) {
    std::vector<std::string> parts;
    std::stringstream ss(p.key);
    for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
    const std::size_t depth = parts.size() - 1;
    std::size_t common = 0;
    while (common < open.size() && common < depth && open[common] == parts[common]) ++common;
    open.resize(common);
    for (std::size_t i = common; i < depth; ++i) {
      out << std::string(2 * i, ' ') << parts[i] << ":\n";
      open.push_back(parts[i]);
    }
    std::string value = p.format();
    if (p.quoted) value = "\"" + value + "\"";
    // An unset derived key is shown, not set: reading the file back leaves it following.
    const bool unset = p.isSet && !p.isSet();
    out << std::string(2 * depth, ' ') << (unset ? "# " : "") << parts.back() << ": " << value
        << "  # " << p.unit << "; " << p.allowed << "; " << p.help
        << (unset ? "; unset: follows " + p.from : "") << "\n";
  }
  return out.str();
}

nlohmann::json ParamSet::toJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& p : params_) j[p.key] = p.format();
  return j;
}

}  // namespace rm
