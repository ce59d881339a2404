// The paper's reference values come from data/paper through one module
// (src/core/paper_reference.hpp), and the model inputs typed in engine/formula.cpp agree with
// the same files.
#include <cstdlib>

#include <gtest/gtest.h>

#include "core/csv_table.hpp"
#include "core/paper_reference.hpp"
#include "engine/formula.hpp"

namespace rm {
namespace {

TEST(PaperReference, TablesFiveToSevenAndSectionThreeOne) {
  const PaperBreakageForces& a = paperBreakageForces("A");
  EXPECT_EQ(a.mean, 2.85);
  EXPECT_EQ(a.min, 1.73);
  EXPECT_EQ(a.max, 3.99);
  EXPECT_EQ(paperBreakageForces("B").sd, 0.25);
  EXPECT_EQ(paperBondTrials("A").size(), 10u);
  EXPECT_EQ(paperBondTrials("B").size(), 7u);
  EXPECT_EQ(paperAdoptedBond("A").breakage_force, 2.98);
  EXPECT_EQ(paperAdoptedBond("B").breakage_force, 1.06);
  EXPECT_EQ(paperFirstImpacts().top_fraction, 0.30);
  EXPECT_EQ(paperFirstImpacts().mean_top_speed, 2.54);
  EXPECT_EQ(paperFirstImpacts().mean_bottom_speed, 4.0);
  EXPECT_THROW(paperBreakageForces("C"), DataError);
}

// Table 5's sd over mean is its coefficient of variation, to the table's rounding.
TEST(PaperReference, TableFiveIsConsistentWithItself) {
  for (const char* f : {"A", "B"}) {
    const PaperBreakageForces& p = paperBreakageForces(f);
    EXPECT_NEAR(p.sd / p.mean, p.cv, 0.005) << f;
    EXPECT_LT(p.min, p.mean);
    EXPECT_GT(p.max, p.mean);
  }
}

TEST(PaperReference, FormulaModuleUsesThePapersAdoptedBonds) {
  for (Formula f : {Formula::A, Formula::B}) {
    const FormulaProperties& p = formulaProperties(f);
    const PaperBondTrial& b = paperAdoptedBond(p.name);
    EXPECT_EQ(p.bond_youngs_modulus, b.youngs_modulus) << p.name;
    EXPECT_EQ(p.bond_strength, b.bond_strength) << p.name;
  }
}

TEST(PaperReference, EnvironmentNamesAnotherDataFolder) {
  ::setenv("RIBBONMILL_DATA_DIR", "/nonexistent/ribbonmill", 1);
  EXPECT_EQ(paperDataDir(), "/nonexistent/ribbonmill/paper");
  ::unsetenv("RIBBONMILL_DATA_DIR");
  EXPECT_NE(paperDataDir(), "/nonexistent/ribbonmill/paper");
}

}  // namespace
}  // namespace rm
