// Scene 1 against the paper (section 3.1, Figs 9-10), averaged over its 8 cases
// (formula A/B x 50/100 mm x 50/65 rpm):
//   about 30 % of ribbons first hit at the top (band: 30 +- 10 points), 100 mm ribbons more
//   often than 50 mm ones, mean top impact speed 2.54 m/s (+- 0.3), mean bottom impact speed
//   about 4 m/s.
// The bottom speed is held against free fall, not against the paper: a ribbon that meets
// nothing on the way down reaches the trough at sqrt(v0^2 + 2 g dh). From a release just above
// the bars (the one that gives the paper's top speed) that is 3.68 m/s, so the paper's 4 m/s is
// an asserted deviation (docs/validation/clumped_mill.md).
// The paper's own scatter sets these bands: each of its cases had 50 ribbons, a binomial
// standard error of 6-7 points on a 30 % split, and its text gives the average only.
//
// The default release (over the centre, random heading) runs through the DEM with 100 ribbons
// per case (800 in all: standard error 1.6 points on the average). The paper does not say
// where or how the ribbons were released, so every release mode is also run, with more
// ribbons, through the kinematic first-impact computation (which test_clumped_mill.cpp shows
// gives the DEM's first impacts ribbon by ribbon). A mode whose honest split is outside the
// paper's band asserts what the kinematics give and is reported as a deviation
// (docs/validation/clumped_mill.md).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "clumped_mill/clumped_mill.hpp"
#include "core/paper_reference.hpp"

namespace rm {
namespace {

struct CaseResult {
  Formula formula;
  int spheres_long;
  double rpm;
  ClumpedMillSummary summary;
  ClumpedMillSpec spec;
  std::vector<FirstImpact> impacts;
};

std::vector<CaseResult> runEightCases(ImpactMode mode, ReleasePosition position,
                                      ReleaseOrientation orientation, int ribbons) {
  std::vector<CaseResult> out;
  std::uint64_t seed = 100;
  for (Formula f : {Formula::A, Formula::B}) {
    for (int n : {28, 56}) {
      for (double rpm : {50.0, 65.0}) {
        ClumpedMillSpec spec;
        spec.formula = f;
        spec.ribbon.length = n * spec.resolvedRibbon().sphereDiameter();
        spec.mill.speed_rpm = rpm;
        spec.feeder.ribbon_count = ribbons;
        spec.feeder.position = position;
        spec.feeder.orientation = orientation;
        spec.mode = mode;
        spec.seed = seed++;
        RunOptions o;
        o.progress = false;
        const auto r = runClumpedMill(spec, o);
        EXPECT_EQ(r.status, RunStatus::Finished) << r.message;
        EXPECT_EQ(r.summary.n_missed, 0);
        out.push_back({f, n, rpm, r.summary, spec, r.impacts});
      }
    }
  }
  return out;
}

struct Averages {
  double top = 0, top50 = 0, top100 = 0, topSpeed = 0, bottomSpeed = 0, se = 0;
};

Averages average(const std::vector<CaseResult>& cases, const char* label) {
  Averages a;
  int n50 = 0, n100 = 0, hit50 = 0, hit100 = 0, hits = 0, tops = 0;
  std::printf("%-28s case              top %%   top m/s  bottom m/s\n", label);
  for (const auto& c : cases) {
    const auto& s = c.summary;
    std::printf("%-28s %s %3d mm %2.0f rpm   %5.1f    %.3f    %.3f\n", "", formulaName(c.formula),
                c.spheres_long == 28 ? 50 : 100, c.rpm, 100 * s.top_fraction, s.mean_top_speed,
                s.mean_bottom_speed);
    a.top += s.top_fraction / cases.size();
    a.topSpeed += s.mean_top_speed / cases.size();
    a.bottomSpeed += s.mean_bottom_speed / cases.size();
    (c.spheres_long == 28 ? n50 : n100) += s.n_top;
    (c.spheres_long == 28 ? hit50 : hit100) += s.n_hit;
    hits += s.n_hit;
    tops += s.n_top;
  }
  a.top50 = static_cast<double>(n50) / hit50;
  a.top100 = static_cast<double>(n100) / hit100;
  const double p = static_cast<double>(tops) / hits;
  a.se = std::sqrt(p * (1 - p) / hits);
  std::printf("%-28s average            %5.1f    %.3f    %.3f   (50 mm %.1f %%, 100 mm %.1f %%)\n",
              "", 100 * a.top, a.topSpeed, a.bottomSpeed, 100 * a.top50, 100 * a.top100);
  return a;
}

void expectSpeedsAndLengthTrend(const Averages& a) {
  const PaperFirstImpacts& paper = paperFirstImpacts();  // data/paper
  EXPECT_NEAR(a.topSpeed, paper.mean_top_speed, 0.3);
  // Deviation from the paper's "about 4 m/s": free fall from just above the bars to the
  // trough bottom (2R + 1 mm = 0.371 m at 2.5 m/s) gives 3.68 m/s, and bottom impacts on a
  // bar below the axis are slower still. The paper's 2.54 m/s top speed and 4 m/s bottom
  // speed cannot both come from one release height.
  const double freeFallToBottom = std::sqrt(2.5 * 2.5 + 2 * 9.81 * 0.371);
  EXPECT_LT(a.bottomSpeed, freeFallToBottom + 2 * 9.81 * 1e-4);
  EXPECT_LT(a.bottomSpeed, paper.mean_bottom_speed - 0.25);
  // 100 mm ribbons hit at the top more often: they spend longer crossing the bars' sweep.
  EXPECT_GT(a.top100 - a.top50, 2.0 * std::sqrt(2.0) * a.se);
}

// Every trough impact of a DEM run against free fall from its release: the ribbon falls
// without turning, so its lowest point drops from the release height to the recorded contact
// point, and speed = sqrt(v0^2 + 2 g dh). The recorded speed is the centre-of-mass speed
// before the step whose solver applied the first contact impulse, so it lags the speed at
// touching by at most one step of gravity (g dt); the symplectic Euler update adds under
// g dt / 2. Tolerance 2 g dt (2e-3 m/s at dt 1e-4 s).
void expectTroughImpactsAreFreeFall(const std::vector<CaseResult>& cases) {
  const double g = 9.81;
  int checked = 0;
  for (const auto& c : cases) {
    const std::vector<RibbonRelease> releases =
        planReleases(c.spec.feeder, c.spec.mill, c.spec.resolvedRibbon(), c.spec.seed);
    const double dt = c.spec.solver.time_step;
    for (const FirstImpact& im : c.impacts) {
      if (!im.hit || im.partner != Partner::Trough) continue;
      const RibbonRelease& rel = releases.at(im.ribbon);
      const double lowest =
          rel.centre.z() - 0.5 * c.spec.resolvedRibbon().gridLength();  // vertical ribbon
      const double v0 = rel.velocity.norm();
      const double expected = std::sqrt(v0 * v0 + 2 * g * (lowest - im.point.z()));
      EXPECT_NEAR(im.speed, expected, 2 * g * dt) << formulaName(c.formula) << " " << c.spheres_long
                                                  << " x " << c.rpm << " rpm, ribbon " << im.ribbon;
      ++checked;
    }
  }
  // The default release puts about three quarters of the ribbons on the trough.
  EXPECT_GT(checked, static_cast<int>(0.5 * cases.size() * cases.front().spec.feeder.ribbon_count));
}

TEST(ClumpedMillPaper, DefaultReleaseThroughTheDemMatchesThePaper) {
  const auto cases = runEightCases(ImpactMode::FirstImpact, ReleasePosition::Centre,
                                   ReleaseOrientation::RandomYaw, 100);
  const Averages a = average(cases, "DEM centre random_yaw");
  EXPECT_NEAR(a.top, paperFirstImpacts().top_fraction, 0.10);
  expectSpeedsAndLengthTrend(a);
  expectTroughImpactsAreFreeFall(cases);
}

struct Mode {
  const char* name;
  ReleasePosition position;
  ReleaseOrientation orientation;
  bool inPaperBand;  // what the kinematics give (docs/validation/clumped_mill.md)
};

class ReleaseModesAgainstPaper : public ::testing::TestWithParam<Mode> {};

TEST_P(ReleaseModesAgainstPaper, KinematicSplitAndSpeeds) {
  const Mode& m = GetParam();
  const auto cases = runEightCases(ImpactMode::Kinematic, m.position, m.orientation, 500);
  const Averages a = average(cases, m.name);
  expectSpeedsAndLengthTrend(a);
  if (m.inPaperBand) {
    EXPECT_NEAR(a.top, paperFirstImpacts().top_fraction, 0.10);
  } else {
    // Deviation: ribbons falling edge-on to the bars over the axis are hit at the top about
    // 20 % of the time, a third less than the paper's 30 %.
    EXPECT_LT(a.top, paperFirstImpacts().top_fraction - 5 * a.se);
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, ReleaseModesAgainstPaper,
                         ::testing::Values(Mode{"centre_width_along_axis", ReleasePosition::Centre,
                                                ReleaseOrientation::WidthAlongAxis, false},
                                           Mode{"centre_width_across_axis", ReleasePosition::Centre,
                                                ReleaseOrientation::WidthAcrossAxis, true},
                                           Mode{"centre_random_yaw", ReleasePosition::Centre,
                                                ReleaseOrientation::RandomYaw, true},
                                           Mode{"spread_width_along_axis", ReleasePosition::Spread,
                                                ReleaseOrientation::WidthAlongAxis, true},
                                           Mode{"spread_width_across_axis", ReleasePosition::Spread,
                                                ReleaseOrientation::WidthAcrossAxis, true},
                                           Mode{"spread_random_yaw", ReleasePosition::Spread,
                                                ReleaseOrientation::RandomYaw, true}),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace rm
