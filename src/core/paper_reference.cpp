#include "core/paper_reference.hpp"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "core/csv_table.hpp"

#ifndef RIBBONMILL_DATA_DIR
#define RIBBONMILL_DATA_DIR "data"
#endif

namespace rm {
namespace {

std::mutex gMutex;  // the tables are read lazily, possibly from several threads

CsvTable readPaper(const std::string& file) {
  return CsvTable::read((std::filesystem::path(paperDataDir()) / file).string());
}

const std::string& knownFormula(const std::string& f, const std::string& what) {
  if (f != "A" && f != "B") throw DataError(what + ": no formula '" + f + "' (A or B)");
  return f;
}

}  // namespace

std::string paperDataDir() {
  const char* env = std::getenv("RIBBONMILL_DATA_DIR");
  const std::filesystem::path base = env != nullptr && *env != '\0' ? env : RIBBONMILL_DATA_DIR;
  return (base / "paper").string();
}

const PaperBreakageForces& paperBreakageForces(const std::string& formula) {
  static std::map<std::string, PaperBreakageForces> table;
  std::lock_guard<std::mutex> lock(gMutex);
  if (table.empty()) {
    const CsvTable t = readPaper("table5_breakage_force.csv");
    const std::size_t cF = t.column("formula"), cMean = t.column("mean_N"),
                      cMin = t.column("min_N"), cMax = t.column("max_N"), cSd = t.column("sd_N"),
                      cCv = t.column("cv_pct");
    for (std::size_t r = 0; r < t.rows(); ++r) {
      PaperBreakageForces p;
      p.mean = t.real(r, cMean, 0, 1e3);
      p.min = t.real(r, cMin, 0, 1e3);
      p.max = t.real(r, cMax, 0, 1e3);
      p.sd = t.real(r, cSd, 0, 1e3);
      p.cv = t.real(r, cCv, 0, 100) / 100.0;
      table[t.name(r, cF)] = p;
    }
  }
  const auto it = table.find(knownFormula(formula, "Table 5"));
  if (it == table.end())
    throw DataError(paperDataDir() + "/table5_breakage_force.csv: no formula " + formula);
  return it->second;
}

const std::vector<PaperBondTrial>& paperBondTrials(const std::string& formula) {
  static std::map<std::string, std::vector<PaperBondTrial>> table;
  std::lock_guard<std::mutex> lock(gMutex);
  if (table.empty()) {
    const CsvTable t = readPaper("tables6_7_bond_trials.csv");
    const std::size_t cF = t.column("formula"), cCase = t.column("test_case"),
                      cE = t.column("youngs_modulus_Pa"), cS = t.column("bond_strength_Pa"),
                      cP = t.column("breakage_force_N"), cA = t.column("adopted");
    for (std::size_t r = 0; r < t.rows(); ++r) {
      PaperBondTrial b;
      b.test_case = t.integer(r, cCase, 1, 1000);
      b.youngs_modulus = t.real(r, cE, 1.0, 1e12, "a modulus in MPa?");
      b.bond_strength = t.real(r, cS, 1.0, 1e12, "a strength in MPa?");
      b.breakage_force = t.real(r, cP, 0, 1e3);
      b.adopted = t.integer(r, cA, 0, 1) == 1;
      table[t.name(r, cF)].push_back(b);
    }
  }
  const auto it = table.find(knownFormula(formula, "Tables 6-7"));
  if (it == table.end())
    throw DataError(paperDataDir() + "/tables6_7_bond_trials.csv: no formula " + formula);
  return it->second;
}

const PaperBondTrial& paperAdoptedBond(const std::string& formula) {
  const PaperBondTrial* adopted = nullptr;
  for (const PaperBondTrial& b : paperBondTrials(formula)) {
    if (!b.adopted) continue;
    if (adopted != nullptr) {
      throw DataError(paperDataDir() + "/tables6_7_bond_trials.csv: two adopted bonds for " +
                      formula);
    }
    adopted = &b;
  }
  if (adopted == nullptr) {
    throw DataError(paperDataDir() + "/tables6_7_bond_trials.csv: no adopted bond for " + formula);
  }
  return *adopted;
}

const PaperFirstImpacts& paperFirstImpacts() {
  static PaperFirstImpacts p;
  static bool read = false;
  std::lock_guard<std::mutex> lock(gMutex);
  if (!read) {
    const CsvTable t = readPaper("clumped_mill_first_impacts.csv");
    const std::size_t cQ = t.column("quantity"), cV = t.column("value");
    bool top = false, ts = false, bs = false;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      const std::string& q = t.name(r, cQ);
      if (q == "top_fraction") p.top_fraction = t.real(r, cV, 0, 1), top = true;
      if (q == "mean_top_speed") p.mean_top_speed = t.real(r, cV, 0, 100), ts = true;
      if (q == "mean_bottom_speed") p.mean_bottom_speed = t.real(r, cV, 0, 100), bs = true;
    }
    if (!top || !ts || !bs) {
      throw DataError(t.name() + ": needs top_fraction, mean_top_speed and mean_bottom_speed");
    }
    read = true;
  }
  return p;
}

}  // namespace rm
