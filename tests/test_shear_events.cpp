// Shearing events from per-bar contact records (scenes/bonded_mill/shear_events.hpp) and the
// paper's strain relations (src/pipeline/shear_strain.hpp), on records whose answer is known
// by construction.
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "bonded_mill/shear_events.hpp"
#include "core/csv_table.hpp"

namespace rm {
namespace {

constexpr double kDt = 1e-4;
constexpr double kDp = 1.8e-3;  // m, formula A sphere diameter

ShearEventRules rules(double mergeGap = 0) {
  ShearEventRules r;
  r.time_step = kDt;
  r.merge_gap = mergeGap;
  r.sphere_diameter = kDp;
  r.bar_speed = 0.916;  // m/s, 50 rpm at r_b = 0.175 m
  r.gap = 1e-3;
  return r;
}

// A record of `n` steps with force f(i) and contacts c(i).
template <class F, class C>
std::vector<BarContactSample> record(int n, F f, C c) {
  std::vector<BarContactSample> s(n);
  for (int i = 0; i < n; ++i) s[i] = {(i + 1) * kDt, f(i), c(i)};
  return s;
}

// Eq. 4 with h = 0.9 mm gives the paper's Table 8 rotations from its strains. The table gives
// strains and angles as whole numbers, so they agree to 0.5 deg (the angle's rounding) plus
// 0.5 x 360 h / (pi D_c) = 0.37 deg (the strain's): 0.9 deg.
TEST(ShearStrain, CellRotationReproducesThePapersAngles) {
  const CsvTable t = CsvTable::read(
      (std::filesystem::path(RIBBONMILL_DATA_DIR) / "paper" / "table8_mill_conditions.csv")
          .string());
  const std::size_t cStrain = t.column("strain"), cAngle = t.column("shear_angle_deg");
  int checked = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.text(r, cAngle).empty()) continue;  // B rows have no angle
    const double strain = t.real(r, cStrain, 0, 1e4), angle = t.real(r, cAngle, 0, 1e4);
    EXPECT_NEAR(cellRotationForStrain(strain, ShearCellGeometry{}), angle, 0.9)
        << t.where(r, cAngle);
    ++checked;
  }
  EXPECT_EQ(checked, 4);
  // h is the 1.8 mm ribbon thickness the text names: twice the angles.
  ShearCellGeometry thick;
  thick.sheet_thickness = 1.8e-3;
  EXPECT_NEAR(cellRotationForStrain(168, thick),
              2 * cellRotationForStrain(168, ShearCellGeometry{}), 1e-9);
  EXPECT_NEAR(cellStrainForRotation(cellRotationForStrain(93, thick), thick), 93, 1e-9);
}

TEST(ShearStrain, MillStrainIsBarTravelOverTheGap) {
  // 0.916 m/s for 0.22 s drags a fragment 0.2015 m through a 1 mm gap.
  EXPECT_NEAR(millShearStrain(0.916, 0.22, 1e-3), 201.52, 1e-9);
  EXPECT_THROW(millShearStrain(0.916, 0.22, 0.0), std::invalid_argument);
  EXPECT_THROW(millShearStrain(-1, 0.22, 1e-3), std::invalid_argument);
}

TEST(ShearEvents, OnePulseGivesOneEventWithEquationOneStress) {
  // Contact in steps 100..299 (200 steps), 3 N on 2 spheres, then 6 N on 3 spheres in 200..299.
  const auto s = record(
      500, [](int i) { return i < 100 || i >= 300 ? 0.0 : (i < 200 ? 3.0 : 6.0); },
      [](int i) { return i < 100 || i >= 300 ? 0 : (i < 200 ? 2 : 3); });
  const auto e = findShearEvents(s, 2, rules());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].bar, 2);
  EXPECT_NEAR(e[0].start, 100 * kDt, 1e-12);
  EXPECT_NEAR(e[0].end, 300 * kDt, 1e-12);
  EXPECT_NEAR(e[0].duration, 200 * kDt, 1e-12);
  EXPECT_EQ(e[0].contact_steps, 200);
  EXPECT_EQ(e[0].max_contacts, 3);
  const double s1 = 3.0 / (2 * kDp * kDp), s2 = 6.0 / (3 * kDp * kDp);
  EXPECT_NEAR(e[0].max_stress, s2, 1e-9 * s2);
  EXPECT_NEAR(e[0].mean_stress, 0.5 * (s1 + s2), 1e-9 * s2);
  EXPECT_NEAR(e[0].strain, 0.916 * 0.02 / 1e-3, 1e-9);
  EXPECT_NEAR(e[0].theta_deg, cellRotationForStrain(e[0].strain, ShearCellGeometry{}), 1e-12);
  EXPECT_FALSE(e[0].truncated);
}

TEST(ShearEvents, GapsUpToTheMergeGapJoinRuns) {
  // Runs of 50 contact steps with 1-, 2- and 5-step gaps between them.
  const std::vector<std::pair<int, int>> runs = {{10, 60}, {61, 111}, {113, 163}, {168, 218}};
  auto inRun = [&runs](int i) {
    for (auto [a, b] : runs)
      if (i >= a && i < b) return true;
    return false;
  };
  const auto s = record(
      300, [&](int i) { return inRun(i) ? 1.0 : 0.0; }, [&](int i) { return inRun(i) ? 1 : 0; });
  EXPECT_EQ(findShearEvents(s, 0, rules(0)).size(), 4u);
  EXPECT_EQ(findShearEvents(s, 0, rules(1 * kDt)).size(), 3u);
  EXPECT_EQ(findShearEvents(s, 0, rules(2 * kDt)).size(), 2u);
  const auto one = findShearEvents(s, 0, rules(5 * kDt));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].duration, (218 - 10) * kDt, 1e-12);
  EXPECT_EQ(one[0].contact_steps, 200);  // the 8 gap steps carry no stress
}

TEST(ShearEvents, AnEventOpenAtTheEndIsLeftOutOfTheStatistics) {
  const auto s = record(
      200, [](int i) { return (i >= 20 && i < 70) || i >= 150 ? 2.0 : 0.0; },
      [](int i) { return (i >= 20 && i < 70) || i >= 150 ? 1 : 0; });
  const auto e = findShearEvents(s, 0, rules());
  ASSERT_EQ(e.size(), 2u);
  EXPECT_FALSE(e[0].truncated);
  EXPECT_TRUE(e[1].truncated);
  const ShearEventStats st = shearEventStats(e, rules());
  EXPECT_EQ(st.events, 1);
  EXPECT_EQ(st.truncated, 1);
  EXPECT_NEAR(st.t_shear, 50 * kDt, 1e-12);
  // Ending 3 steps before the record's end is complete without merging, open with a 5-step gap.
  const auto s2 = record(
      100, [](int i) { return i >= 20 && i < 97 ? 2.0 : 0.0; },
      [](int i) { return i >= 20 && i < 97 ? 1 : 0; });
  EXPECT_FALSE(findShearEvents(s2, 0, rules()).back().truncated);
  EXPECT_TRUE(findShearEvents(s2, 0, rules(5 * kDt)).back().truncated);
}

TEST(ShearEvents, TableEightColumnsAreMeansOverEvents) {
  // Bar 0: events of 100 and 300 steps at 1 N on 1 sphere; bar 1: one of 200 steps at 4 N on
  // 2 spheres.
  const auto b0 = record(
      1000, [](int i) { return (i >= 100 && i < 200) || (i >= 400 && i < 700) ? 1.0 : 0.0; },
      [](int i) { return (i >= 100 && i < 200) || (i >= 400 && i < 700) ? 1 : 0; });
  const auto b1 = record(
      1000, [](int i) { return i >= 300 && i < 500 ? 4.0 : 0.0; },
      [](int i) { return i >= 300 && i < 500 ? 2 : 0; });
  std::vector<ShearEvent> all = findShearEvents(b0, 0, rules());
  const auto e1 = findShearEvents(b1, 1, rules());
  all.insert(all.end(), e1.begin(), e1.end());
  const ShearEventStats st = shearEventStats(all, rules());
  EXPECT_EQ(st.events, 3);
  const double a = 1.0 / (kDp * kDp), b = 2.0 / (kDp * kDp);
  EXPECT_NEAR(st.max_stress, (a + a + b) / 3, 1e-9 * b);
  EXPECT_NEAR(st.average_stress, (a + a + b) / 3, 1e-9 * b);
  EXPECT_NEAR(st.t_shear, 200 * kDt, 1e-12);
  EXPECT_NEAR(st.sd_t_shear, 100 * kDt, 1e-12);
  EXPECT_NEAR(st.strain, 0.916 * 0.02 / 1e-3, 1e-9);

  const MillCondition c = millCondition(st, "A_50rpm_50mm", "A", 50, 4, 0.05);
  EXPECT_EQ(c.max_stress, st.max_stress);
  EXPECT_EQ(c.t_shear, st.t_shear);
  EXPECT_EQ(c.shear_conditions, "A_50rpm_50mm");

  // Merging more never makes more events. Bar 0's two events are 200 steps (0.02 s) apart.
  const auto rows = eventSensitivity({b0, b1}, rules(), {0, 1e-2, 2e-2});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].stats.events, 3);
  EXPECT_EQ(rows[1].stats.events, 3);
  EXPECT_EQ(rows[2].stats.events, 2);
  EXPECT_NEAR(rows[2].stats.t_shear, 0.5 * (600 + 200) * kDt, 1e-12);
}

// Saved samples: a post-processor reading the state every `interval` sees the sample of the
// step that holds each save time, and nothing between. A record of 0.1 ms steps: an impact of
// 3 steps, 0.4-0.7 ms, and a sweep of 79, 2.0-9.9 ms.
TEST(ShearEvents, SavedSamplesSeeOnlyWhatSpansASaveTime) {
  const int n = 150;  // 15 ms
  auto force = [](int i) { return (i >= 4 && i < 7) || (i >= 20 && i < 99) ? 2.0f : 0.0f; };
  const auto rec = record(n, force, [&](int i) { return force(i) > 0 ? 1 : 0; });
  // Every step: both, the impact 0.3 ms, the sweep 7.9 ms.
  const auto all = findShearEvents(rec, 0, rules());
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].duration, 3e-4, 1e-12);
  EXPECT_NEAR(all[1].duration, 7.9e-3, 1e-12);
  // The impact lasts under d_p / V_r = 1.97 ms, the sweep longer.
  EXPECT_FALSE(isSweep(all[0], rules()));
  EXPECT_TRUE(isSweep(all[1], rules()));
  // Saved every 1 ms: samples at 1, 2, ..., 15 ms; in contact at 3-9 ms (the step ending at
  // 2.0 ms has no contact; the one holding 10 ms, 9.9-10.0, has none either): the impact is
  // not seen, the sweep is 7 samples, 7 ms.
  const auto saved = sampleRecord(rec, kDt, 1e-3);
  ASSERT_EQ(saved.size(), 15u);
  EXPECT_NEAR(saved[0].time, 1e-3, 1e-15);
  EXPECT_NEAR(saved.back().time, 15e-3, 1e-15);
  ShearEventRules r1 = rules();
  r1.time_step = 1e-3;
  const auto seen = findShearEvents(saved, 0, r1);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_NEAR(seen[0].duration, 7e-3, 1e-12);
  EXPECT_NEAR(seen[0].start, 2e-3, 1e-12);
  // Every 5 ms: samples at 5, 10, 15 ms; one in contact (5 ms), one sample, 5 ms long.
  const auto s5 = sampledEventStats({rec}, rules(), {0.0, 1e-3, 5e-3});
  ASSERT_EQ(s5.size(), 3u);
  EXPECT_EQ(s5[0].all.events, 2);
  EXPECT_EQ(s5[0].impacts.events, 1);
  EXPECT_EQ(s5[0].sweeps.events, 1);
  EXPECT_EQ(s5[1].all.events, 1);
  EXPECT_EQ(s5[1].impacts.events, 0);
  EXPECT_NEAR(s5[1].sweeps.t_shear, 7e-3, 1e-12);
  EXPECT_EQ(s5[2].all.events, 1);
  EXPECT_NEAR(s5[2].all.t_shear, 5e-3, 1e-12);
  // The stress is the sample's own: sigma = F / (c d_p^2) at the saved step.
  EXPECT_NEAR(s5[2].all.max_stress, 2.0 / (kDp * kDp), 1e-6);
  // An interval of one step or less is the record itself.
  EXPECT_EQ(sampleRecord(rec, kDt, kDt).size(), rec.size());
  EXPECT_EQ(sampleRecord(rec, kDt, 0.0).size(), rec.size());
}

TEST(ShearEvents, RefusesBadRulesAndSamples) {
  const auto ok = record(
      10, [](int) { return 1.0; }, [](int) { return 1; });
  ShearEventRules r = rules();
  r.time_step = 0;
  EXPECT_THROW(findShearEvents(ok, 0, r), std::invalid_argument);
  auto bad = ok;
  bad[3].force = std::nan("");
  EXPECT_THROW(findShearEvents(bad, 0, rules()), std::invalid_argument);
  EXPECT_EQ(shearEventStats({}, rules()).events, 0);
}

}  // namespace
}  // namespace rm
