// The bonded mill's bar forces before they are trusted (the stress of Eq. 1 is a force over a
// contact area), and the scene beside the paper's Table 8.
//
// One small ribbon (98 A spheres) falls 2 mm onto the top of bar 0 (the bar is placed to be
// under it when it lands), so its first shearing event is one impact of a known kind.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "bonded_mill/bonded_mill.hpp"
#include "bonded_mill/bonded_mill_report.hpp"

namespace rm {
namespace {

BondedMillSpec dropOnBar(ContactModel model, double factor) {
  BondedMillSpec s;
  s.formula = Formula::A;
  s.ribbon.width = 12.6e-3;
  s.ribbon.length = 25.2e-3;
  s.release.ribbon_count = 1;
  s.release.tilt_deg = 30;
  s.solver.contact_model = model;
  s.time_step_factor = factor;
  // From rest, 2 mm above the mill top and 5 mm above bar 0's top at 90 deg, the ribbon's
  // lowest sphere lands after ~0.032 s; at 50 rpm the bar turns 9.6 deg meanwhile.
  s.mill.initial_phase_deg = 90.0 - 9.6;
  s.release.draws = ReleaseDrawSpec::none();  // this one impact
  s.duration = 0.06;
  return s;
}

struct FirstEvent {
  double max_force = 0;   // N
  double max_stress = 0;  // Pa
  double duration = 0;    // s
};

// The scene as the executable runs it, without progress lines or a Ctrl-C handler.
BondedMillResult runQuietly(const BondedMillSpec& s) {
  BondedMillRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  return runBondedMill(s, o);
}

FirstEvent firstEvent(const BondedMillSpec& s) {
  const BondedMillResult r = runQuietly(s);
  EXPECT_EQ(r.status, RunStatus::Finished) << r.message;
  const ShearEvent* first = nullptr;
  for (const ShearEvent& e : r.events) {
    if (first == nullptr || e.start < first->start) first = &e;
  }
  EXPECT_NE(first, nullptr) << "the ribbon never touched a bar";
  if (first == nullptr) return {};
  return {first->max_force, first->max_stress, first->duration};
}

// Hertz bar contacts: the impact lasts tens of steps (soft_contacts.hpp: ~58 us for one A
// sphere at 2 m/s), so its peak is sampled to within (pi / n)^2 / 8 < 1 % for n >= 12 steps
// per contact, and the ribbon's bond dynamics converge as O(dt). Halving the time step twice
// must leave the peak force and stress within 10 % and the duration within 10 % + 2 steps.
TEST(BondedMillPaper, HertzBarForceConvergesWithTimeStep) {
  const FirstEvent a = firstEvent(dropOnBar(ContactModel::Hertz, 0.4));
  const FirstEvent b = firstEvent(dropOnBar(ContactModel::Hertz, 0.2));
  const FirstEvent c = firstEvent(dropOnBar(ContactModel::Hertz, 0.1));
  const double dt = dropOnBar(ContactModel::Hertz, 0.4).timeStep();
  for (const FirstEvent* e : {&a, &b, &c}) {
    std::printf("hertz: peak %.3f N, %.1f kPa, %.1f us\n", e->max_force, 1e-3 * e->max_stress,
                1e6 * e->duration);
  }
  for (const FirstEvent* e : {&a, &b}) {
    EXPECT_NEAR(e->max_force, c.max_force, 0.1 * c.max_force);
    EXPECT_NEAR(e->max_stress, c.max_stress, 0.1 * c.max_stress);
    EXPECT_NEAR(e->duration, c.duration, 0.1 * c.duration + 2 * dt);
  }
  EXPECT_GT(c.duration, 10 * dt) << "a Hertz impact should span many steps";
}

// Rigid (Bullet) bar contacts: an impact is one impulse over a step or two, so its "force"
// impulse / dt grows as the step shrinks. The same impact at a quarter of the step must show
// a peak at least twice as large (4x if the impulse stays in one step); this is why the scene
// defaults to Hertz contacts and why rigid stresses are not compared with Table 8.
TEST(BondedMillPaper, RigidBarForceGrowsAsTheStepShrinks) {
  const FirstEvent a = firstEvent(dropOnBar(ContactModel::Rigid, 0.4));
  const FirstEvent c = firstEvent(dropOnBar(ContactModel::Rigid, 0.1));
  std::printf("rigid: peak %.3f N at factor 0.4, %.3f N at 0.1\n", a.max_force, c.max_force);
  EXPECT_GT(c.max_force, 2.0 * a.max_force);
}

// Where we differ from Table 8, asserted (docs/validation/bonded_mill.md): the validation band is a
// factor of two about the paper's means; with Hertz bar contacts our events are mostly impacts of a
// ribbon on a passing bar, harder and far shorter than the paper's sustained shear, so case 1 lies
// outside that band on the far side in all three columns. Reduced case 1 (two ribbons, 0.6 s
// after the second). Should this test fail, the model has moved towards the paper, and the
// comparison in docs/validation/bonded_mill.md must be redone.
TEST(BondedMillPaper, CaseOneDeviatesFromTableEightAsDocumented) {
  BondedMillSpec s;  // A, 50 mm, 50 rpm
  s.release.ribbon_count = 2;
  s.duration = 0.6;
  const BondedMillResult r = runQuietly(s);
  ASSERT_EQ(r.status, RunStatus::Finished) << r.message;
  const std::optional<MillCondition> paper = paperTable8Row(s);
  ASSERT_TRUE(paper.has_value()) << conditionName(s);
  std::printf(
      "reduced case 1: %d events, max %.1f kPa (paper %.1f), average %.1f (%.1f), "
      "t_shear %.4f s (%.2f)\n",
      r.stats.events, 1e-3 * r.stats.max_stress, 1e-3 * paper->max_stress,
      1e-3 * r.stats.average_stress, 1e-3 * paper->avg_stress, r.stats.t_shear, paper->t_shear);
  ASSERT_GT(r.stats.events, 0);
  EXPECT_GT(r.stats.max_stress, 2 * paper->max_stress);
  EXPECT_GT(r.stats.average_stress, 2 * paper->avg_stress);
  EXPECT_LT(r.stats.t_shear, 0.5 * paper->t_shear);
}

}  // namespace
}  // namespace rm
