// The bonded mill (Scene 3) on reduced cases: the release rule, mass conservation in every
// fragment and trough exit, determinism, health, and the event record's consistency with the
// per-step bar record. The paper comparison is test_bonded_mill_paper.cpp.
//
// Reduced for CI: small ribbons (A spheres, 7 x 14 = 98 spheres, 12.6 x 25.2 mm) thrown in
// at 2.5 m/s (the clumped feeder's speed; the full case releases them at rest) and short
// runs; the scene code is the same as the full case's.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bonded_mill/bonded_mill.hpp"
#include "bonded_mill/bonded_mill_report.hpp"
#include "contact_solver_keys.hpp"
#include "core/stats.hpp"
#include "engine/world_health.hpp"
#include "pipeline/stage_data.hpp"
#include "scratch_dir.hpp"

namespace rm {
namespace {

BondedMillSpec small(int ribbons, double duration) {
  BondedMillSpec s;
  s.formula = Formula::A;
  s.ribbon.width = 12.6e-3;
  s.ribbon.length = 25.2e-3;
  s.release.ribbon_count = ribbons;
  s.release.initial_speed = 2.5;
  // Bar 0 passes the bottom of the trough (-90 deg) 0.12 s in, as the first ribbon lands
  // there (50 rpm: 36 deg in 0.12 s): the short runs see a bar sweep a ribbon.
  s.mill.initial_phase_deg = -126.0;
  s.release.draws = ReleaseDrawSpec::none();  // the paper's one set-up: this phase, no waits
  s.duration = duration;
  return s;
}

BondedMillResult run(const BondedMillSpec& s) {
  BondedMillRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  BondedMillResult r = runBondedMill(s, o);
  EXPECT_EQ(r.status, RunStatus::Finished) << r.message;
  return r;
}

// Each ribbon is let go only once every sphere of the one before is release.spacing below the
// new ribbon's lowest point (the paper's boxes, Fig. 7), and at rest.
TEST(BondedMill, ReleasesOneAtATimeBelowTheRest) {
  BondedMillSpec s = small(3, 0.01);
  BondedMillScene scene(s);
  const double releaseLowest = s.mill.troughRadius() + s.release.clearance;
  int seen = 0;
  while (!scene.done()) {
    scene.step();
    if (scene.releasedCount() > seen) {
      const int k = scene.releasedCount() - 1;
      // The new ribbon: lowest sphere surface at the release height, at rest.
      double lo = 1e9;
      for (int i = 0; i < scene.ribbon(k).sphereCount(); ++i) {
        lo = std::min(lo, scene.ribbon(k).position(i).z());
      }
      // It has taken one step already, at the release speed (gravity: g dt^2 ~ 1e-10 m).
      EXPECT_NEAR(lo - s.resolvedRibbon().sphere_radius,
                  releaseLowest - s.release.initial_speed * scene.dt(), 1e-8);
      if (k > 0) {
        double top = -1e9;
        for (int i = 0; i < scene.ribbon(k - 1).sphereCount(); ++i) {
          top = std::max(top, scene.ribbon(k - 1).position(i).z());
        }
        // The previous ribbon was below the new one's lowest point by the spacing when it was
        // let go (one step of fall since, at most 3 m/s * dt).
        EXPECT_LT(top + s.resolvedRibbon().sphere_radius,
                  releaseLowest - s.release.spacing + 3.0 * scene.dt());
        EXPECT_GT(scene.releaseTime(k), scene.releaseTime(k - 1));
      }
      seen = scene.releasedCount();
    }
  }
  EXPECT_EQ(seen, 3);
  EXPECT_EQ(scene.status(), RunStatus::Finished);
  // It ran `duration` past the last release.
  EXPECT_NEAR(scene.time() - scene.lastReleaseTime(), s.duration, 1.5 * scene.dt());
}

// The seed draws each release within its bands (release.draws): the rotor's phase over one bar
// pitch, each later ribbon's wait over jitter bar-passing intervals, its offsets and tilt; the
// same seed the same draws, and ribbon k's draws do not depend on how many ribbons there are.
TEST(BondedMill, SeedDrawsTheReleaseWithinItsBands) {
  BondedMillSpec s;  // the defaults: every draw on
  const ReleaseDrawSpec& d = s.release.draws;
  ASSERT_TRUE(d.phase);
  const double pitch = 360.0 / s.mill.bar_count, interval = s.mill.barPassInterval();
  std::vector<double> phases;
  std::set<double> distinct;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    s.seed = seed;
    const double phase = s.drawnInitialPhaseDeg();
    EXPECT_GE(phase, s.mill.initial_phase_deg);
    EXPECT_LT(phase, s.mill.initial_phase_deg + pitch);
    phases.push_back(phase - s.mill.initial_phase_deg);
    distinct.insert(phase);
    EXPECT_EQ(s.drawRelease(0).delay, 0.0) << "the first release waits for nothing";
    for (int k = 0; k < 8; ++k) {
      const ReleaseDraw r = s.drawRelease(k);
      if (k > 0) {
        EXPECT_GE(r.delay, 0.0);
        EXPECT_LT(r.delay, d.jitter * interval);
      }
      EXPECT_LE(std::fabs(r.offset_across), d.offset_across);
      EXPECT_LE(std::fabs(r.offset_along), d.offset_along);
      EXPECT_LE(std::fabs(r.tilt_deg - s.release.tilt_deg), d.tilt_band_deg);
      const ReleaseDraw again = s.drawRelease(k);
      EXPECT_EQ(again.delay, r.delay);
      EXPECT_EQ(again.tilt_deg, r.tilt_deg);
    }
  }
  EXPECT_EQ(distinct.size(), 60u);
  // Uniform over the pitch: the mean of 60 draws is within 4 standard errors of pitch / 2
  // (SE = pitch / sqrt(12 * 60) = 3.4 deg).
  EXPECT_NEAR(mean(phases), 0.5 * pitch, 4 * pitch / std::sqrt(12.0 * 60));
  // No draws: the paper's set-up.
  s.release.draws = ReleaseDrawSpec::none();
  EXPECT_EQ(s.drawnInitialPhaseDeg(), s.mill.initial_phase_deg);
  const ReleaseDraw none = s.drawRelease(3);
  EXPECT_EQ(none.delay, 0.0);
  EXPECT_EQ(none.offset_across, 0.0);
  EXPECT_EQ(none.tilt_deg, s.release.tilt_deg);
}

// A later ribbon goes its drawn wait after it became due (the one before release.spacing
// below it), at its drawn offset; the rotor turns from the drawn phase.
TEST(BondedMill, ReleaseWaitsItsDrawAndGoesWhereDrawn) {
  BondedMillSpec s = small(2, 0.001);
  s.seed = 11;
  s.release.draws = ReleaseDrawSpec{};
  s.release.draws.jitter = 0.5;
  BondedMillScene scene(s);
  EXPECT_EQ(scene.initialPhaseDeg(), s.drawnInitialPhaseDeg());
  EXPECT_NE(scene.initialPhaseDeg(), s.mill.initial_phase_deg);
  const double lowest = s.releaseLowest();
  double due = -1;
  bool checkedPose = false;
  while (!scene.done()) {
    if (scene.releasedCount() == 1 && due < 0) {
      double top = -1e9;
      const BondedRibbon& r0 = scene.ribbon(0);
      for (int i = 0; i < r0.sphereCount(); ++i) top = std::max(top, r0.position(i).z());
      if (top + r0.spec().sphere_radius <= lowest - s.release.spacing) due = scene.time();
    }
    scene.step();
    if (!checkedPose && scene.releasedCount() == 1) {
      // One step after the release: the centre is where it was drawn (x, y), to the step's
      // drift (the ribbon falls straight down).
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      const BondedRibbon& r0 = scene.ribbon(0);
      for (int i = 0; i < r0.sphereCount(); ++i) c += r0.position(i);
      c /= r0.sphereCount();
      const ReleaseDraw d0 = s.drawRelease(0);
      EXPECT_NEAR(c.x(), d0.offset_along, 1e-6);
      EXPECT_NEAR(c.y(), d0.offset_across, 1e-6);
      EXPECT_NE(d0.offset_across, 0.0);
      checkedPose = true;
    }
  }
  ASSERT_EQ(scene.releasedCount(), 2);
  ASSERT_GT(due, 0);
  const double delay = s.drawRelease(1).delay;
  EXPECT_GT(delay, 0.0);
  EXPECT_NEAR(scene.releaseTime(1), due + delay, scene.dt());
}

// Every sphere made is in exactly one fragment, whatever broke; the fragments' masses add up
// to the ribbons' (sphere counts exactly, masses to rounding). The run must also stay healthy
// (the scene's own check ends it as unstable otherwise) and hit the bars.
// Two ribbons for 0.15 s after the second's release: both reach the bars and the trough.
const BondedMillSpec& twoRibbons() {
  static const BondedMillSpec s = small(2, 0.15);
  return s;
}
const BondedMillResult& twoRibbonsRun() {
  static const BondedMillResult r = run(twoRibbons());
  return r;
}

TEST(BondedMill, MassConservedInFragmentsAndHealthy) {
  const BondedMillSpec& s = twoRibbons();
  const BondedMillResult& r = twoRibbonsRun();
  int spheres = 0;
  std::set<std::pair<int, int>> seen;
  for (const RibbonFragment& f : r.fragments) {
    spheres += f.spheres;
    for (int id : f.sphere_ids) EXPECT_TRUE(seen.insert({f.ribbon, id}).second);
    EXPECT_GE(f.sieve_size, 2 * s.resolvedRibbon().sphere_radius * (1 - 1e-6));
    EXPECT_DOUBLE_EQ(f.mass, f.spheres * s.resolvedRibbon().sphereMass());
  }
  EXPECT_EQ(spheres, 2 * s.resolvedRibbon().sphereCount());
  EXPECT_NEAR(r.fragment_mass, r.total_mass, 1e-12 * r.total_mass);
  EXPECT_GT(r.events.size(), 0u) << "no ribbon touched a bar";
}

// The same seed gives the same run, step for step: events and fragments identical.
TEST(BondedMill, SameSeedSameRun) {
  BondedMillSpec s = twoRibbons();
  s.duration = 0.05;
  s.bond.strength_cov = 0.2;
  const BondedMillResult a = run(s), b = run(s);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].start, b.events[i].start);
    EXPECT_EQ(a.events[i].max_force, b.events[i].max_force);
  }
  ASSERT_EQ(a.fragments.size(), b.fragments.size());
  for (std::size_t i = 0; i < a.fragments.size(); ++i) {
    EXPECT_EQ(a.fragments[i].sphere_ids, b.fragments[i].sphere_ids);
    EXPECT_EQ(a.fragments[i].centre, b.fragments[i].centre);
  }
  EXPECT_EQ(a.series_csv, b.series_csv);
}

// With the release draws on (the default), the seed is the ensemble member: one seed twice
// gives the same events file byte for byte, two seeds give different events.
TEST(BondedMill, SeedIsTheEnsembleMember) {
  BondedMillSpec s = small(2, 0.05);
  s.release.draws = ReleaseDrawSpec{};
  s.seed = 3;
  const BondedMillResult a = run(s), b = run(s);
  ASSERT_FALSE(a.events.empty());
  EXPECT_EQ(shearEventsCsv(a.events), shearEventsCsv(b.events));
  EXPECT_EQ(a.series_csv, b.series_csv);
  s.seed = 4;
  const BondedMillResult c = run(s);
  EXPECT_NE(shearEventsCsv(a.events), shearEventsCsv(c.events));
  EXPECT_NE(a.initial_phase_deg, c.initial_phase_deg);
}

// The events are the bar record's: every event's maximum force is a sample's, and the
// Table 8 columns are the means over the complete events (shear_events.hpp's rules).
TEST(BondedMill, EventsFollowTheBarRecord) {
  const BondedMillSpec& s = twoRibbons();
  const BondedMillResult& r = twoRibbonsRun();
  ASSERT_GT(r.stats.events, 0);
  double sumMax = 0;
  int n = 0;
  for (const ShearEvent& e : r.events) {
    EXPECT_GT(e.duration, 0);
    EXPECT_GE(e.max_stress, e.mean_stress);
    EXPECT_NEAR(e.strain, s.mill.barSpeed() * e.duration / s.mill.bar_trough_gap, 1e-9 * e.strain);
    if (!e.truncated) {
      sumMax += e.max_stress;
      ++n;
    }
  }
  EXPECT_EQ(n, r.stats.events);
  EXPECT_NEAR(r.stats.max_stress, sumMax / n, 1e-9 * r.stats.max_stress);
}

// The trough as a sieve: with an aperture larger than any fragment, everything that touches
// the trough leaves through it, and exited plus remaining mass is what was made; with an
// aperture below one sphere nothing leaves. Exits come after their ribbon's release.
TEST(BondedMill, TroughSieveConservesMass) {
  BondedMillSpec s = small(2, 0.15);
  s.trough_sieve.enabled = true;
  s.trough_sieve.aperture = 0.2;  // m: larger than any ribbon
  const BondedMillResult open = run(s);
  ASSERT_GT(open.exits.size(), 0u);
  double exited = 0;
  int exitedSpheres = 0;
  for (const TroughExit& e : open.exits) {
    exited += e.mass;
    exitedSpheres += e.spheres;
    EXPECT_GT(e.time, e.release_time);
  }
  int remaining = 0;
  for (const RibbonFragment& f : open.fragments) remaining += f.spheres;
  // fragments() lists every sphere, exited ones included.
  EXPECT_EQ(remaining, 2 * s.resolvedRibbon().sphereCount());
  EXPECT_LE(exitedSpheres, remaining);
  EXPECT_LE(exited, open.total_mass * (1 + 1e-12));

  s.trough_sieve.aperture = 1.5e-3;  // below one 1.8 mm sphere
  const BondedMillResult closed = run(s);
  EXPECT_EQ(closed.exits.size(), 0u);
}

// The casing closes the mill. A ribbon thrown up and towards an end wall (1.5 m/s along the
// axis, 0.5 m/s across, 2.8 m/s up: it would rise to 0.6 m and cross x = L/2 0.23 s later,
// over the 0.39 m end wall) is stopped by the roof and the end wall, stays inside the
// casing, and every sphere is still in a fragment. Without the casing the same throw leaves
// the mill and the health check ends the run as unstable (a true escape).
TEST(BondedMill, CasingHoldsARibbonThrownOverTheEndWall) {
  auto throwRibbon = [](bool casing, double* highest, double* farthest) {
    BondedMillSpec s = small(1, 0.6);
    s.casing.enabled = casing;
    BondedMillScene scene(s);
    scene.step();  // releases the ribbon
    const BondedRibbon& r = scene.ribbon(0);
    scene.throwRibbon(0, Eigen::Vector3d(1.5, 0.5, 2.8));  // booked with the energy audit
    *highest = -1e9;
    *farthest = 0;
    while (!scene.done()) {
      scene.step();
      for (int i = 0; i < r.sphereCount(); ++i) {
        *highest = std::max(*highest, r.position(i).z());
        *farthest = std::max(*farthest, std::fabs(r.position(i).x()));
      }
    }
    // The scene's own record of the height agrees, and counts the steps above the mill.
    EXPECT_DOUBLE_EQ(scene.highestTopReached(), *highest + s.resolvedRibbon().sphere_radius);
    EXPECT_GT(scene.stepsAboveMillWalls(), 0);
    int spheres = 0;
    for (const RibbonFragment& f : scene.fragments()) spheres += f.spheres;
    EXPECT_EQ(spheres, r.sphereCount());
    return scene.status();
  };
  const BondedMillSpec s = small(1, 0.6);
  const double rs = s.resolvedRibbon().sphere_radius;
  double highest = 0, farthest = 0;
  EXPECT_EQ(throwRibbon(true, &highest, &farthest), RunStatus::Finished);
  // It reached the roof (a sphere's top at its underside, to a tenth of a radius of contact
  // overlap) and went no farther, nor past the end wall.
  EXPECT_GT(highest + rs, s.casing.roof_height - 0.1 * rs);
  EXPECT_LT(highest + rs, s.casing.roof_height + 0.1 * rs);
  EXPECT_LT(farthest + rs, 0.5 * s.mill.length() + 0.1 * rs);
  // It came as far as the end wall: without it, it would have crossed.
  EXPECT_GT(farthest + rs, 0.5 * s.mill.length() - 0.1 * rs);

  EXPECT_EQ(throwRibbon(false, &highest, &farthest), RunStatus::Unstable);
  EXPECT_GT(farthest, 0.5 * s.mill.length() + s.escape_margin);
}

// mill_conditions.csv is what `predict --conditions` reads: the row written for a case reads
// back with the pipeline's own reader, values and condition name intact.
TEST(BondedMill, MillConditionsReadByPredict) {
  BondedMillSpec s = small(1, 0.1);
  s.mill.speed_rpm = 65;
  s.ribbon.length = 0.1;
  ShearEventStats st;
  st.events = 12;
  st.max_stress = 27.3e3;
  st.average_stress = 6.4e3;
  st.t_shear = 0.08;
  st.strain = millShearStrain(s.mill.barSpeed(), st.t_shear, s.mill.bar_trough_gap);
  st.theta_deg = cellRotationForStrain(st.strain, s.eventRules().cell);
  const std::string path = testing::writeScratch("mill_conditions.csv", millConditionsCsv(s, st));
  const std::vector<MillCondition> rows = readConditionsCsv(path);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].name, "A_65rpm_100mm");
  EXPECT_EQ(rows[0].formula, "A");
  EXPECT_DOUBLE_EQ(rows[0].speed_rpm, 65);
  EXPECT_EQ(rows[0].bars, 4);
  EXPECT_NEAR(rows[0].max_stress, st.max_stress, 1e-5 * st.max_stress);
  EXPECT_NEAR(rows[0].avg_stress, st.average_stress, 1e-5 * st.average_stress);
  EXPECT_NEAR(rows[0].t_shear, st.t_shear, 1e-9);
  EXPECT_NEAR(rows[0].strain, st.strain, 1e-5 * st.strain);
}

TEST(BondedMill, BadSpecNamesTheKey) {
  BondedMillSpec s = small(1, 0.1);
  s.mill.bar_trough_gap = 0;
  try {
    s.validate();
    FAIL() << "a zero gap was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mill.bar_trough_gap"), std::string::npos);
  }
  // A roof below the mill's end walls' tops, or through a ribbon at its release (a 0.4 m
  // ribbon reaches 0.54 m).
  for (const double length : {0.05, 0.4}) {
    s = small(1, 0.1);
    s.ribbon.length = length;
    if (length < 0.1) s.casing.roof_height = 0.3;
    EXPECT_GT(s.releaseHighest(), s.releaseLowest() + 0.7 * length);
    try {
      s.validate();
      FAIL() << "a roof at " << s.casing.roof_height << " m was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("casing.roof_height"), std::string::npos);
    }
  }
  s = small(1, 0.1);
  s.trough_sieve.enabled = true;
  s.solver.contact_model = ContactModel::Rigid;  // constraint bonds need Bullet's solver
  s.bond.backend = BondBackend::Constraint;
  try {
    s.validate();
    ADD_FAILURE() << "constraint bonds accepted with the trough sieve";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mill.trough_sieve"), std::string::npos) << e.what();
  }
  s.solver.contact_model = ContactModel::Hertz;
  try {
    s.validate();
    ADD_FAILURE() << "constraint bonds accepted under Hertz contacts";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bond.backend, contact.model"), std::string::npos)
        << e.what();
  }
}

// A bond step above the stable limit is refused up front, naming the key.
TEST(BondedMill, UnstableStepIsRefusedUpFront) {
  BondedMillSpec s = small(1, 0.1);
  EXPECT_NO_THROW(s.validate());  // the default factor 0.4, the largest allowed
  s.time_step_factor = 0.7;
  try {
    s.validate();
    FAIL() << "factor 0.7 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("solver.time_step_factor"), std::string::npos) << e.what();
  }
}

// Unstable bonds (factors 2 and 1, above the stable 0.60): the ribbon blows apart inside the
// casing, which the escape check let through as finished; the energy audit stops the run.
TEST(BondedMill, EnergyAuditCatchesUnstableBonds) {
  for (double factor : {2.0, 1.0}) {
    BondedMillSpec s = small(1, 0.3);
    s.time_step_factor = factor;
    BondedMillRunOptions o;
    o.progress = false;
    o.stopOnInterrupt = false;
    const BondedMillResult r = runBondedMill(s, o);
    EXPECT_EQ(r.status, RunStatus::Unstable) << "factor " << factor << ": " << r.message;
    std::printf("factor %.2f: %s\n", factor, r.message.c_str());  // the figures
    EXPECT_NE(r.message.find("energy audit"), std::string::npos) << r.message;
  }
}

// The stable reduced run keeps its energy within the audit's tolerance (it finished: run()).
TEST(BondedMill, StableRunPassesTheEnergyAudit) {
  const BondedMillResult& r = twoRibbonsRun();
  EXPECT_LT(r.energy_excess, kEnergyTolerance);
  std::printf("largest energy excess %.3g of the scale\n", r.energy_excess);
}

// No shearing event (the run ends before the ribbon reaches a bar): Table 8's columns are null
// in summary.json and empty in mill_conditions.csv, never a measured-looking 0, and the
// message says why.
TEST(BondedMill, NoShearingEventGivesNullNotZero) {
  BondedMillSpec s = small(1, 0.02);
  const BondedMillResult r = run(s);
  ASSERT_EQ(r.stats.events, 0);
  EXPECT_NE(r.message.find("no shearing event"), std::string::npos) << r.message;
  const nlohmann::json j = bondedMillSummaryJson(s, r);
  for (const char* key :
       {"max_stress_kPa", "average_stress_kPa", "t_shear_s", "strain", "theta_deg"}) {
    EXPECT_TRUE(j[key].is_null()) << key << " = " << j[key];
  }
  const std::string csv = millConditionsCsv(s, r.stats);
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_NE(row.find(",,,,,"), std::string::npos) << row;
  EXPECT_EQ(row.find(",0,"), std::string::npos) << row;
}

// contact.model (which replaced contact.bar_model) and solver.threads parse and are refused
// naming the key; a short run under each law carries the law, the threads it used and both
// time-step limits into the summary.
TEST(BondedMill, ContactModelKeysAndStepLimits) {
  testing::expectContactSolverKeys<BondedMillSpec>();
  {
    BondedMillSpec s;
    ParamSet p;
    s.registerParams(p);
    EXPECT_THROW(
        {
          p.readAssignment("contact.bar_model=rigid");
          p.apply();
        },
        ConfigError)
        << "contact.bar_model is gone";
  }
  for (ContactModel m : {ContactModel::Hertz, ContactModel::Rigid}) {
    BondedMillSpec s = small(1, 0.01);
    s.solver.contact_model = m;
    s.solver.threads = 1;
    const TimeStepLimits l = s.stepLimits();
    EXPECT_NEAR(l.bond, 12.0e-6, 0.01e-6);
    EXPECT_NEAR(l.rayleigh, 19.49e-6, 0.01e-6);
    if (m == ContactModel::Hertz) {
      // An A sphere (1.8 mm) squeezed through the 1 mm gap by two Hertz contacts: its stiffest
      // mode is the bonds' and the contacts' together, between 0.5 and 0.9 of the bonds' alone
      // for contacts between half and twice as stiff as the bonds (contact_solver.hpp).
      EXPECT_GT(l.pinch, 0.5 * l.bond);
      EXPECT_LT(l.pinch, 0.9 * l.bond);
      EXPECT_STREQ(l.governingName(), "pinch");
      EXPECT_DOUBLE_EQ(s.timeStep(), s.time_step_factor * l.pinch);
    } else {
      EXPECT_EQ(l.pinch, 0);
      EXPECT_DOUBLE_EQ(s.timeStep(), s.time_step_factor * l.bond);  // 4.8 us
    }
    const BondedMillResult r = run(s);
    EXPECT_EQ(r.threads, 1);
    const nlohmann::json j = bondedMillSummaryJson(s, r);
    testing::expectSolverSummary(j, m, 1, l);
    EXPECT_FALSE(j.contains("bar_contact_model"));
  }
}

}  // namespace
}  // namespace rm
