// Residence time, Eqs 5-7, against values worked out from the equations.
#include <random>

#include <gtest/gtest.h>

#include "pipeline/residence_time.hpp"

namespace rm {
namespace {

TEST(ResidenceTime, IntervalIsOneBarPassingEq7) {
  EXPECT_DOUBLE_EQ(shearInterval(50, 4), 0.3);
  EXPECT_DOUBLE_EQ(shearInterval(65, 4), 60.0 / 260.0);
  EXPECT_DOUBLE_EQ(shearInterval(100, 4), 0.5 * shearInterval(50, 4));
  EXPECT_THROW(shearInterval(0, 4), std::invalid_argument);
  EXPECT_THROW(shearInterval(50, 0), std::invalid_argument);
}

// 60 rpm and 4 bars: t_interval = 0.25 s; t_shear = 0.125 s: cycle 0.375 s. Cumulative passing
// 1/4, 1/2, 1, 1 of the sheared mass, half of the impact product shearable.
TEST(ResidenceTime, WorkedExampleFromTheEquations) {
  ResidenceTimeInput in;
  in.condition = "worked";
  in.speed_rpm = 60;
  in.bars = 4;
  in.t_shear = 0.125;
  in.shearable_fraction = 0.5;
  in.cumulative_passing = {0.25, 0.5, 1.0, 1.0};
  const ResidenceTimeCurve c = residenceTime(in);
  EXPECT_EQ(c.t_interval, 0.25);
  EXPECT_EQ(c.t_cycle, 0.375);
  ASSERT_EQ(c.points.size(), 4u);
  const double xShear[] = {0.25, 0.25, 0.5, 0.0};
  const double exited[] = {0.125, 0.25, 0.5, 0.5};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(c.points[k].events, k + 1);
    EXPECT_EQ(c.points[k].t_res, (k + 1) * 0.375);
    EXPECT_EQ(c.points[k].x_shear, xShear[k]);
    EXPECT_EQ(c.points[k].fraction_exited, exited[k]);
  }
  EXPECT_EQ(c.events_to_all_passed, 3);
}

// Eq. 5 sums per-event increments, so x_mill(N) = (m_shear/m_impact) C_N: it never exceeds
// m_shear/m_impact and reaches it exactly when everything sheared has passed.
TEST(ResidenceTime, SumOfIncrementsTendsToTheShearableFraction) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    ResidenceTimeInput in;
    in.shearable_fraction = 0.2 + 0.8 * u(rng);
    in.t_shear = 0.3 * u(rng);
    double c = 0;
    for (int k = 0; k < 8; ++k) {
      c = std::min(1.0, c + 0.3 * u(rng));
      in.cumulative_passing.push_back(c);
    }
    in.cumulative_passing.push_back(1.0);
    const ResidenceTimeCurve curve = residenceTime(in);
    for (std::size_t k = 0; k < curve.points.size(); ++k) {
      const double expected = in.shearable_fraction * in.cumulative_passing[k];
      // A sum of k+1 increments telescopes to C_k up to a few ulps of round-off.
      EXPECT_NEAR(curve.points[k].fraction_exited, expected, 1e-14);
      EXPECT_LE(curve.points[k].fraction_exited, in.shearable_fraction * (1 + 1e-14));
      if (k > 0) {
        EXPECT_GE(curve.points[k].fraction_exited, curve.points[k - 1].fraction_exited);
      }
    }
    EXPECT_NEAR(curve.points.back().fraction_exited, in.shearable_fraction, 1e-14);
  }
}

TEST(ResidenceTime, RejectsImpossiblePassing) {
  ResidenceTimeInput in;
  in.cumulative_passing = {0.5, 0.4};
  EXPECT_THROW(residenceTime(in), std::invalid_argument);
  in.cumulative_passing = {0.5, 1.04};
  EXPECT_THROW(residenceTime(in), std::invalid_argument);
  in.cumulative_passing = {0.5};
  in.shearable_fraction = 1.2;
  EXPECT_THROW(residenceTime(in), std::invalid_argument);
}

}  // namespace
}  // namespace rm
