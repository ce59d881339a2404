// The (uncalibrated) sub-sphere fines model: the law, mass conservation, its effect on a PSD
// known by construction, and its file checks.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "core/csv_table.hpp"
#include "pipeline/fines_model.hpp"
#include "pipeline/pipeline.hpp"
#include "scratch_dir.hpp"

namespace rm {
namespace {

namespace fs = std::filesystem;

using rm::testing::writeScratch;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "(no DataError)";
}

TEST(FinesModel, PowerLawAndCap) {
  AttritionLaw law;
  law.K = 0.01;
  law.stress_exponent = 1;
  law.strain_exponent = 0.5;
  law.stress_ref = 1000;
  EXPECT_DOUBLE_EQ(attritedFraction(law, 4000, 100), 0.01 * 4 * 10);
  law.K = 1;
  EXPECT_EQ(attritedFraction(law, 4000, 100), 1.0);
  EXPECT_EQ(attritedFraction(law, 0, 100), 0.0);
}

TEST(FinesModel, AttritionConservesMassAndSparesFines) {
  const std::vector<Fragment> in = {{0.3, 2e-3, 5e-3}, {0.1, 80e-6, 80e-6}, {0.7, 1e-3, 1e-3}};
  const auto out = applyAttrition(in, 0.3, 100e-6);
  ASSERT_EQ(out.size(), 5u);  // two parents each shed one fines fragment; the fine one is kept
  EXPECT_NEAR(totalMass(out), totalMass(in), 4e-16);
  EXPECT_EQ(out[2].mass, 0.1);
  EXPECT_EQ(out[2].sieve_size, 80e-6);
  EXPECT_DOUBLE_EQ(out[1].mass, 0.09);
  EXPECT_EQ(out[1].sieve_size, 100e-6);
}

// One 1 kg fragment of 2 mm sieve size in condition A_50rpm_50mm (the paper's Table 8/9: all
// sheared mass passed after 5 events) and a law with W = 1/4 per event independent of stress
// and strain (a = b = 0): after 5 events 0.75^5 of the mass is still 2 mm, the rest is fines.
TEST(FinesModel, ShiftsAProductPsdKnownByConstruction) {
  const fs::path paper = fs::path(RIBBONMILL_DATA_DIR) / "paper";
  PredictInputs in = paperInputs(paper);
  in.product_fragments =
      writeScratch("product.csv", "condition,mass_kg,sieve_size_m\nA_50rpm_50mm,1,0.002\n");
  in.fines_model = writeScratch("law.yaml",
                                "model: power_law_attrition\nK: 0.25\nstress_exponent: 0\n"
                                "strain_exponent: 0\nstress_ref_Pa: 1000\nfines_size_m: 100.0e-6\n"
                                "calibrated: false\n");
  const Prediction p = predict(in);
  const auto j = predictionSummaryJson(p);
  const double kept = std::pow(0.75, 5);
  EXPECT_NEAR(j["psd"]["A_50rpm_50mm"]["fraction_above_1mm"].get<double>(), kept, 1e-15);
  EXPECT_NEAR(j["psd"]["A_50rpm_50mm"]["fraction_below_250um"].get<double>(), 1 - kept, 1e-15);
  EXPECT_EQ(j["fines_model"]["applied"]["A_50rpm_50mm"]["events"].get<int>(), 5);
  // Class by class, the PSD says which mass is the fragment's and which the law wore off: the
  // 1-3.35 mm class holds the fragment's 0.75^5 kg, the class below the fines size holds the
  // law's 1 - 0.75^5, and nothing else is anywhere.
  EXPECT_NEAR(j["psd"]["A_50rpm_50mm"]["fines_model_kg"].get<double>(), 1 - kept, 1e-15);
  const std::string csv = psdCsv(p);
  EXPECT_NE(csv.find("origin,mass_fragments_kg,mass_fines_model_kg\n"), std::string::npos) << csv;
  ASSERT_EQ(p.psd.size(), 1u);
  const ProductPsd& d = p.psd[0];
  double fragments = 0, model = 0;
  for (std::size_t c = 0; c < d.analysis.retained.size(); ++c) {
    EXPECT_LE(d.model.retained[c], d.analysis.retained[c] + 1e-15) << "class " << c;
    fragments += d.analysis.retained[c] - d.model.retained[c];
    model += d.model.retained[c];
  }
  EXPECT_NEAR(fragments, kept, 1e-15);
  EXPECT_NEAR(model, 1 - kept, 1e-15);
  EXPECT_NEAR(d.analysis.retained[1] - d.model.retained[1], kept, 1e-15);  // 1-3.35 mm
  EXPECT_EQ(d.model.retained[1], 0.0);
  EXPECT_NE(csv.find(",fragments+fines_model,"), std::string::npos) << csv;
  EXPECT_FALSE(j["fines_model"]["calibrated"].get<bool>());
  bool warned = false;
  for (const auto& n : p.notes) warned = warned || n.find("NOT CALIBRATED") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(FinesModel, FileErrorsNameFileAndKey) {
  const std::string base =
      "model: power_law_attrition\nK: 0.1\nstress_exponent: 1\nstrain_exponent: 1\n"
      "stress_ref_Pa: 1000\nfines_size_m: 100.0e-6\n";
  std::string e = errorOf([&] { readAttritionLaw(writeScratch("a.yaml", base)); });
  EXPECT_NE(e.find("missing key 'calibrated'"), std::string::npos) << e;
  e = errorOf([&] { readAttritionLaw(writeScratch("b.yaml", base + "calibrated: true\n")); });
  EXPECT_NE(e.find("calibration_source"), std::string::npos) << e;
  e = errorOf(
      [&] { readAttritionLaw(writeScratch("c.yaml", base + "calibrated: false\nKK: 1\n")); });
  EXPECT_NE(e.find("line 8"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'KK'"), std::string::npos) << e;
  e = errorOf([&] {
    readAttritionLaw(writeScratch("d.yaml",
                                  "model: power_law_attrition\nK: -1\nstress_exponent: 1\n"
                                  "strain_exponent: 1\nstress_ref_Pa: 1000\nfines_size_m: 1e-4\n"
                                  "calibrated: false\n"));
  });
  EXPECT_NE(e.find("d.yaml:line 2, key 'K'"), std::string::npos) << e;
  // Without product fragments there is nothing to apply it to.
  PredictInputs in = paperInputs(fs::path(RIBBONMILL_DATA_DIR) / "paper");
  in.fines_model = writeScratch("e.yaml", base + "calibrated: false\n");
  e = errorOf([&] { predict(in); });
  EXPECT_NE(e.find("product fragments"), std::string::npos) << e;
}

}  // namespace
}  // namespace rm
