// The bond strengths' distribution (bond.strength_distribution, engine/bond.*) and the spread
// fit's statistics (bend/calibration.*): the Weibull draw has the mean and CoV asked within its
// sampling error, the normal draw is the one it always was to the bit, bad keys are refused
// naming the key and its range, and the chi-square band of a CoV from ten ribbons.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bend/calibration.hpp"
#include "bend/calibration_report.hpp"
#include "core/config.hpp"
#include "core/random.hpp"
#include "engine/bond.hpp"

namespace rm {
namespace {

template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// The raw moments E[X^k] of a Weibull of modulus m and mean 1.
double weibullMoment(double m, int k) {
  const double scale = 1.0 / std::tgamma(1.0 + 1.0 / m);
  return std::pow(scale, k) * std::tgamma(1.0 + k / m);
}

TEST(StrengthSpread, WeibullModulusRoundTripsItsCov) {
  EXPECT_NEAR(weibullCov(1.0), 1.0, 1e-12);  // the exponential
  // m = 5: sqrt(Gamma(1.4) / Gamma(1.2)^2 - 1) = 0.229 (tables of the Weibull)
  EXPECT_NEAR(weibullCov(5.0), 0.2291, 1e-4);
  for (double cov : {0.01, 0.1, 0.217, 0.242, 0.5, 1.0, 1.5, 2.0}) {
    const double m = weibullModulusForCov(cov);
    EXPECT_NEAR(weibullCov(m), cov, 1e-10 * cov) << cov;
  }
  EXPECT_THROW(weibullModulusForCov(0.0), std::invalid_argument);
  EXPECT_THROW(weibullModulusForCov(2.5), std::invalid_argument);
}

// Over n draws the sample mean has a standard error sd / sqrt(n) and the sample sd
// sqrt((mu4 - sigma^4) / n) / (2 sigma) (the delta method on the variance's), mu4 the
// Weibull's fourth central moment from its raw moments. The tolerance is 4 of those errors.
TEST(StrengthSpread, WeibullDrawHasTheMeanAndCovAsked) {
  for (double cov : {0.242, 0.6, 1.2}) {
    BondSpec spec;
    spec.strength_distribution = StrengthDistribution::Weibull;
    spec.strength_cov = cov;
    const double m = weibullModulusForCov(cov);
    const int n = 200000;
    Rng rng(12345);
    double s1 = 0, s2 = 0;
    double lowest = 1e300;
    for (int i = 0; i < n; ++i) {
      const double f = drawStrengthFactor(spec, m, rng);
      s1 += f;
      s2 += f * f;
      lowest = std::min(lowest, f);
    }
    const double mu = s1 / n;
    const double sd = std::sqrt((s2 - n * mu * mu) / (n - 1));
    const double e1 = weibullMoment(m, 1), e2 = weibullMoment(m, 2), e3 = weibullMoment(m, 3),
                 e4 = weibullMoment(m, 4);
    ASSERT_NEAR(e1, 1.0, 1e-12);
    const double var = e2 - e1 * e1;
    const double mu4 = e4 - 4 * e1 * e3 + 6 * e1 * e1 * e2 - 3 * std::pow(e1, 4);
    const double seMean = std::sqrt(var / n);
    const double seSd = std::sqrt((mu4 - var * var) / n) / (2 * std::sqrt(var));
    EXPECT_NEAR(mu, 1.0, 4 * seMean) << "cov " << cov;
    EXPECT_NEAR(sd / mu, cov, 4 * seSd) << "cov " << cov;
    EXPECT_GT(lowest, 0.0);  // no bond of strength 0
  }
}

TEST(StrengthSpread, WeibullDrawRepeatsForTheSeed) {
  BondSpec spec;
  spec.strength_distribution = StrengthDistribution::Weibull;
  spec.strength_cov = 0.3;
  Rng a(7), b(7);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(drawStrengthFactor(spec, a), drawStrengthFactor(spec, b));
}

// The normal draw as bond.cpp made it before the distribution key: Box-Muller from the
// portable generator, truncated at +-3 sd and clipped at 0.05.
TEST(StrengthSpread, NormalDrawIsUnchangedToTheBit) {
  for (double cov : {0.05, 0.2, 0.8}) {
    BondSpec spec;  // normal is the default
    ASSERT_EQ(spec.strength_distribution, StrengthDistribution::Normal);
    spec.strength_cov = cov;
    std::uint64_t stateNew = 99, stateOld = 99;
    for (int i = 0; i < 2000; ++i) {
      Rng rn(stateNew);
      stateNew = rn.next();
      const double got = drawStrengthFactor(spec, rn);
      Rng ro(stateOld);
      stateOld = ro.next();
      const double u1 = 1.0 - ro.uniform();
      const double u2 = ro.uniform();
      const double z = std::clamp(
          std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2), -3.0, 3.0);
      const double want = std::max(0.05, 1.0 + cov * z);
      ASSERT_EQ(got, want) << "draw " << i << ", cov " << cov;
    }
  }
  BondSpec none;
  Rng r(1);
  EXPECT_EQ(drawStrengthFactor(none, r), 1.0);
}

ParamSet bondKeys(BondSpec& spec) {
  ParamSet p;
  spec.registerParams(p, "bond");
  return p;
}

TEST(StrengthSpread, BadKeysAreRefusedNamingKeyAndRange) {
  {
    BondSpec s;
    ParamSet p = bondKeys(s);
    p.readAssignment("bond.strength_distribution=lognormal");
    const std::string m = refusal([&] { p.apply(); });
    EXPECT_NE(m.find("bond.strength_distribution"), std::string::npos) << m;
    EXPECT_NE(m.find("weibull"), std::string::npos) << m;
  }
  {
    BondSpec s;
    ParamSet p = bondKeys(s);
    p.readAssignment("bond.strength_cov=1.5");  // normal: at most 1
    const std::string m = refusal([&] { p.apply(); });
    EXPECT_NE(m.find("bond.strength_cov"), std::string::npos) << m;
    EXPECT_NE(m.find("0 to 1"), std::string::npos) << m;
  }
  {
    BondSpec s;
    ParamSet p = bondKeys(s);
    p.readAssignment("bond.strength_cov=1.5");
    p.readAssignment("bond.strength_distribution=weibull");
    EXPECT_EQ(refusal([&] { p.apply(); }), "");
    EXPECT_EQ(s.strength_distribution, StrengthDistribution::Weibull);
    EXPECT_EQ(s.strength_cov, 1.5);
  }
  {
    BondSpec s;
    ParamSet p = bondKeys(s);
    p.readAssignment("bond.strength_cov=2.5");
    p.readAssignment("bond.strength_distribution=weibull");
    const std::string m = refusal([&] { p.apply(); });
    EXPECT_NE(m.find("bond.strength_cov"), std::string::npos) << m;
  }
  {
    BondSpec s;  // set in code, past the keys: the check itself
    s.strength_cov = 1.2;
    const std::string m = refusal([&] { checkStrengthDistribution(s); });
    EXPECT_NE(m.find("bond.strength_cov"), std::string::npos) << m;
    EXPECT_NE(m.find("normal"), std::string::npos) << m;
  }
  {
    CalibrationSpec c;
    c.spread_distributions = "normal,gamma";
    const std::string m = refusal([&] { c.validate(); });
    EXPECT_NE(m.find("calibration.spread_distributions"), std::string::npos) << m;
    EXPECT_NE(m.find("gamma"), std::string::npos) << m;
    c.spread_distributions = "weibull, weibull";
    EXPECT_NE(refusal([&] { c.validate(); }).find("twice"), std::string::npos);
    c.spread_distributions = "normal, weibull";
    EXPECT_EQ(c.spreadDistributions().size(), 2u);
    c.replicates = 2;
    EXPECT_NE(refusal([&] { c.validate(); }).find("calibration.replicates"), std::string::npos);
    c.replicates = 0;
    EXPECT_EQ(c.spreadRibbons(), 10);
    c.spread_distributions = "normal";
    c.spread_start_cov = 1.5;
    EXPECT_NE(refusal([&] { c.validate(); }).find("calibration.spread_start_cov"),
              std::string::npos);
  }
}

TEST(StrengthSpread, ChiSquareQuantilesMatchTheTables) {
  // Abramowitz and Stegun, Table 26.8.
  EXPECT_NEAR(chiSquareQuantile(0.025, 9), 2.70039, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.975, 9), 19.0228, 1e-4);
  EXPECT_NEAR(chiSquareQuantile(0.025, 1), 0.000982069, 1e-8);
  EXPECT_NEAR(chiSquareQuantile(0.975, 1), 5.02389, 1e-5);
  EXPECT_NEAR(chiSquareQuantile(0.5, 2), 2 * std::log(2.0), 1e-10);  // exponential's median
  EXPECT_NEAR(chiSquareQuantile(0.975, 29), 45.7223, 1e-4);
}

TEST(StrengthSpread, CovBandOfTenRibbons) {
  const CovBand a = covSamplingBand(0.242, 10);
  EXPECT_NEAR(a.low, 0.242 * std::sqrt(2.70039 / 9), 1e-5);
  EXPECT_NEAR(a.high, 0.242 * std::sqrt(19.0228 / 9), 1e-5);
  EXPECT_NEAR(a.low, 0.1325, 1e-4);
  EXPECT_NEAR(a.high, 0.3518, 1e-4);
  CalibrationSpec c;
  EXPECT_NEAR(c.targetCov(), 0.69 / 2.85, 1e-3);  // Table 5, A
  c.bend.formula = Formula::B;
  EXPECT_NEAR(c.targetCov(), 0.25 / 1.13, 1e-3);
  c.target_cov = 0.3;
  EXPECT_EQ(c.targetCov(), 0.3);
}

// A spread fit's bond file carries the distribution and CoV with the strength they were fitted
// with; the mean-only file does not (tests/test_bend_checks.cpp).
TEST(StrengthSpread, CalibratedBondCarriesTheFittedSpread) {
  CalibrationSpec c;
  c.spread_distributions = "normal,weibull";
  CalibrationResult r;
  CalibrationTrial t;
  t.trial = 1;
  t.youngs_modulus = 60e6;
  t.strength = 2.5e6;
  t.peak_force = 2.85;
  t.broke = t.within = true;
  r.trials.push_back(t);
  r.chosen = 0;
  for (StrengthDistribution d : {StrengthDistribution::Normal, StrengthDistribution::Weibull}) {
    SpreadFit f;
    f.distribution = d;
    SpreadTrial st;
    st.trial = 2;
    st.bond_cov = d == StrengthDistribution::Weibull ? 0.9 : 0.6;
    st.weibull_modulus = d == StrengthDistribution::Weibull ? weibullModulusForCov(0.9) : 0;
    st.strength = d == StrengthDistribution::Weibull ? 3.1e6 : 2.9e6;
    st.peaks = std::vector<double>(10, 2.8);
    st.mean = 2.8;
    st.cov = 0.25;
    st.cov_in_band = st.mean_within = st.all_broke = true;
    f.trials.push_back(st);
    f.chosen = 0;
    r.spread.push_back(f);
  }
  r.spread_best = 1;
  const std::string best = chosenBondYaml(c, r);
  EXPECT_NE(best.find("\n  strength_distribution: weibull\n"), std::string::npos) << best;
  EXPECT_NE(best.find("\n  strength_cov: 0.9"), std::string::npos) << best;
  EXPECT_NE(best.find("\n  tensile_strength: 3100000"), std::string::npos) << best;
  const std::string normal = chosenBondYaml(c, r, 0);
  EXPECT_NE(normal.find("\n  strength_distribution: normal\n"), std::string::npos) << normal;
  EXPECT_NE(normal.find("\n  strength_cov: 0.6"), std::string::npos) << normal;
  EXPECT_TRUE(spreadAccepted(r));
  EXPECT_EQ(calibrationSummaryJson(c, r)["status"], "finished");
  r.spread[1].trials[0].cov_in_band = false;
  EXPECT_FALSE(spreadAccepted(r));
  EXPECT_EQ(calibrationSummaryJson(c, r)["status"], "finished_outside_tolerance");
  EXPECT_NE(spreadReport(c, r).find("Table 5"), std::string::npos);
}

}  // namespace
}  // namespace rm
