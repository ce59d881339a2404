// The bend test's, calibrate's and the clumped mill's checks and reports at the edges: sphere
// counts past an int, specs refused naming their keys before anything is built, a health check
// that says what left the rig and where, a test without a break reported as one, and the
// calibrated bond file and summary of a search outside its tolerance.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bend/bend.hpp"
#include "bend/bend_report.hpp"
#include "bend/calibration.hpp"
#include "bend/calibration_report.hpp"
#include "clumped_mill/clumped_mill.hpp"
#include "clumped_mill/clumped_mill_report.hpp"
#include "engine/ribbon.hpp"

namespace rm {
namespace {

// The message of the std::invalid_argument `f` throws ("" if none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(BendChecks, SphereCountPastAnIntIsCountedNotWrapped) {
  // 50 000 x 50 000 spheres: every value in its key's range, 2.5e9 spheres (an int wrapped to
  // a negative count, which passed the size limit and then failed to allocate).
  const RibbonSpec huge{1e-5, 1.0, 1.0, 4000.0};
  EXPECT_EQ(huge.sphereCount(), 2500000000LL);
  EXPECT_GT(huge.mass(), 0.0);
}

TEST(BendChecks, RibbonWithoutASphereAcrossIsRefusedNamingItsKeys) {
  BendTestSpec bend;
  bend.ribbon.width = 1e-4;
  const std::string b = refusal([&] { BendTestScene scene(bend); });
  EXPECT_NE(b.find("ribbon.width"), std::string::npos) << b;
  EXPECT_NE(b.find("ribbon.sphere_radius"), std::string::npos) << b;
  ClumpedMillSpec mill;
  mill.ribbon.width = 1e-4;
  const std::string m = refusal([&] { ClumpedMillScene scene(mill); });
  EXPECT_NE(m.find("ribbon.width"), std::string::npos) << m;
  EXPECT_EQ(m.find("ClumpTemplate"), std::string::npos) << m;
}

TEST(BendChecks, BladeWiderThanTheGapBetweenSupportsIsRefused) {
  BendTestSpec s;
  s.blade.thickness = 0.024;  // the supports leave 25 - 2 mm between them
  const std::string m = refusal([&] { s.validate(); });
  EXPECT_NE(m.find("blade.thickness"), std::string::npos) << m;
  EXPECT_NE(m.find("support.span"), std::string::npos) << m;
}

TEST(BendChecks, ClumpedRibbonWiderThanTheOpeningIsRefused) {
  ClumpedMillSpec s;
  s.ribbon.width = 0.4;  // the opening is 0.37 m across
  s.feeder.orientation = ReleaseOrientation::WidthAcrossAxis;
  const std::string m = refusal([&] { s.validate(); });
  EXPECT_NE(m.find("ribbon.width"), std::string::npos) << m;
  EXPECT_NE(m.find("feeder.orientation"), std::string::npos) << m;
  s.feeder.orientation = ReleaseOrientation::WidthAlongAxis;  // 0.7 m between the end walls
  EXPECT_EQ(refusal([&] { s.validate(); }), "");
}

// A blade ten times the stable step: the health check names the sphere, the time and what
// went wrong (a position outside the rig, or a non-finite state), not a guess.
TEST(BendChecks, UnstableRunSaysWhatLeftAndWhere) {
  BendTestSpec s;
  s.ribbon.width = 1.8e-3;
  s.ribbon.length = 28.8e-3;
  s.solver.time_step = 1e-4;
  BendRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  const BendTestResult r = runBendTest(s, o);
  ASSERT_EQ(r.status, RunStatus::Unstable) << r.message;
  const bool left = r.message.find("left the rig at t = ") != std::string::npos &&
                    r.message.find(") m, more than 0.2 m from the supports") != std::string::npos;
  const bool nonFinite =
      r.message.find("non-finite position or velocity at t = ") != std::string::npos;
  EXPECT_TRUE(left || nonFinite) << r.message;
  EXPECT_EQ(r.message.find("left the test"), std::string::npos) << r.message;
}

TEST(BendChecks, NoBreakWithinTheTravelIsNullNotAPeak) {
  BendTestSpec s;
  s.ribbon.width = 1.8e-3;
  s.ribbon.length = 28.8e-3;
  s.max_displacement = 0.3e-3;  // the peak is at ~2.8 mm
  BendRunOptions o;
  o.progress = false;
  o.stopOnInterrupt = false;
  const BendTestResult r = runBendTest(s, o);
  ASSERT_EQ(r.status, RunStatus::Finished) << r.message;
  ASSERT_TRUE(r.broken.empty());
  const nlohmann::json j = bendTestSummaryJson(s, r);
  EXPECT_TRUE(j["peak_force_N"].is_null()) << j["peak_force_N"];
  EXPECT_TRUE(j["displacement_at_peak_m"].is_null());
  EXPECT_TRUE(j["first_break_displacement_m"].is_null());
  EXPECT_GT(j["largest_force_N"].get<double>(), 0.0);
  EXPECT_NE(j["status_message"].get<std::string>().find("no bond broke within the blade's travel"),
            std::string::npos)
      << j["status_message"];
}

CalibrationResult oneTrial(double peak, double target, double tolerance) {
  CalibrationResult r;
  CalibrationTrial t;
  t.trial = 1;
  t.youngs_modulus = 60e6;
  t.strength = 2.9e6;
  t.peak_force = peak;
  t.relative_error = (peak - target) / target;
  t.broke = true;
  t.within = std::abs(t.relative_error) <= tolerance;
  r.trials.push_back(t);
  r.chosen = 0;
  return r;
}

TEST(BendChecks, CalibratedBondCarriesTheCalibratedKeysOnly) {
  CalibrationSpec c;
  c.bend.bond.strength_cov = 0.3;  // the calibration's own scatter is not the bond's
  const std::string y = chosenBondYaml(c, oneTrial(2.9, 2.85, 0.1));
  for (const char* key :
       {"youngs_modulus", "tensile_strength", "shear_strength", "compressive_strength"}) {
    EXPECT_NE(y.find(std::string("\n  ") + key + ": "), std::string::npos) << key << "\n" << y;
  }
  for (const char* key : {"strength_cov", "poisson_ratio", "radius_multiplier", "damping"}) {
    EXPECT_EQ(y.find(std::string("\n  ") + key + ": "), std::string::npos) << key << "\n" << y;
  }
  EXPECT_EQ(y.find("OUTSIDE"), std::string::npos) << y;
}

TEST(BendChecks, OutsideToleranceIsMarkedInTheFileAndTheStatus) {
  CalibrationSpec c;
  c.target_force = 1.0;
  c.tolerance = 0.05;
  const CalibrationResult r = oneTrial(1.08, 1.0, 0.05);
  const std::string y = chosenBondYaml(c, r);
  EXPECT_EQ(y.rfind("# OUTSIDE TOLERANCE", 0), 0u) << y;
  EXPECT_NE(y.find("+8.0 % off the target"), std::string::npos) << y;
  EXPECT_NE(y.find("by 3 percentage points"), std::string::npos) << y;
  const nlohmann::json j = calibrationSummaryJson(c, r);
  EXPECT_EQ(j["status"], "finished_outside_tolerance");
  EXPECT_NE(j["status_message"].get<std::string>().find("+8.0 %"), std::string::npos);
  EXPECT_EQ(calibrationSummaryJson(c, oneTrial(1.02, 1.0, 0.05))["status"], "finished");
}

TEST(BendChecks, RowsBeyondTheRibbonAreRefusedNamingBothKeys) {
  CalibrationSpec c;
  c.rows = 12;  // formula A has 11
  const std::string m = refusal([&] { c.validate(); });
  EXPECT_NE(m.find("calibration.rows"), std::string::npos) << m;
  EXPECT_NE(m.find("ribbon.width"), std::string::npos) << m;
  c.rows = 11;
  EXPECT_EQ(refusal([&] { c.validate(); }), "");
}

TEST(BendChecks, FinishedClumpedMillSaysSoInItsStatusMessage) {
  ClumpedMillSpec s;
  s.mode = ImpactMode::Kinematic;
  s.feeder.ribbon_count = 3;
  RunOptions o;
  o.progress = false;
  const ClumpedMillResult r = runClumpedMill(s, o);
  const nlohmann::json j = clumpedMillSummaryJson(s, r);
  ASSERT_EQ(j["status"], "finished");
  ASSERT_TRUE(j.contains("status_message"));
  EXPECT_FALSE(j["status_message"].get<std::string>().empty());
}

}  // namespace
}  // namespace rm
