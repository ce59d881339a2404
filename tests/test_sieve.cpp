// Sieving and the shearable split: classification at the mesh, exact mass balance, cumulative
// passing curves. All data are built so the answer is known by construction.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "pipeline/shearable.hpp"
#include "pipeline/sieve.hpp"

namespace rm {
namespace {

TEST(Sieve, FragmentPassesOnlyWhenStrictlyBelowTheAperture) {
  const SieveStack s = SieveStack::paperStack();
  EXPECT_EQ(s.classOf(3.35e-3), 0u);  // exactly the outlet aperture: retained on it
  EXPECT_EQ(s.classOf(std::nextafter(3.35e-3, 0.0)), 1u);  // just below: passes to 1 mm
  EXPECT_EQ(s.classOf(1e-3), 1u);
  EXPECT_EQ(s.classOf(999e-6), 2u);
  EXPECT_EQ(s.classOf(250e-6), 5u);
  EXPECT_EQ(s.classOf(249e-6), 6u);  // pan
  EXPECT_EQ(s.classOf(0.0), 6u);
  EXPECT_EQ(s.classOf(0.05), 0u);
  EXPECT_EQ(s.classes(), 7u);
}

TEST(Sieve, ClassEdgesAndPaperMidpoints) {
  const SieveStack s = SieveStack::paperStack();
  EXPECT_TRUE(std::isinf(s.upper(0)));
  EXPECT_TRUE(std::isnan(s.midpoint(0)));
  // The paper's Fig. 16 puts the 1-3.35 mm class at its mid-point 2175 um.
  EXPECT_NEAR(s.midpoint(1), 2175e-6, 1e-12);
  EXPECT_NEAR(s.midpoint(6), 125e-6, 1e-12);
  EXPECT_EQ(s.label(1), "1000um-3350um");
  EXPECT_EQ(s.label(6), "<250um");
  EXPECT_THROW(SieveStack({1e-3, 2e-3}), std::invalid_argument);
  EXPECT_THROW(SieveStack({1e-3, 1e-3}), std::invalid_argument);
  EXPECT_THROW(SieveStack({}), std::invalid_argument);
}

// Masses that are powers of two add without round-off, so the balance can be tested exactly.
TEST(Sieve, KnownPsdByConstructionBalancesExactly) {
  const SieveStack s = SieveStack::paperStack();
  // One fragment in the middle of each class, class c holding 2^-c kg, plus a second one in
  // the pan.
  const std::vector<double> size = {5e-3, 2e-3, 900e-6, 700e-6, 500e-6, 300e-6, 100e-6};
  std::vector<Fragment> frags;
  double fed = 0;
  for (std::size_t c = 0; c < size.size(); ++c) {
    frags.push_back({std::ldexp(1.0, -static_cast<int>(c)), size[c], size[c]});
    fed += frags.back().mass;
  }
  frags.push_back({0.25, 10e-6, 10e-6});
  fed += 0.25;
  const SieveAnalysis a = sieve(frags, s);
  for (std::size_t c = 0; c + 1 < s.classes(); ++c) {
    EXPECT_EQ(a.retained[c], std::ldexp(1.0, -static_cast<int>(c))) << c;
    EXPECT_EQ(a.count[c], 1u);
  }
  EXPECT_EQ(a.retained[6], std::ldexp(1.0, -6) + 0.25);
  EXPECT_EQ(a.count[6], 2u);
  EXPECT_EQ(a.total(), fed);
  EXPECT_EQ(a.total(), totalMass(frags));
  // Above 1 mm: classes 0 and 1 = 1.5 kg; below 250 um: the pan.
  EXPECT_DOUBLE_EQ(fractionRetainedAbove(a, 1e-3), 1.5 / fed);
  EXPECT_DOUBLE_EQ(fractionPassing(a, 250e-6), (std::ldexp(1.0, -6) + 0.25) / fed);
  EXPECT_THROW(fractionPassing(a, 0.5e-3), std::invalid_argument);  // not a mesh of the stack
}

TEST(Sieve, CumulativePassingIsMonotoneAndReachesOneBelowTheFinestFragment) {
  const SieveStack s = SieveStack::paperStack();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> logSize(std::log(50e-6), std::log(6e-3));
  std::uniform_real_distribution<double> mass(1e-7, 1e-4);
  std::vector<Fragment> frags(2000);
  for (auto& f : frags) {
    f.sieve_size = std::exp(logSize(rng));
    f.mass = mass(rng);
  }
  const SieveAnalysis a = sieve(frags, s);
  std::size_t n = 0;
  for (auto c : a.count) n += c;
  EXPECT_EQ(n, frags.size());
  // Both sums add the same 2000 numbers in different orders: they agree to n ulps of the total.
  const double m = totalMass(frags);
  EXPECT_NEAR(a.total(), m, frags.size() * std::numeric_limits<double>::epsilon() * m);
  const auto passing = cumulativePassing(a);
  for (std::size_t i = 1; i < passing.size(); ++i) EXPECT_LE(passing[i], passing[i - 1]);
  // Direct count against the definition: passing mesh i = mass with sieve size < aperture i.
  for (std::size_t i = 0; i < s.meshes(); ++i) {
    double below = 0;
    for (const auto& f : frags) below += f.sieve_size < s.apertures()[i] ? f.mass : 0.0;
    EXPECT_NEAR(passing[i], below / m, 1e-12) << i;
  }
  // Everything finer than the finest mesh: exactly 1 at every mesh.
  const SieveAnalysis fine = sieve({{1e-3, 10e-6, 10e-6}, {3e-3, 20e-6, 20e-6}}, s);
  for (double v : cumulativePassing(fine)) EXPECT_EQ(v, 1.0);
}

TEST(Sieve, SplitAtOneMeshPartitionsTheFeed) {
  const std::vector<Fragment> frags = {
      {0.5, 4e-3, 4e-3}, {0.25, 3.35e-3, 5e-3}, {0.125, 1e-3, 2e-3}};
  const SieveSplit s = splitAt(frags, 3.35e-3);
  ASSERT_EQ(s.passed.size(), 1u);
  ASSERT_EQ(s.retained.size(), 2u);
  EXPECT_EQ(totalMass(s.passed) + totalMass(s.retained), totalMass(frags));
}

TEST(Shearable, FragmentsLongerThanTheAnnulusAreSetAside) {
  const std::vector<Fragment> frags = {{0.5, 5e-3, 0.020},      // exactly 20 mm: fits
                                       {0.25, 5e-3, 0.0201},    // longer: set aside
                                       {0.125, 10e-3, 0.045},   // set aside
                                       {0.0625, 1e-3, 0.002}};  // fits
  const ShearableSplit s = splitShearable(frags);
  EXPECT_EQ(s.shearable.size(), 2u);
  EXPECT_EQ(s.set_aside.size(), 2u);
  EXPECT_EQ(s.m_shear, 0.5625);
  EXPECT_EQ(s.m_impact, 0.9375);
  EXPECT_EQ(s.m_impact, totalMass(frags));
  EXPECT_DOUBLE_EQ(s.fraction(), 0.5625 / 0.9375);
}

}  // namespace
}  // namespace rm
