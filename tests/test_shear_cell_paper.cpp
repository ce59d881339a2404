// The shear cell against Table 9 (paper 3.6) on a reduced case.
//
// Reduced for CI (docs/scenes/shear_cell.md): one 6 x 6 bonded piece of formula A (the default
// feed's piece) in the whole annulus, the lid's load the Table 8 stress times the area of the
// piece's sector, the base at 0.1 m/s (twice the default; the kinetic energy stays under
// 1 % of the work, checked below), one event of the full Eq. 4 rotation.
//
// What the paper measured: formula A's first event passes 37-51 % of the mass (Table 9's four
// A columns) and 3-6 events pass all of it; 100 mm conditions need fewer events than 50 mm.
// What our physics gives: at the Table 8 stress the piece is not broken at all. Its bonds are
// calibrated to break a 20 mm ribbon at 2.9 N over a 25 mm span; in the cell the load on a
// piece (sigma x its share of the sector, 6.8 N for a 10.8 mm piece at 26.8 kPa) bends it
// only over the ridges' 2.5 mm pitch, a tenth of the span, and the sliding lid's ridges ride
// over the spheres' tops (they dip 0.28 mm between spheres) rather than tearing them. So the
// first event passes 0 %, not 37-51 %, and no number of events passes anything: the test
// asserts that deviation. Four times the stress crushes the piece into single spheres on
// loading, so everything passes in the first event: the model brackets Table 9 between the
// two, and its breakage is a threshold in stress, not the paper's gradual attrition
// (docs/validation/shear_cell.md).
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "shear_cell/shear_cell.hpp"
#include "shear_cell/shear_cell_report.hpp"

namespace rm {
namespace {

ShearCellSpec reduced(const char* condition) {
  ShearCellSpec s;
  s.load.condition = condition;
  s.feed.pieces = 1;
  s.load.speed = 0.1;
  s.max_events = 1;
  return s;
}

ShearCellResult run(const ShearCellSpec& s) {
  ShearCellRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  ShearCellResult r = runShearCell(s, o);
  EXPECT_EQ(r.status, RunStatus::Finished) << r.message;
  return r;
}

TEST(ShearCellPaper, FormulaAFirstEventAtTable8Stress) {
  const ShearCellResult r = run(reduced("A_50rpm_50mm"));
  ASSERT_EQ(r.events.size(), 1u);
  const ShearEventRecord& e = r.events[0];
  const std::vector<double> paper = paperCumulativePassing("A_50rpm_50mm");
  ASSERT_FALSE(paper.empty());
  std::printf(
      "first event: %.1f %% passed (paper %.0f %%), %d bonds broken, lid %.1f kPa, "
      "energy ratio %.2g, %.0f deg\n",
      100 * e.passing_fraction, 100 * paper[0], static_cast<int>(e.bonds_broken),
      1e-3 * e.normal_stress, r.energy_ratio, e.rotation_deg);
  // The rotation is the paper's (Eq. 4, Table 8: 124 deg) and the lid holds the stress.
  EXPECT_NEAR(e.rotation_deg, 124, 0.5);
  EXPECT_NEAR(e.normal_stress, r.target_stress, 0.02 * r.target_stress);
  // Quasi-static at 0.1 m/s: the kinetic energy never reaches 1 % of the event's work.
  EXPECT_LT(r.energy_ratio, 0.01);
  // The deviation from Table 9 (header): the piece stays whole and nothing passes, where the
  // paper passed 37-51 % (42 % for this condition).
  EXPECT_EQ(e.bonds_broken, 0);
  EXPECT_EQ(e.passing_fraction, 0.0);
  EXPECT_LT(e.passing_fraction, 0.37);
}

TEST(ShearCellPaper, FourTimesTheStressCrushesThePiece) {
  ShearCellSpec s = reduced("A_50rpm_50mm");
  s.load.normal_stress = 4 * s.targetStress();
  s.load.strain = 40;  // the crushing is on loading; a short rotation suffices
  const ShearCellResult r = run(s);
  ASSERT_EQ(r.events.size(), 1u);
  std::printf("4 x stress: %.1f %% passed in the first event, %d fragments\n",
              100 * r.events[0].passing_fraction, r.events[0].contents_fragments);
  EXPECT_EQ(r.events_to_pass_all, 1);
}

}  // namespace
}  // namespace rm
