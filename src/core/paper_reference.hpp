// The paper's reference values: what our results are compared with, read from the one copy of
// them in data/paper/ (each file states its source in the paper). Values that are model inputs
// (densities, sizes, the adopted bonds) live in engine/formula.hpp; tests hold the two against
// each other.
//
// The folder is $RIBBONMILL_DATA_DIR/paper when that variable is set, else the source tree's
// data/paper (compiled in). Each file is read once; a missing or malformed file throws
// DataError naming it.
#pragma once

#include <string>
#include <vector>

namespace rm {

std::string paperDataDir();

// Table 5: measured three-point-bend breakage forces of ten ribbons per formula.
struct PaperBreakageForces {
  double mean = 0, min = 0, max = 0, sd = 0;  // N
  double cv = 0;                              // -, as published
};
const PaperBreakageForces& paperBreakageForces(const std::string& formula);  // "A" or "B"

// Tables 6 and 7: the paper's own bend simulations, one row per bond tried.
struct PaperBondTrial {
  int test_case = 0;
  double youngs_modulus = 0;  // Pa
  double bond_strength = 0;   // Pa
  double breakage_force = 0;  // N, simulated
  bool adopted = false;       // the bond the paper chose
};
const std::vector<PaperBondTrial>& paperBondTrials(const std::string& formula);
const PaperBondTrial& paperAdoptedBond(const std::string& formula);

// Section 3.1: the clumped mill's first impacts, averaged over its 8 cases.
struct PaperFirstImpacts {
  double top_fraction = 0;       // -, "about 30 %"
  double mean_top_speed = 0;     // m/s, 2.54
  double mean_bottom_speed = 0;  // m/s, "approximately 4"
};
const PaperFirstImpacts& paperFirstImpacts();

}  // namespace rm
