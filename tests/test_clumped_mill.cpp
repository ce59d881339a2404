// The clumped-mill scene: determinism, health in kept mode, and the DEM's first impacts against
// the independent kinematic computation of the same set-up.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "clumped_mill/clumped_mill.hpp"
#include "clumped_mill/clumped_mill_report.hpp"
#include "clumped_mill/kinematic_first_impact.hpp"
#include "engine/body_state.hpp"
#include "world_health.hpp"

namespace rm {
namespace {

ClumpedMillSpec smallSpec(int ribbons) {
  ClumpedMillSpec s;
  s.feeder.ribbon_count = ribbons;
  return s;
}

RunOptions quiet() {
  RunOptions o;
  o.progress = false;
  return o;
}

TEST(ClumpedMill, SameSeedGivesIdenticalImpactsCsv) {
  ClumpedMillSpec spec = smallSpec(12);
  spec.seed = 7;
  const std::string a = impactsCsv(runClumpedMill(spec, quiet()).impacts);
  const std::string b = impactsCsv(runClumpedMill(spec, quiet()).impacts);
  EXPECT_EQ(a, b);
  spec.seed = 8;
  EXPECT_NE(impactsCsv(runClumpedMill(spec, quiet()).impacts), a);
}

TEST(ClumpedMill, KeptModeStaysFiniteAndInsideTheMill) {
  // Ribbons fed fast, so several lie in the trough together while the bars push them.
  ClumpedMillSpec spec = smallSpec(5);
  spec.mode = ImpactMode::Kept;
  spec.feeder.interval = 0.25;
  spec.min_duration = 1.8;
  ClumpedMillScene scene(spec);
  const double R = spec.mill.troughRadius();
  const double L = spec.mill.length();
  const Eigen::Vector3d lo(-0.5 * L, -R, -R), hi(0.5 * L, R, 2 * R + 0.5);
  while (!scene.done()) {
    scene.step();
    if (scene.steps() % 500 == 0) {
      ASSERT_TRUE(testing::worldHealthy(scene.world(), lo, hi)) << "t = " << scene.time();
    }
  }
  EXPECT_EQ(scene.status(), RunStatus::Finished) << scene.statusMessage();
  EXPECT_EQ(scene.liveRibbons(), 5);  // kept: all still in the mill
  for (const auto& r : scene.impacts()) EXPECT_TRUE(r.hit) << "ribbon " << r.ribbon;
  EXPECT_TRUE(testing::worldHealthy(scene.world(), lo, hi));
}

TEST(ClumpedMill, FirstImpactModeRemovesEachRibbonAtItsFirstImpact) {
  ClumpedMillSpec spec = smallSpec(5);
  ClumpedMillScene scene(spec);
  int maxLive = 0;
  while (!scene.done()) {
    scene.skipIdleTime();
    scene.step();
    maxLive = std::max(maxLive, scene.liveRibbons());
  }
  EXPECT_EQ(scene.liveRibbons(), 0);
  EXPECT_EQ(maxLive, 1);  // falls last ~0.15 s, releases are >= 0.7 s apart
  EXPECT_EQ(summarize(scene.impacts()).n_hit, 5);
}

// Until its first contact a ribbon falls freely and the bars are kinematic, so the DEM's first
// impacts must be the kinematic ones: same partner and zone ribbon by ribbon (a ribbon that
// grazes a bar within one time step of missing it may differ, so the split is compared within
// its binomial error), and the same speed within 1 % (the DEM records the velocity at the
// start of the contact step, at most g dt = 1e-3 m/s from the exact one).
struct ReleaseCase {
  const char* name;
  ReleasePosition position;
  ReleaseOrientation orientation;
  int spheres_long;
  double rpm;
};

class DemVersusKinematics : public ::testing::TestWithParam<ReleaseCase> {};

TEST_P(DemVersusKinematics, SameFirstImpacts) {
  const ReleaseCase& s = GetParam();
  ClumpedMillSpec spec = smallSpec(60);
  spec.feeder.position = s.position;
  spec.feeder.orientation = s.orientation;
  spec.ribbon.length = s.spheres_long * spec.resolvedRibbon().sphereDiameter();
  spec.mill.speed_rpm = s.rpm;
  spec.seed = 2024;
  ClumpedMillScene scene(spec);
  while (!scene.done()) {
    scene.skipIdleTime();
    scene.step();
  }
  ASSERT_EQ(scene.status(), RunStatus::Finished) << scene.statusMessage();
  KinematicOptions ko;
  const auto kin = kinematicFirstImpacts(spec.mill, spec.resolvedRibbon(), scene.releases(), ko);
  const auto& dem = scene.impacts();
  ASSERT_EQ(kin.size(), dem.size());
  int sameZone = 0, demTop = 0, kinTop = 0;
  for (std::size_t i = 0; i < dem.size(); ++i) {
    ASSERT_TRUE(dem[i].hit && kin[i].hit) << "ribbon " << i;
    demTop += dem[i].zone == Zone::Top;
    kinTop += kin[i].zone == Zone::Top;
    if (dem[i].zone != kin[i].zone || dem[i].partner != kin[i].partner) continue;
    ++sameZone;
    EXPECT_NEAR(dem[i].speed, kin[i].speed, 0.01 * kin[i].speed) << "ribbon " << i;
    EXPECT_NEAR(dem[i].time, kin[i].time, 2 * spec.solver.time_step) << "ribbon " << i;
  }
  const double n = static_cast<double>(dem.size());
  const double p = kinTop / n;
  EXPECT_LE(std::abs(demTop - kinTop) / n, 2.0 * std::sqrt(p * (1 - p) / n) + 1.0 / n);
  EXPECT_GE(sameZone, static_cast<int>(0.95 * n));
}

INSTANTIATE_TEST_SUITE_P(
    ReleaseModes, DemVersusKinematics,
    ::testing::Values(ReleaseCase{"centre_random_50mm_50rpm", ReleasePosition::Centre,
                                  ReleaseOrientation::RandomYaw, 28, 50},
                      ReleaseCase{"centre_along_100mm_65rpm", ReleasePosition::Centre,
                                  ReleaseOrientation::WidthAlongAxis, 56, 65},
                      ReleaseCase{"spread_across_50mm_65rpm", ReleasePosition::Spread,
                                  ReleaseOrientation::WidthAcrossAxis, 28, 65}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace rm

namespace rm {
namespace {

// The direct per-sphere clump contacts (clump_collision.cpp) against Bullet's generic compound
// algorithm. Both give one manifold per touching sphere with the same contact points; only the
// order of the manifolds, and so of the sequential-impulse sweep, differs. So:
// - in a kept-mode run of full ribbons the first impacts are the same (time, partner, zone,
//   speed; the reported point may be another sphere of a row that touches at once);
// - a one-sphere clump, where there is a single manifold per pair and so no ordering, follows
//   the same trajectory to round-off for 50 ms after hitting a bar and after hitting the trough.
std::string impactsWithoutPoints(const std::vector<FirstImpact>& impacts) {
  std::string out;
  for (const auto& r : impacts) {
    out += std::to_string(r.hit) + " " + std::to_string(r.time) + " " + partnerName(r.partner) +
           " " + zoneName(r.zone) + " " + std::to_string(r.speed) + "\n";
  }
  return out;
}

TEST(ClumpedMill, DirectClumpContactsMatchBulletsCompoundAlgorithm) {
  ClumpedMillSpec spec;
  spec.feeder.ribbon_count = 3;
  spec.feeder.interval = 0.3;
  spec.mode = ImpactMode::Kept;
  std::vector<std::string> runs;
  for (bool direct : {true, false}) {
    spec.solver.direct_clump_contacts = direct;
    runs.push_back(impactsWithoutPoints(runClumpedMill(spec, quiet()).impacts));
  }
  EXPECT_EQ(runs[0], runs[1]);

  std::set<Partner> seen;
  for (std::uint64_t seed = 1; seed < 40 && seen.size() < 2; ++seed) {
    ClumpedMillSpec one;
    one.ribbon.width = one.ribbon.length = one.resolvedRibbon().sphereDiameter();  // one sphere
    one.feeder.ribbon_count = 1;
    one.mode = ImpactMode::Kept;
    one.min_duration = 3.0;  // keep stepping after the first impact
    one.seed = seed;
    std::vector<Eigen::Vector3d> x, v;
    Partner partner = Partner::None;
    double speed = 0;
    for (bool direct : {true, false}) {
      one.solver.direct_clump_contacts = direct;
      ClumpedMillScene scene(one);
      auto followed = [&scene] {
        return !scene.impacts().empty() && scene.impacts()[0].hit &&
               scene.time() >= scene.impacts()[0].time + 0.05;
      };
      while (!followed() && !scene.done()) scene.step();
      ASSERT_TRUE(followed()) << scene.statusMessage();
      partner = scene.impacts()[0].partner;
      speed = scene.impacts()[0].speed;
      const BodyState b = bodyState(scene.live()[0].body);
      x.emplace_back(b.pose.translation().x(), b.pose.translation().y(), b.pose.translation().z());
      v.emplace_back(b.velocity.x(), b.velocity.y(), b.velocity.z());
    }
    if (seen.count(partner)) continue;
    seen.insert(partner);
    EXPECT_LT((x[0] - x[1]).norm(), 1e-12) << partnerName(partner) << " seed " << seed;
    EXPECT_LT((v[0] - v[1]).norm(), 1e-9 * speed) << partnerName(partner) << " seed " << seed;
  }
  EXPECT_TRUE(seen.count(Partner::Bar) && seen.count(Partner::Trough));
}

}  // namespace
}  // namespace rm
