// The drop test against the paper's Fig. 15 (3.5): "the formula B ribbons were more prone to
// breakage, and the extent of breakage increased significantly when the impact velocity was
// increased from 2.75 to 4 m/s". The paper gives images, not counts, so the checks are
// orderings of intensive measures: the fraction of bonds broken and the mass fraction of the
// largest fragment.
//
// Reduced for CI: strips of the full 50 mm length but a few rows wide, A 4 rows (7.2 mm, 112
// spheres, 5 ribbons per speed) and B 4 rows (3.6 mm, 224 spheres, 2 ribbons per speed). The
// ribbon meets the base along a whole row across its width (its width is horizontal), so
// each row is loaded alike and the two fractions are those of the whole ribbon (measured on
// whole ribbons: docs/validation/drop.md). A whole B ribbon has 1,624 spheres and a 0.71 us step,
// about 45 s of CPU per ribbon; the B strip costs 2-5 s.
#include <cstdio>

#include <gtest/gtest.h>

#include "drop/drop.hpp"

namespace rm {
namespace {

DropTestSpec strip(Formula f, int rows, double speed, int ribbons) {
  DropTestSpec s;
  s.formula = f;
  s.ribbon.width = rows * s.resolvedRibbon().sphereDiameter();
  s.impact.speed = speed;
  s.ribbons = ribbons;
  return s;
}

DropStats run(const DropTestSpec& s) {
  DropRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  const DropTestResult r = runDropTest(s, o);
  EXPECT_EQ(r.status, RunStatus::Finished) << r.message;
  EXPECT_EQ(r.stats.ribbons, s.ribbons);
  std::printf("%s at %.2f m/s: bonds broken %.3f, largest fragment %.3f, %.2f fragments/ribbon\n",
              formulaName(s.formula), s.impact.speed, r.stats.bonds_broken_fraction,
              r.stats.largest_fraction_mean, r.stats.fragments_mean);
  return r.stats;
}

// ctest runs each test in its own process: each test runs the cases it needs.
DropStats caseA(double speed) {
  return run(strip(Formula::A, 4, speed, 5));
}
DropStats caseB(double speed) {
  return run(strip(Formula::B, 4, speed, 2));
}

// Fig. 15 (a) vs (c): A breaks more at 4 m/s than at 2.75 m/s.
TEST(DropTestPaper, FormulaABreaksMoreAtFourMetresPerSecond) {
  const DropStats a275 = caseA(2.75), a4 = caseA(4.0);
  EXPECT_GT(a4.bonds_broken_fraction, a275.bonds_broken_fraction);
  EXPECT_LT(a4.largest_fraction_mean, a275.largest_fraction_mean);
  EXPECT_GT(a4.fragments_mean, a275.fragments_mean);
}

// Fig. 15 (a) vs (b), (c) vs (d): B breaks more than A at either speed.
//
// And where we differ from the paper: B is already broken up at 2.75 m/s. The fraction of its
// bonds broken is close to saturation at both speeds, so going to 4 m/s raises it little,
// where the paper saw the extent of breakage rise significantly. (On whole B ribbons the
// fragments still get smaller with speed, 77 against 186 per ribbon, docs/validation/drop.md; the
// strip cannot show that, its fragments being bounded by its 3.6 mm width.) The wave estimate
// says why B saturates: with the calibrated bond, B's bonds reach their strength in the wave
// of a stopped row at an impact speed between 2.7 and 3.8 m/s (A's: 5.2 and 7.2 m/s), so both
// of the paper's speeds are at or past B's threshold and below A's. Asserted as that
// ordering: B at the top-impact speed breaks more bonds than A at the bottom-impact speed,
// and the rise of the broken fraction from 2.75 to 4 m/s, relative to its value at 2.75 m/s,
// is smaller for B than for A.
TEST(DropTestPaper, FormulaBBreaksMoreThanAAndIsBrokenUpAtTheLowerSpeed) {
  const DropStats a275 = caseA(2.75), a4 = caseA(4.0), b275 = caseB(2.75), b4 = caseB(4.0);
  EXPECT_GT(b275.bonds_broken_fraction, a275.bonds_broken_fraction);
  EXPECT_GT(b4.bonds_broken_fraction, a4.bonds_broken_fraction);
  EXPECT_LT(b275.largest_fraction_mean, a275.largest_fraction_mean);
  EXPECT_LT(b4.largest_fraction_mean, a4.largest_fraction_mean);

  EXPECT_GT(b275.bonds_broken_fraction, a4.bonds_broken_fraction);
  ASSERT_GT(a275.bonds_broken_fraction, 0) << "A breaks no bond at 2.75 m/s";
  EXPECT_LT(b4.bonds_broken_fraction / b275.bonds_broken_fraction,
            a4.bonds_broken_fraction / a275.bonds_broken_fraction);
  const DropTestSpec a = strip(Formula::A, 4, 4.0, 1), b = strip(Formula::B, 4, 4.0, 1);
  const double e = a.contact.pair(Material::Ribbon, Material::Steel).restitution;
  EXPECT_LT(waveCriticalSpeed(b, e), 2.75);
  EXPECT_GT(waveCriticalSpeed(b, 0.0), 2.75);
  EXPECT_GT(waveCriticalSpeed(a, e), 4.0);
}

}  // namespace
}  // namespace rm
