// Shearing events with sieving at 3.35 mm in between: Table 9 series and product from the
// cell's contents after each event, on data whose answer is known by construction.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "core/csv_table.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/shear_sequence.hpp"
#include "scratch_dir.hpp"

namespace rm {
namespace {

namespace fs = std::filesystem;

// Event 1: 4 kg in the cell, 2 kg passes. Event 2: the 2 kg left, 1 kg passes. Event 3: the
// last 1 kg passes. Cumulative passing 1/2, 3/4, 1.
std::vector<std::vector<Fragment>> threeEvents() {
  return {{{1, 1e-3, 1e-3}, {1, 0.1e-3, 0.1e-3}, {2, 5e-3, 8e-3}},
          {{1, 2e-3, 3e-3}, {1, 4e-3, 6e-3}},
          {{1, 0.5e-3, 0.5e-3}}};
}

TEST(ShearSequence, SievingBetweenEventsGivesCumulativePassingAndProduct) {
  const ShearSequence s = sieveBetweenEvents(threeEvents());
  EXPECT_EQ(s.m_shear, 4.0);
  ASSERT_EQ(s.cumulative.size(), 3u);
  EXPECT_EQ(s.cumulative[0], 0.5);
  EXPECT_EQ(s.cumulative[1], 0.75);
  EXPECT_EQ(s.cumulative[2], 1.0);
  EXPECT_EQ(s.retained, (std::vector<double>{2, 1, 0}));
  EXPECT_EQ(s.product.size(), 4u);
  EXPECT_EQ(totalMass(s.product), s.m_shear);  // everything sheared ends up as product
}

TEST(ShearSequence, MassesThatDoNotAddUpAreRefused) {
  auto ev = threeEvents();
  ev[1].push_back({0.5, 1e-3, 1e-3});  // 2.5 kg in event 2, but 2 kg stayed on the sieve
  try {
    sieveBetweenEvents(ev);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("event 2 holds 2.5 kg"), std::string::npos) << e.what();
  }
}

using rm::testing::writeScratch;

const char* kEventsCsv =
    "condition,event,mass_kg,sieve_size_m\n"
    "A_50rpm_50mm,1,1,0.001\nA_50rpm_50mm,1,1,0.0001\nA_50rpm_50mm,1,2,0.005\n"
    "A_50rpm_50mm,2,1,0.002\nA_50rpm_50mm,2,1,0.004\n"
    "A_50rpm_50mm,3,1,0.0005\n";

TEST(ShearSequence, PipelineTakesShearEventsForPassingAndPsd) {
  const fs::path paper = fs::path(RIBBONMILL_DATA_DIR) / "paper";
  PredictInputs in;
  in.conditions = (paper / "table8_mill_conditions.csv").string();
  in.shearable = (paper / "shearable_fraction.csv").string();
  in.shear_events = writeScratch("events.csv", kEventsCsv);
  const Prediction p = predict(in);
  ASSERT_EQ(p.residence.size(), 1u);
  const auto& pts = p.residence[0].curve.points;
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_DOUBLE_EQ(pts[0].fraction_exited, 0.55 * 0.5);
  EXPECT_DOUBLE_EQ(pts[2].fraction_exited, 0.55);
  EXPECT_DOUBLE_EQ(pts[2].t_res, 3 * (0.19 + 0.3));
  // Product: 1 mm, 0.1 mm, 2 mm, 0.5 mm, 1 kg each.
  const auto j = predictionSummaryJson(p);
  EXPECT_DOUBLE_EQ(j["psd"]["A_50rpm_50mm"]["fraction_above_1mm"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["psd"]["A_50rpm_50mm"]["fraction_below_250um"].get<double>(), 0.25);
  // Mass appearing between events: named by file, the first line of the event, and column.
  in.shear_events = writeScratch("events_bad.csv", std::string(kEventsCsv) +
                                                       "A_50rpm_50mm,3,1,0.0005\n"
                                                       "A_50rpm_50mm,4,1,0.0005\n");
  std::string e;
  try {
    predict(in);
  } catch (const DataError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("events_bad.csv:line 7, column 'event'"), std::string::npos) << e;
  EXPECT_NE(e.find("do not add up"), std::string::npos) << e;
  // One passing source per condition.
  in.shear_events = writeScratch("events.csv", kEventsCsv);
  in.passing = (paper / "table9_passing.csv").string();
  e.clear();
  try {
    predict(in);
  } catch (const DataError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("one source per condition"), std::string::npos) << e;
}

}  // namespace
}  // namespace rm
