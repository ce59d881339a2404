#include "pipeline/fines_model.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "core/csv_table.hpp"

namespace rm {

AttritionLaw readAttritionLaw(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw DataError(path + ": file not found or not readable");
  } catch (const YAML::Exception& e) {
    throw DataError(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw DataError(path + ": the top level must be a map of keys");
  const std::set<std::string> known = {
      "model",        "K",          "stress_exponent",   "strain_exponent", "stress_ref_Pa",
      "fines_size_m", "calibrated", "calibration_source"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) {
      throw DataError(path + ":line " + std::to_string(kv.first.Mark().line + 1) +
                      ": unknown key '" + key + "'");
    }
  }
  auto where = [&](const std::string& key) {
    const auto n = root[key];
    return path + (n ? ":line " + std::to_string(n.Mark().line + 1) : std::string()) + ", key '" +
           key + "'";
  };
  auto real = [&](const std::string& key, double min, double max) {
    if (!root[key]) throw DataError(path + ": missing key '" + key + "' (no default: give it)");
    double v = 0;
    try {
      v = root[key].as<double>();
    } catch (const YAML::Exception&) {
      throw DataError(where(key) + ": '" + root[key].as<std::string>() + "' is not a number");
    }
    if (!std::isfinite(v) || v < min || v > max) {
      throw DataError(where(key) + ": " + formatReal(v) + " is outside the allowed range [" +
                      formatReal(min) + ", " + formatReal(max) + "]");
    }
    return v;
  };
  if (!root["model"] || root["model"].as<std::string>() != "power_law_attrition") {
    throw DataError(where("model") + ": must be 'power_law_attrition' (the only model)");
  }
  AttritionLaw law;
  law.source = path;
  law.K = real("K", 0.0, 1e6);
  law.stress_exponent = real("stress_exponent", 0.0, 10.0);
  law.strain_exponent = real("strain_exponent", 0.0, 10.0);
  law.stress_ref = real("stress_ref_Pa", 1e-6, 1e12);
  law.fines_size = real("fines_size_m", 1e-9, 0.01);
  if (!root["calibrated"]) {
    throw DataError(path + ": missing key 'calibrated' (say true or false explicitly)");
  }
  try {
    law.calibrated = root["calibrated"].as<bool>();
  } catch (const YAML::Exception&) {
    throw DataError(where("calibrated") + ": must be true or false");
  }
  if (root["calibration_source"])
    law.calibration_source = root["calibration_source"].as<std::string>();
  if (law.calibrated && law.calibration_source.empty()) {
    throw DataError(where("calibrated") +
                    ": 'calibrated: true' needs calibration_source (the data it was fitted to)");
  }
  return law;
}

double attritedFraction(const AttritionLaw& law, double stress, double strain) {
  if (!(stress >= 0) || !(strain >= 0)) return 0;
  const double w = law.K * std::pow(stress / law.stress_ref, law.stress_exponent) *
                   std::pow(strain, law.strain_exponent);
  return std::clamp(w, 0.0, 1.0);
}

std::vector<Fragment> applyAttrition(const std::vector<Fragment>& fragments, double W,
                                     double fines_size) {
  std::vector<Fragment> out;
  out.reserve(2 * fragments.size());
  for (const Fragment& f : fragments) {
    if (W <= 0 || f.sieve_size <= fines_size) {
      out.push_back(f);
      continue;
    }
    const double worn = W * f.mass;
    Fragment parent = f;
    parent.mass = f.mass - worn;
    if (parent.mass > 0) out.push_back(parent);
    out.push_back({worn, fines_size, fines_size});
  }
  return out;
}

}  // namespace rm
