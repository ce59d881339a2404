// The three-point bend test against Euler-Bernoulli, the beam estimate and the paper.
//
// Reduced for CI: strips one or three sphere rows wide and 28.8 mm long (the span is 25 mm;
// what lies beyond the supports carries no load). With uniform strengths every row of the
// ribbon is loaded alike (bonds across the width carry nothing in bending about y), so the
// whole ribbon's force is the strip's times n_w / rows; PeakForceFormulaA checks that
// sharing between one and three rows. Whole ribbons run from the documented commands
// (notes/bonds-and-bend-test.md).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bend/bend.hpp"
#include "bend/bend_report.hpp"
#include "contact_solver_keys.hpp"

namespace rm {
namespace {

BendTestSpec strip(Formula f, int rows) {
  BendTestSpec s;
  s.formula = f;
  s.ribbon.width = rows * 2 * s.resolvedRibbon().sphere_radius;
  s.ribbon.length = 28.8e-3;  // 16 (A) or 32 (B) spheres: an even count, as in the whole
                              // ribbon, so the supports and blade meet the same sphere pattern
  // 0.02 m/s: the strip's first bending period is ~6 ms, the loading to the peak ~0.1 s.
  // SpeedAndTimeStepIndependence checks that halving it changes the peak by < 5 %.
  s.blade.speed = 0.02;
  return s;
}

int fullRows(Formula f) {
  BendTestSpec s;
  s.formula = f;
  return s.resolvedRibbon().spheresWide();
}

BendTestResult run(const BendTestSpec& s) {
  BendRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  BendTestResult r = runBendTest(s, o);
  EXPECT_EQ(r.status, RunStatus::Finished) << r.message;
  return r;
}

// Before any bond breaks, with frictionless supports and blade, the force-deflection slope is
// that of a simply supported beam, 48 E I_total / L^3, L the span between the reactions. The
// supports fall between two sphere centres (at 11.7 and 13.5 mm for A) and only the inner
// sphere touches; a frictionless reaction passes through that sphere's centre, so L is
// measured as twice the impulse-weighted mean |x| of the touching spheres' centres (23.4 mm
// for A, not the 25 mm between the support axes). 15 %: the load is shared by the two spheres
// at +-0.9 mm (-1 % on the deflection), the shear springs add +1 %, and by half the peak the
// curve has softened with deflection by up to about 9 % (notes/bonds-and-bend-test.md).
TEST(BendTest, ElasticSlopeMatchesEulerBernoulli) {
  BendTestSpec s = strip(Formula::A, 3);
  s.contact.pair(Material::Ribbon, Material::Steel).sliding_friction = 0;
  s.contact.pair(Material::Ribbon, Material::Steel).rolling_friction = 0;
  s.bond_overrides.tensile_strength = 1e12;  // shear and compressive follow it
  s.max_displacement = 0.6e-3;               // small deflection: the fit covers 0.06-0.3 mm
  const BendTestResult r = run(s);
  ASSERT_GT(r.effective_span, 0);
  EXPECT_NEAR(r.effective_span, 23.4e-3, 0.5e-3);
  const double eb = eulerBernoulliSlope(s, r.effective_span);
  EXPECT_NEAR(r.elastic_slope, eb, 0.15 * eb);
  RecordProperty("elastic_slope_N_per_m", std::to_string(r.elastic_slope));
  RecordProperty("euler_bernoulli_N_per_m", std::to_string(eb));
  std::printf("slope %.1f N/m, Euler-Bernoulli %.1f N/m (span %.2f mm), %.1f N/m (25 mm)\n",
              r.elastic_slope, eb, 1e3 * r.effective_span, eulerBernoulliSlope(s, 25e-3));
}

// Supports and blade without friction (sliding and rolling): what the beam relation and the
// paper's simulated peaks describe (see below).
BendTestSpec frictionless(BendTestSpec s) {
  s.contact.pair(Material::Ribbon, Material::Steel).sliding_friction = 0;
  s.contact.pair(Material::Ribbon, Material::Steel).rolling_friction = 0;
  return s;
}

// An independent engine's figures for the same test: Yade 2023.02a running the same beam bond,
// breakage rule, geometry and blade speed (its script and command are in
// notes/bonds-and-bend-test.md), whole A ribbon (11 x 28 spheres), supports' friction 0.5 and 0.
constexpr double kYadePeakA = 3.395;              // N, friction 0.5
constexpr double kYadePeakAFrictionless = 2.911;  // N

// With the paper's calibrated bond for A (E 60 MPa, 2.9 MPa) and supports with friction 0.5
// (Table 3), the supports hold the ribbon's ends, which cannot slide in as it bends: the peak
// rises 17 % over frictionless supports, in Yade as in ours (Hertz-Mindlin contacts; Bullet's
// rigid friction gave +1.5 %). So the whole ribbon's peak is Yade's within 5 % (2 % for the
// strip's rows sharing the load, checked here, and the two engines' support contacts: a
// linear law on faceted cylinders against Hertz on exact ones), and it lies above the paper's
// simulated 2.98 N (Table 6) by more than 10 %: the paper's value is that of frictionless
// supports (FrictionlessPeakFormulaAIsThePapers). The deviation is asserted, not hidden.
TEST(BendTest, PeakForceFormulaA) {
  const BendTestResult one = run(strip(Formula::A, 1));
  const BendTestResult three = run(strip(Formula::A, 3));
  EXPECT_NEAR(three.peak_force / 3, one.peak_force, 0.02 * one.peak_force);
  const double whole = three.peak_force / 3 * fullRows(Formula::A);
  EXPECT_NEAR(whole, kYadePeakA, 0.05 * kYadePeakA);
  EXPECT_GT(whole / paperSimulatedPeak(Formula::A) - 1, 0.10);
  EXPECT_GT(three.broken.size(), 0u);
  EXPECT_GE(three.fragments, 2);
  EXPECT_TRUE(three.quasi_static);
  std::printf(
      "A: peak %.3f N per row (1 row), %.3f N per row (3 rows) -> %.3f N for %d rows; "
      "Yade %.3f N, paper 2.98 N\n",
      one.peak_force, three.peak_force / 3, whole, fullRows(Formula::A), kYadePeakA);
}

// Without friction at the supports and blade the A peak is the paper's simulated 2.98 N within
// 15 % (Table 6), and Yade's frictionless 2.91 N within 5 % (as above).
TEST(BendTest, FrictionlessPeakFormulaAIsThePapers) {
  const BendTestResult r = run(frictionless(strip(Formula::A, 1)));
  const double whole = r.peak_force * fullRows(Formula::A);
  EXPECT_NEAR(whole, paperSimulatedPeak(Formula::A), 0.15 * paperSimulatedPeak(Formula::A));
  EXPECT_NEAR(whole, kYadePeakAFrictionless, 0.05 * kYadePeakAFrictionless);
  std::printf("A frictionless: %.3f N for %d rows; Yade %.3f N, paper 2.98 N\n", whole,
              fullRows(Formula::A), kYadePeakAFrictionless);
}

// Halving the blade speed or the time step changes the peak by less than 5 % (a quasi-static
// test: the peak must not depend on how fast or how finely it is run).
TEST(BendTest, SpeedAndTimeStepIndependence) {
  const BendTestSpec base = strip(Formula::A, 1);
  const double p0 = run(base).peak_force;
  BendTestSpec slow = base;
  slow.blade.speed *= 0.5;
  const double pSlow = run(slow).peak_force;
  BendTestSpec fine = base;
  fine.solver.time_step = 0.5 * base.autoTimeStep();
  const double pFine = run(fine).peak_force;
  EXPECT_NEAR(pSlow, p0, 0.05 * p0);
  EXPECT_NEAR(pFine, p0, 0.05 * p0);
  std::printf("peak %.4f N; half speed %.4f N; half dt %.4f N\n", p0, pSlow, pFine);
}

// A blade at 0.3 m/s: the impulse that brings the two middle spheres of each row to the
// blade's speed, averaged over one 5 um sample, is 2 m v^2 / 5 um = 0.44 N per row, above the
// quasi-static bending peak (0.27 N per row), and it comes within two first bending periods
// of touching (3.6 mm of travel at this speed, beyond the quasi-static peak at 2.8 mm). The
// run must not report that spike as its bending peak: it is flagged not quasi-static.
TEST(BendTest, FastBladeTransientIsNotTakenForThePeak) {
  BendTestSpec s = strip(Formula::A, 1);
  s.blade.speed = 0.3;
  BendRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  const BendTestResult r = runBendTest(s, o);
  EXPECT_FALSE(r.quasi_static);
  EXPECT_GT(r.contact_transient, 0.44 * 0.5);
  EXPECT_LT(r.peak_force, r.contact_transient);
  std::printf("0.3 m/s: transient %.3f N, peak after it %.3f N\n", r.contact_transient,
              r.peak_force);
}

// Formula B with the paper's calibrated bond (E 300 MPa, 4.5 MPa). Our bonded chain follows
// beam statics (ElasticSlopeMatchesEulerBernoulli, and the clamped chain unit test), so its
// breakage force is the beam estimate n_w sigma pi R_b^3 / L with L the effective span
// (24.3 mm for B: the supports touch the spheres at 12.15 mm): 1.54 N for the whole ribbon.
// 15 %: large deflection lowers the peak by about 10 % below small-deflection beam statics
// (notes/bond-kernel.md).
TEST(BendTest, PeakForceFormulaBFollowsBeamEstimate) {
  const BendTestSpec s = strip(Formula::B, 1);
  const BendTestResult r = run(s);
  const double whole = r.peak_force * fullRows(Formula::B);
  BendTestSpec full = s;
  full.ribbon.width.reset();  // the formula's whole width
  const double beam = beamEstimatePeak(full, r.effective_span);
  EXPECT_NEAR(whole, beam, 0.15 * beam);
  std::printf(
      "B: %.4f N per row -> %.3f N for %d rows; beam estimate %.3f N (span %.2f mm), "
      "paper 1.06 N\n",
      r.peak_force, whole, fullRows(Formula::B), beam, 1e3 * r.effective_span);
}

// The paper's simulated B value is 1.06 N (Table 7, E 300 MPa, 4.5 MPa); its own Table 7 gives
// 0.23-0.24 N per MPa of strength while the beam relation n_w pi R_b^3 / L gives 0.33-0.34 for
// its stated B ribbon (notes/bonds-and-bend-test.md), and its A sits on that relation. Our
// bonds follow beam statics, so our B peak is expected above the paper's by the ratio of the
// beam estimate to 1.06 N: between the nominal span's (25 mm, 1.49 N, +41 %) and the span
// between the reactions' (24.2 mm, 1.55 N, +46 %), with the large-deflection softening and
// rate effects measured on A (within 3 % either way) around it: +37 % to +50 %. The deviation
// is asserted, not hidden: if the model moved towards the paper's 1.06 N, this would fail.
// Frictionless supports, as the beam relation assumes (with friction 0.5 the supports add
// their own 17 %, PeakForceFormulaA).
TEST(BendTest, PeakForceFormulaBDeviatesFromPaperAsTheBeamRelationPredicts) {
  const BendTestSpec s = frictionless(strip(Formula::B, 1));
  const BendTestResult r = run(s);
  const double whole = r.peak_force * fullRows(Formula::B);
  const double paper = paperSimulatedPeak(Formula::B);
  const double deviation = whole / paper - 1.0;
  EXPECT_GT(deviation, 0.37);
  EXPECT_LT(deviation, 0.50);
  std::printf("B: %.3f N for the whole ribbon, paper %.2f N: %+.1f %%\n", whole, paper,
              100 * deviation);
}

// The kernel bonds against the constraint bonds they replace, on one-row strips of A and B
// (the whole ribbons are in scenes/bend/bench_bend.cpp): the same law, integrated alike, so
// the peaks and elastic slopes agree within 2 % (the agreement asked of the two backends) and
// the same bonds break, in the same modes. The kernel computes the linear deformation and
// relative rotation slightly differently (a rotation vector rather than Bullet's Euler
// angles, forces at each sphere's frame origin) and breaks a bond one step earlier (before
// it acts rather than after): differences of second order in the bond's rotation and of one
// step of loading (5e-5 of the run). Both under rigid contacts: constraint bonds are solved by
// Bullet's sequential-impulse solver, which a Hertz world does not run (it refuses them).
class BackendAgreement : public ::testing::TestWithParam<Formula> {};

TEST_P(BackendAgreement, PeakSlopeAndBrokenBonds) {
  BendTestSpec s = strip(GetParam(), 1);
  s.solver.contact_model = ContactModel::Rigid;
  s.bond.backend = BondBackend::Kernel;
  const BendTestResult k = run(s);
  s.bond.backend = BondBackend::Constraint;
  const BendTestResult c = run(s);
  EXPECT_NEAR(k.peak_force, c.peak_force, 0.02 * c.peak_force);
  EXPECT_NEAR(k.elastic_slope, c.elastic_slope, 0.02 * c.elastic_slope);
  ASSERT_EQ(k.broken.size(), c.broken.size());
  ASSERT_GT(k.broken.size(), 0u);
  auto xs = [](const BendTestResult& r) {
    std::vector<double> x;
    for (const BrokenBond& b : r.broken) x.push_back(b.position.x());
    std::sort(x.begin(), x.end());
    return x;
  };
  const std::vector<double> xk = xs(k), xc = xs(c);
  int modesK[3] = {0, 0, 0}, modesC[3] = {0, 0, 0};
  for (std::size_t i = 0; i < k.broken.size(); ++i) {
    ++modesK[static_cast<int>(k.broken[i].mode)];
    ++modesC[static_cast<int>(c.broken[i].mode)];
    // Location: the same bond, i.e. within half a sphere spacing.
    EXPECT_NEAR(xk[i], xc[i], s.resolvedRibbon().sphere_radius) << "broken bond " << i;
  }
  for (int m = 0; m < 3; ++m) EXPECT_EQ(modesK[m], modesC[m]) << breakModeName(BreakMode(m));
  std::printf("%s: kernel peak %.4f N, slope %.2f N/m; constraint %.4f N, %.2f N/m; %zu broken\n",
              formulaName(GetParam()), k.peak_force, k.elastic_slope, c.peak_force, c.elastic_slope,
              k.broken.size());
}

INSTANTIATE_TEST_SUITE_P(Formulas, BackendAgreement, ::testing::Values(Formula::A, Formula::B),
                         [](const auto& p) { return std::string(formulaName(p.param)); });

}  // namespace
}  // namespace rm

namespace rm {
namespace {

// Same spec and seed: the same force curve to the last bit (a fresh world each run).
TEST(BendTest, SameSeedSameCurve) {
  BendTestSpec s = strip(Formula::A, 2);
  s.bond.strength_cov = 0.25;
  s.max_displacement = 0.2e-3;
  const BendTestResult a = run(s), b = run(s);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  ASSERT_GT(a.samples.size(), 10u);
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].force, b.samples[i].force) << "sample " << i;
  }
}

// contact.model and solver.threads parse and are refused naming the key; the automatic step is
// the factor of the governing limit (the bond's for A and B under both laws; the Rayleigh
// time step under Hertz once the bond is soft enough), and the summary carries both limits.
TEST(BendTest, ContactModelKeysAndStepLimits) {
  testing::expectContactSolverKeys<BendTestSpec>();
  for (ContactModel m : {ContactModel::Hertz, ContactModel::Rigid}) {
    for (Formula f : {Formula::A, Formula::B}) {
      BendTestSpec s;
      s.formula = f;
      s.solver.contact_model = m;
      const TimeStepLimits l = s.stepLimits();
      // A: 12.0 us against 19.5 us; B: 3.55 us against 12.9 us.
      EXPECT_NEAR(l.bond, f == Formula::A ? 12.0e-6 : 3.55e-6, 0.01e-6);
      EXPECT_NEAR(l.rayleigh, f == Formula::A ? 19.49e-6 : 12.89e-6, 0.01e-6);
      EXPECT_STREQ(l.governingName(), "bond");
      EXPECT_DOUBLE_EQ(s.timeStep(), s.time_step_factor * l.bond);
      BendTestResult r;
      r.threads = 2;
      testing::expectSolverSummary(bendTestSummaryJson(s, r), m, 2, l);
    }
  }
  // A bond 60 times softer (1 MPa): sqrt(m / k_n) is 93 us, so the Rayleigh time step governs
  // with Hertz contacts and only the bond's with rigid ones.
  BendTestSpec soft;
  soft.bond_overrides.youngs_modulus = 1e6;
  const TimeStepLimits hertz = soft.stepLimits();
  EXPECT_GT(hertz.bond, hertz.rayleigh);
  EXPECT_STREQ(hertz.governingName(), "rayleigh");
  EXPECT_DOUBLE_EQ(soft.timeStep(), soft.time_step_factor * hertz.rayleigh);
  soft.solver.contact_model = ContactModel::Rigid;
  EXPECT_STREQ(soft.stepLimits().governingName(), "bond");
  EXPECT_DOUBLE_EQ(soft.timeStep(), soft.time_step_factor * hertz.bond);
  // Sub-cycled bonds: the world step is the bond step times bond.substeps, and it is the one
  // the Rayleigh limit bounds.
  soft.solver.contact_model = ContactModel::Hertz;
  soft.bond.substeps = 4;
  EXPECT_DOUBLE_EQ(soft.contactTimeStep(), soft.time_step_factor * hertz.rayleigh);
  // Constraint bonds need Bullet's solver: refused under Hertz, naming both keys.
  BendTestSpec constraint;
  constraint.bond.backend = BondBackend::Constraint;
  try {
    constraint.validate();
    ADD_FAILURE() << "constraint bonds accepted under Hertz contacts";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bond.backend, contact.model"), std::string::npos)
        << e.what();
  }
  constraint.solver.contact_model = ContactModel::Rigid;
  EXPECT_NO_THROW(constraint.validate());
}

}  // namespace
}  // namespace rm
