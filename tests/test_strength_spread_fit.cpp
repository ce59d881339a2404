// The spread fit on a reduced case that can fail: `calibrate`'s search of the Weibull bond CoV
// on one-row formula A strips, ten seeded ribbons per trial (Table 5's ten), must end with the
// peak force's CoV inside the 95 % sampling band of Table 5's 24.2 % for ten ribbons and the
// mean within the calibration's 10 %. The band is fixed by the statistics before the run
// (chi-square interval of a sample variance, bend/calibration.hpp), with Table 5's CoV
// 0.69 / 2.85 = 0.24211 and the tabulated quantiles chi^2_{0.025,9} = 2.70039,
// chi^2_{0.975,9} = 19.0228:
//   0.24211 sqrt(2.70039 / 9) = 0.13262  <=  s / mean  <=  0.24211 sqrt(19.0228 / 9) = 0.35198.
// One row is not the whole ribbon (its peak is set by a single mid-span bond, so the bond CoV
// it needs is lower than the whole width's, which averages eleven): this checks the search and
// its statistics, not the whole-ribbon figures of notes/bonds-and-bend-test.md.
#include <cmath>

#include <gtest/gtest.h>

#include "bend/calibration.hpp"

namespace rm {
namespace {

TEST(StrengthSpreadFit, WeibullStripPeakCovLandsInTableFiveBand) {
  CalibrationSpec c;
  c.bend.formula = Formula::A;
  c.rows = 1;
  c.bend.seed = 1;
  // Start near the one-row strip's strength under Hertz supports (Table 6's 2.9 MPa gives
  // 3.44 N scaled), so the mean fit takes one or two trials.
  c.bend.bond_overrides.tensile_strength = 2.45e6;
  c.spread_distributions = "weibull";
  c.spread_trials = 4;
  const CovBand band = covSamplingBand(0.69 / 2.85, 10);
  ASSERT_NEAR(band.low, 0.13262, 1e-4);
  ASSERT_NEAR(band.high, 0.35198, 1e-4);

  const CalibrationResult r = runCalibration(c, false);
  ASSERT_GE(r.chosen, 0);
  ASSERT_EQ(r.spread.size(), 1u);
  const SpreadFit& f = r.spread[0];
  ASSERT_GE(f.chosen, 0) << f.message;
  const SpreadTrial& t = f.trials[f.chosen];
  EXPECT_EQ(t.peaks.size(), 10u);
  EXPECT_TRUE(t.all_broke);
  EXPECT_GE(t.cov, band.low) << "bond CoV " << t.bond_cov;
  EXPECT_LE(t.cov, band.high) << "bond CoV " << t.bond_cov;
  EXPECT_LE(std::fabs(t.mean - 2.85) / 2.85, 0.10) << t.mean;
  EXPECT_TRUE(spreadAccepted(r));
  // The spread lowers the mean peak at a fixed mean strength (the weakest bonds at mid-span
  // start the break), so the re-fitted mean strength is above the mean-only fit's.
  EXPECT_GT(t.strength, r.trials[r.chosen].strength);
}

}  // namespace
}  // namespace rm
