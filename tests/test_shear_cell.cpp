// The annular shear cell (Scene 5): sieving bookkeeping, the lid's load, determinism, health,
// and the passing series against Table 9 on a reduced case.
//
// Reduced for CI (README, Scene 5): a few bonded pieces in one sector of the whole annulus,
// the lid's load the normal stress times that sector's area, mass scaling as in the default
// run. The unit cases shorten the rotation (a small strain) so that each takes seconds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pipeline/shear_sequence.hpp"
#include "shear_cell/shear_cell.hpp"

namespace rm {
namespace {

ShearCellSpec small(int pieces, double strain, int events) {
  ShearCellSpec s;
  s.applyFormulaDefaults();
  s.feed.pieces = pieces;
  s.load.strain = strain;
  s.max_events = events;
  return s;
}

ShearCellResult run(const ShearCellSpec& s) {
  ShearCellRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  return runShearCell(s, o);
}

double total(const std::vector<CellFragment>& v) {
  double m = 0;
  for (const CellFragment& f : v) m += f.mass;
  return m;
}

// Every sphere is in exactly one fragment, in the cell or passed: after every sieve the
// passed mass plus the mass still in the cell is the feed's, and the next event starts with
// exactly what stayed on the sieve (the pipeline's own check, at a relative 1e-12).
TEST(ShearCell, MassConservedAtEverySieve) {
  const ShearCellResult r = run(small(2, 40, 3));
  ASSERT_EQ(r.status, RunStatus::Finished) << r.message;
  ASSERT_FALSE(r.events.empty());
  EXPECT_NEAR(total(r.initial), r.sheared_mass, 1e-12 * r.sheared_mass);
  double passed = 0;
  for (const ShearEventRecord& e : r.events) {
    EXPECT_NEAR(total(e.contents), e.contents_mass, 1e-12 * r.sheared_mass) << e.event;
    EXPECT_NEAR(e.contents_mass + passed, r.sheared_mass, 1e-12 * r.sheared_mass) << e.event;
    double p = 0;
    for (const CellFragment& f : e.contents) {
      if (f.sieve_size < kOutletSieve) p += f.mass;
    }
    EXPECT_NEAR(p, e.passing_mass, 1e-15);
    passed += e.passing_mass;
    EXPECT_NEAR(e.cumulative_fraction, passed / r.sheared_mass, 1e-12);
  }
  EXPECT_NEAR(total(r.passing), passed, 1e-12 * r.sheared_mass);
  const ShearSequence seq = sieveBetweenEvents(eventContents(r), kOutletSieve, 1e-12);
  ASSERT_EQ(seq.cumulative.size(), r.events.size());
  for (std::size_t k = 0; k < seq.cumulative.size(); ++k) {
    EXPECT_NEAR(seq.cumulative[k], r.events[k].cumulative_fraction, 1e-12);
  }
}

// The lid is free only along z. Its momentum over a rotation balances the applied load
// sigma A against the fragments' contact forces: mean(F_fragments) - sigma A = M dv / T, so
// the mean fragment force differs from sigma A only by the lid's (bounded) acceleration, as
// long as it never rests on the base. With a layer still under it, its velocity changes by
// at most the layer's dilation rate (micrometres per second, M dv / T some micronewtons): the
// identity holds to rounding and the measured stress is the target within 2 %.
TEST(ShearCell, LidHoldsTargetStress) {
  const ShearCellResult r = run(small(2, 40, 1));
  ASSERT_EQ(r.status, RunStatus::Finished) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  const ShearEventRecord& e = r.events[0];
  const double applied = r.target_stress * r.load_area;
  const double measured = e.normal_stress * r.load_area;
  EXPECT_EQ(e.lid_on_base, 0.0);
  EXPECT_NEAR(measured, applied, e.lid_momentum_bound + 1e-6 * applied);
  EXPECT_NEAR(e.normal_stress, r.target_stress, 0.02 * r.target_stress);
}

// Same spec, same seed: the same numbers, bit for bit.
TEST(ShearCell, Deterministic) {
  ShearCellSpec s = small(2, 20, 2);
  s.bond.strength_cov = 0.2;
  const ShearCellResult a = run(s), b = run(s);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    EXPECT_EQ(a.events[k].passing_mass, b.events[k].passing_mass);
    EXPECT_EQ(a.events[k].normal_stress, b.events[k].normal_stress);
    EXPECT_EQ(a.events[k].work, b.events[k].work);
    EXPECT_EQ(a.events[k].contents.size(), b.events[k].contents.size());
  }
  EXPECT_EQ(a.steps, b.steps);
}

// A time step far above the bonds' stability limit blows the spheres apart: the run stops as
// Unstable, saying which body, instead of running on with NaNs.
TEST(ShearCell, UnstableStepIsCaught) {
  ShearCellSpec s = small(1, 20, 1);
  s.solver.time_step = 30 * s.autoTimeStep();
  const ShearCellResult r = run(s);
  EXPECT_EQ(r.status, RunStatus::Unstable);
  EXPECT_NE(r.message.find("time step"), std::string::npos) << r.message;
}

// Feed from keys: pieces longer than the annulus width are set aside with their mass.
TEST(ShearCell, LongPiecesAreSetAside) {
  ShearCellSpec s = small(3, 20, 1);
  s.feed.piece_length = 30e-3;
  double aside = 0;
  int count = 0;
  EXPECT_TRUE(s.feedPieces(&aside, &count).empty());
  EXPECT_EQ(count, 3);
  EXPECT_NEAR(aside, 3 * 17 * 6 * s.sphereMass(), 1e-15);
}

// Stress and strain default to Table 8's A, 50 mm, 50 rpm condition; B rows use the A row
// they name; Eq. 4 with h = 0.9 mm gives the paper's 124 deg.
TEST(ShearCell, ConditionsFromTable8) {
  ShearCellSpec s;
  EXPECT_EQ(s.shearConditionName(), "A_50rpm_50mm");
  EXPECT_NEAR(s.rotationPerEvent() * 180 / 3.141592653589793, 124, 0.5);
  const double stressA = s.targetStress();
  s.load.condition = "B_50rpm_50mm";
  EXPECT_EQ(s.shearConditionName(), "A_50rpm_50mm");
  EXPECT_EQ(s.targetStress(), stressA);
  s.load.condition = "nonsense";
  EXPECT_THROW(s.targetStress(), std::invalid_argument);
}

}  // namespace
}  // namespace rm
