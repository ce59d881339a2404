// The prediction pipeline: the paper's Fig. 19 from its Tables 8 and 9, PSDs known by
// construction, and bad stage data caught with file, line and column.
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/csv_table.hpp"
#include "pipeline/fines_model.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/stage_data.hpp"
#include "scratch_dir.hpp"

namespace rm {
namespace {

namespace fs = std::filesystem;

const fs::path kPaper = fs::path(RIBBONMILL_DATA_DIR) / "paper";

using rm::testing::scratchDir;
using rm::testing::writeScratch;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "(no DataError)";
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

// Fig. 19 recomputed here from Eqs 5-7 with Table 8's t_shear and Table 9's passing typed in
// from the paper (an independent transcription of data/paper), 4 bars, 55 % shearable.
TEST(Pipeline, FromPaperReproducesFig19FromTheEquations) {
  struct Case {
    const char* name;
    double rpm, t_shear;
    std::vector<double> pct;
  };
  const std::vector<Case> fig19 = {{"A_50rpm_50mm", 50, 0.19, {42, 67, 84, 97, 100, 100}},
                                   {"A_50rpm_100mm", 50, 0.22, {51, 68, 87, 100, 100, 100}},
                                   {"A_65rpm_50mm", 65, 0.08, {37, 54, 68, 85, 96, 100}},
                                   {"A_65rpm_100mm", 65, 0.10, {48, 77, 92, 100, 100, 100}}};
  const Prediction p = predict(paperInputs(kPaper));
  ASSERT_EQ(p.residence.size(), 8u);
  double fastest = 1e9;
  std::string fastestName;
  for (const Case& c : fig19) {
    const ResidenceResult* r = nullptr;
    for (const auto& x : p.residence) r = x.curve.condition == c.name ? &x : r;
    ASSERT_NE(r, nullptr) << c.name;
    ASSERT_EQ(r->curve.points.size(), 6u);
    const double cycle = c.t_shear + 60.0 / (c.rpm * 4);
    for (int n = 1; n <= 6; ++n) {
      const auto& pt = r->curve.points[n - 1];
      EXPECT_NEAR(pt.t_res, n * cycle, 1e-12) << c.name << " N=" << n;
      EXPECT_NEAR(pt.fraction_exited, 0.55 * c.pct[n - 1] / 100, 1e-12) << c.name << " N=" << n;
    }
    const double tAll = r->curve.events_to_all_passed * cycle;
    if (tAll < fastest) {
      fastest = tAll;
      fastestName = c.name;
    }
  }
  // Paper, 3.6: material exits quickest for 100 mm ribbons at 65 rpm.
  EXPECT_EQ(fastestName, "A_65rpm_100mm");
  // The paper's shearable fractions are carried through to the limit of each curve.
  EXPECT_DOUBLE_EQ(p.shearable.at("A").fraction, 0.55);
  EXPECT_DOUBLE_EQ(p.shearable.at("B").fraction, 0.39);
  // B was sheared under A's conditions: its t_shear is A's.
  for (const auto& r : p.residence) {
    if (r.formula == "B") {
      EXPECT_EQ(r.shear_conditions[0], 'A') << r.curve.condition;
    }
  }
  EXPECT_TRUE(p.psd.empty());  // the paper gives its sieve results only as figures
}

TEST(Pipeline, ResidenceCsvHasTheDocumentedColumns) {
  const Prediction p = predict(paperInputs(kPaper));
  std::istringstream csv(residenceTimeCsv(p));
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header, "condition,events,t_res_s,fraction_exited");
  EXPECT_EQ(first, "A_50rpm_50mm,1,0.49,0.231");  // 1 x (0.19 + 60/200) s; 0.55 x 0.42
}

// Product PSD from sieve masses chosen so the fractions are known: 8 kg fed, 3 kg above 1 mm,
// 2 kg below 250 um.
TEST(Pipeline, PsdFromSieveDataKnownByConstruction) {
  const std::string sieve = writeScratch("sieve_ok.csv",
                                         "condition,mesh_m,mass_kg\n"
                                         "c1,0.00335,0\nc1,0.001,3\nc1,0.00085,1\nc1,0.0006,1\n"
                                         "c1,0.000425,0.5\nc1,0.00025,0.5\nc1,pan,2\nc1,feed,8\n");
  PredictInputs in;
  in.sieve = sieve;
  const Prediction p = predict(in);
  ASSERT_EQ(p.psd.size(), 1u);
  const auto j = predictionSummaryJson(p);
  EXPECT_DOUBLE_EQ(j["psd"]["c1"]["fraction_above_1mm"].get<double>(), 3.0 / 8);
  EXPECT_DOUBLE_EQ(j["psd"]["c1"]["fraction_below_250um"].get<double>(), 2.0 / 8);
  EXPECT_DOUBLE_EQ(j["psd"]["c1"]["total_kg"].get<double>(), 8.0);
  EXPECT_TRUE(p.residence.empty());
}

// Product fragments sieved by the pipeline: same construction through fragment sizes.
TEST(Pipeline, PsdFromFragmentsKnownByConstruction) {
  const std::string frags = writeScratch("product_ok.csv",
                                         "condition,mass_kg,sieve_size_m\n"
                                         "c2,0.002,0.0018\n"    // 1-3.35 mm
                                         "c2,0.001,0.001\n"     // on 1 mm exactly
                                         "c2,0.001,0.0009\n"    // 850-1000
                                         "c2,0.004,0.0001\n");  // pan
  PredictInputs in;
  in.product_fragments = frags;
  const auto j = predictionSummaryJson(predict(in));
  EXPECT_DOUBLE_EQ(j["psd"]["c2"]["fraction_above_1mm"].get<double>(), 0.375);
  EXPECT_DOUBLE_EQ(j["psd"]["c2"]["fraction_below_250um"].get<double>(), 0.5);
}

// Impact fragments: top 1 kg fits + 1 kg too long; bottom 3 kg fits + 1 kg too long.
TEST(Pipeline, ShearableFractionFromImpactFragmentsWeightedByTheImpactSplit) {
  const std::string frags = writeScratch("impact_frags.csv",
                                         "formula,zone,mass_kg,sieve_size_m,longest_m\n"
                                         "A,top,1,0.005,0.015\nA,top,1,0.01,0.03\n"
                                         "A,bottom,3,0.005,0.02\nA,bottom,1,0.012,0.04\n");
  PredictInputs in;
  in.impact_fragments = frags;
  in.conditions = (kPaper / "table8_mill_conditions.csv").string();
  in.passing = writeScratch("passing_a.csv",
                            "condition,event,cumulative_passing_pct\n"
                            "A_50rpm_50mm,1,50\nA_50rpm_50mm,2,100\n");
  Prediction p = predict(in);
  EXPECT_DOUBLE_EQ(p.shearable.at("A").fraction, 4.0 / 6.0);  // by mass, no split given
  EXPECT_DOUBLE_EQ(p.shearable.at("A").m_impact, 6.0);
  in.impact = (kPaper / "impact_drop_tests.csv").string();  // 25 % top, 75 % bottom
  p = predict(in);
  EXPECT_DOUBLE_EQ(p.shearable.at("A").fraction, 0.25 * 0.5 + 0.75 * 0.75);
  EXPECT_DOUBLE_EQ(p.residence.at(0).curve.points.back().fraction_exited, 0.6875);
}

// The impact stage read from a clumped_mill summary.json (keys as clumped_mill_report.cpp writes
// them): its top fraction weights the impact fragments of each zone.
TEST(Pipeline, ImpactStageFromAClumpedMillSummary) {
  const std::string summary = writeScratch(
      "clumped_summary.json",
      R"({"scene": "clumped_mill", "status": "finished", "n_top": 15, "n_bottom": 35, "top_fraction": 0.3,)"
      R"( "mean_top_speed_m_s": 2.5, "mean_bottom_speed_m_s": 3.9})");
  PredictInputs in;
  in.impact_summary = summary;
  in.impact_fragments = writeScratch("impact_frags2.csv",
                                     "formula,zone,mass_kg,sieve_size_m,longest_m\n"
                                     "A,top,1,0.005,0.015\nA,bottom,1,0.005,0.015\n"
                                     "A,bottom,1,0.012,0.04\n");
  in.conditions = (kPaper / "table8_mill_conditions.csv").string();
  in.passing =
      writeScratch("passing_b.csv", "condition,event,cumulative_passing_pct\nA_50rpm_50mm,1,100\n");
  const Prediction p = predict(in);
  ASSERT_TRUE(p.impact.has_value());
  EXPECT_DOUBLE_EQ(p.impact->top_fraction, 0.3);
  EXPECT_DOUBLE_EQ(p.impact->bottom_speed, 3.9);
  EXPECT_DOUBLE_EQ(p.shearable.at("A").fraction, 0.3 * 1.0 + 0.7 * 0.5);
  in.impact_summary =
      writeScratch("interrupted.json", R"({"scene": "clumped_mill", "status": "interrupted"})");
  EXPECT_HAS(errorOf([&] { predict(in); }), "incomplete run");
  const std::string notClumped = writeScratch("other.json", R"({"scene": "bend"})");
  in.impact_summary = notClumped;
  EXPECT_HAS(errorOf([&] { predict(in); }), "not a clumped_mill summary");
}

struct BadCase {
  const char* what;
  const char* file;
  const char* text;
  std::vector<const char*> expect;  // parts the message must contain
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.what;
}

class BadStageData : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadStageData, NamesFileLineAndColumn) {
  const BadCase& c = GetParam();
  const std::string path = writeScratch(c.file, c.text);
  PredictInputs in = paperInputs(kPaper);
  const std::string f = c.file;
  if (f.rfind("passing", 0) == 0) in.passing = path;
  if (f.rfind("cond", 0) == 0) in.conditions = path;
  if (f.rfind("shear", 0) == 0) in.shearable = path;
  if (f.rfind("impact", 0) == 0) in.impact = path;
  if (f.rfind("sieve", 0) == 0) in.sieve = path;
  if (f.rfind("frag", 0) == 0) {
    in.shearable.clear();
    in.impact_fragments = path;
  }
  const std::string e = errorOf([&] { predict(in); });
  EXPECT_HAS(e, c.file);
  for (const char* part : c.expect) EXPECT_HAS(e, part);
}

INSTANTIATE_TEST_SUITE_P(
    Pipeline, BadStageData,
    ::testing::Values(
        BadCase{"over100",
                "passing_over100.csv",
                "condition,event,cumulative_passing_pct\nA_50rpm_50mm,1,42\nA_50rpm_50mm,2,104\n",
                {"line 3", "cumulative_passing_pct", "over 100 %"}},
        BadCase{"decreasing",
                "passing_decreasing.csv",
                "condition,event,cumulative_passing_pct\nA_50rpm_50mm,1,42\nA_50rpm_50mm,2,30\n",
                {"line 3", "cumulative"}},
        BadCase{"fractions",
                "passing_fractions.csv",
                "condition,event,cumulative_passing_pct\nA_50rpm_50mm,1,0.42\nA_50rpm_50mm,2,1\n",
                {"line 3", "fractions given where"}},
        BadCase{"event gap",
                "passing_gap.csv",
                "condition,event,cumulative_passing_pct\nA_50rpm_50mm,1,42\nA_50rpm_50mm,3,90\n",
                {"line 3", "'event'", "expected event 2"}},
        BadCase{"unknown condition",
                "passing_unknown.csv",
                "condition,event,cumulative_passing_pct\nA_70rpm_50mm,1,42\n",
                {"line 2", "'condition'", "A_70rpm_50mm"}},
        BadCase{"kPa header",
                "cond_kpa.csv",
                "condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_kPa,avg_stress_Pa,"
                "t_shear_s,strain\nA_50rpm_50mm,A,50,4,0.05,26.8,5200,0.19,168\n",
                {"max_stress_kPa", "max_stress_Pa", "other units"}},
        BadCase{"length in mm",
                "cond_mm.csv",
                "condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,avg_stress_Pa,"
                "t_shear_s,strain\nA_50rpm_50mm,A,50,4,50,26800,5200,0.19,168\n",
                {"line 2", "ribbon_length_m", "metres"}},
        BadCase{"zero max stress",
                "cond_zero_stress.csv",
                "condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,avg_stress_Pa,"
                "t_shear_s,strain\nA_50rpm_50mm,A,50,4,0.05,0,0,0,0\n",
                {"line 2", "'max_stress_Pa'", "(0, ", "no shearing event"}},
        BadCase{"zero t_shear",
                "cond_zero_tshear.csv",
                "condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,avg_stress_Pa,"
                "t_shear_s,strain\nA_50rpm_50mm,A,50,4,0.05,26800,5200,0,168\n",
                {"line 2", "'t_shear_s'", "no shearing event"}},
        BadCase{"negative t_shear",
                "cond_negative_tshear.csv",
                "condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,avg_stress_Pa,"
                "t_shear_s,strain\nA_50rpm_50mm,A,50,4,0.05,26800,5200,-0.1,168\n",
                {"line 2", "'t_shear_s'"}},
        BadCase{"null stress",
                "cond_null_stress.csv",
                "condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,avg_stress_Pa,"
                "t_shear_s,strain\nA_50rpm_50mm,A,50,4,0.05,null,null,null,null\n",
                {"line 2", "'max_stress_Pa'", "no value", "no shearing event"}},
        BadCase{"empty t_shear and strain",
                "cond_empty.csv",
                "condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,avg_stress_Pa,"
                "t_shear_s,strain\nA_50rpm_50mm,A,50,4,0.05,26800,5200,,\n",
                {"line 2", "'t_shear_s'", "no value"}},
        BadCase{"zero strain",
                "cond_zero_strain.csv",
                "condition,formula,speed_rpm,bars,ribbon_length_m,max_stress_Pa,avg_stress_Pa,"
                "t_shear_s,strain\nA_50rpm_50mm,A,50,4,0.05,26800,5200,0.19,0\n",
                {"line 2", "'strain'", "no shearing event"}},
        BadCase{"shearable over 100",
                "shear_over.csv",
                "formula,shearable_pct\nA,155\nB,39\n",
                {"line 2", "shearable_pct"}},
        BadCase{"impact not adding up",
                "impact_sum.csv",
                "zone,fraction,speed_m_s\ntop,0.3,2.75\nbottom,0.75,4\n",
                {"line 3", "'fraction'", "add up to 1.05"}},
        BadCase{"sieve masses do not add up",
                "sieve_sum.csv",
                "condition,mesh_m,mass_kg\nc,0.00335,0\nc,0.001,3\nc,0.00085,1\nc,0.0006,1\n"
                "c,0.000425,0.5\nc,0.00025,0.5\nc,pan,2\nc,feed,9\n",
                {"line 9", "'mass_kg'", "add up to 8"}},
        BadCase{"sieve mesh in um",
                "sieve_um.csv",
                "condition,mesh_m,mass_kg\nc,1000,3\n",
                {"line 2", "'mesh_m'", "um or mm"}},
        BadCase{"sieve mesh missing",
                "sieve_missing.csv",
                "condition,mesh_m,mass_kg\nc,0.00335,0\nc,0.001,3\nc,pan,2\n",
                {"line 4", "no row for mesh 0.00085"}},
        BadCase{"fragment columns swapped",
                "frag_swap.csv",
                "formula,zone,mass_kg,sieve_size_m,longest_m\nA,top,0.001,0.03,0.005\n",
                {"line 2", "longest_m", "swapped"}},
        BadCase{"fragment size in mm",
                "frag_mm.csv",
                "formula,zone,mass_kg,sieve_size_m,longest_m\nA,top,0.001,5,30\n",
                {"line 2", "sieve_size_m", "metres"}},
        BadCase{"ragged line",
                "passing_ragged.csv",
                "condition,event,cumulative_passing_pct\nA_50rpm_50mm,1\n",
                {"line 2", "2 fields"}}),
    [](const ::testing::TestParamInfo<BadCase>& param) {
      std::string name = param.param.what;
      for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST(Pipeline, MissingStagesAreNamed) {
  PredictInputs in;
  EXPECT_HAS(errorOf([&] { predict(in); }), "nothing to predict");
  in.passing = (kPaper / "table9_passing.csv").string();
  EXPECT_HAS(errorOf([&] { predict(in); }), "missing stage");
  in.conditions = (kPaper / "table8_mill_conditions.csv").string();
  const std::string e = errorOf([&] { predict(in); });
  EXPECT_HAS(e, "missing stage");
  EXPECT_HAS(e, "shearable");
  in.shearable = writeScratch("shear_only_a.csv", "formula,shearable_pct\nA,55\n");
  EXPECT_HAS(errorOf([&] { predict(in); }), "formula 'B'");
  in.annulus_width = 20;  // mm given where metres are expected
  EXPECT_HAS(errorOf([&] { predict(in); }), "in metres");
  in.annulus_width = kShearCellAnnulusWidth;
  in.passing = "no_such_file.csv";
  EXPECT_HAS(errorOf([&] { predict(in); }), "no_such_file.csv: file not found");
}

// The executable: --from-paper writes the documented outputs; bad input exits non-zero and
// writes nothing.
TEST(PredictExecutable, FromPaperAndBadInput) {
  const fs::path out = scratchDir() / "exe_ok";
  fs::remove_all(out);
  const std::string exe = PREDICT_EXE;
  ASSERT_EQ(std::system((exe + " --quiet --from-paper --out " + out.string()).c_str()), 0);
  EXPECT_TRUE(fs::exists(out / "residence_time.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  const fs::path bad = scratchDir() / "exe_bad";
  fs::remove_all(bad);
  const std::string over = writeScratch(
      "passing_exe.csv", "condition,event,cumulative_passing_pct\nA_50rpm_50mm,1,142\n");
  const int rc = std::system(
      (exe + " --quiet --from-paper --passing " + over + " --out " + bad.string() + " 2>/dev/null")
          .c_str());
  EXPECT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_FALSE(fs::exists(bad / "summary.json"));
}

// A path that is not UTF-8 cannot be recorded in summary.json: refused with 2, the option
// named, before anything is written (no folder, no CSV beside a missing summary).
TEST(PredictExecutable, PathsThatAreNotUtf8AreRefusedBeforeAnythingIsWritten) {
  const std::string exe = PREDICT_EXE;
  auto run = [&](const std::string& args, std::string* err) {
    const fs::path log = scratchDir() / "utf8.log";
    const int rc = std::system((exe + " --quiet " + args + " 2>" + log.string()).c_str());
    std::ifstream in(log);
    *err = std::string(std::istreambuf_iterator<char>(in), {});
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  const fs::path badOut = scratchDir() / "out_\xff";
  fs::remove_all(badOut);
  std::string err;
  EXPECT_EQ(run("--from-paper --out '" + badOut.string() + "'", &err), 2);
  EXPECT_HAS(err, "--out");
  EXPECT_HAS(err, "UTF-8");
  EXPECT_HAS(err, "\\xFF");
  EXPECT_FALSE(fs::exists(badOut));

  // A stage file whose name is not UTF-8 (the file itself is fine).
  const fs::path badFile = scratchDir() / "table9_\xfe.csv";
  fs::copy_file(kPaper / "table9_passing.csv", badFile, fs::copy_options::overwrite_existing);
  const fs::path out = scratchDir() / "utf8_out";
  fs::remove_all(out);
  EXPECT_EQ(run("--from-paper --passing '" + badFile.string() + "' --out " + out.string(), &err),
            2);
  EXPECT_HAS(err, "--passing");
  EXPECT_HAS(err, "UTF-8");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_THROW(requireUtf8Path("--x", "a\xc3("), DataError);  // a cut multi-byte sequence
  EXPECT_NO_THROW(requireUtf8Path("--x", "r\xc3\xa9sultats/\xe2\x82\xac"));
}

// A summary.json is checked like any stage file: ranges, counts, the whole file, and that it
// belongs to the config.yaml beside it.
TEST(Pipeline, ImpactSummaryIsRangeCheckedAndMatchedToItsConfig) {
  auto summaryError = [](const std::string& name, const std::string& json) {
    const fs::path dir = scratchDir() / name;
    fs::create_directories(dir);
    std::ofstream(dir / "summary.json") << json;
    return errorOf([&] { readClumpedMillSummary((dir / "summary.json").string()); });
  };
  const std::string head = R"({"scene": "clumped_mill", "status": "finished", )";
  EXPECT_HAS(summaryError("s7", head + R"("n_top": 1, "n_bottom": 0, "top_fraction": 7,)"
                                       R"( "mean_top_speed_m_s": -2})"),
             "key 'top_fraction': 7 is outside the allowed range [0, 1]");
  EXPECT_HAS(
      summaryError("sneg", head + R"("n_top": 1, "n_bottom": 1, "top_fraction": 0.5,)"
                                  R"( "mean_top_speed_m_s": -2, "mean_bottom_speed_m_s": 3})"),
      "key 'mean_top_speed_m_s': -2 is outside the allowed range [0, 50]");
  EXPECT_HAS(
      summaryError("sfrac", head + R"("n_top": 1, "n_bottom": 3, "top_fraction": 0.5,)"
                                   R"( "mean_top_speed_m_s": 2, "mean_bottom_speed_m_s": 3})"),
      "is not n_top / (n_top + n_bottom) = 1 / 4");
  const std::string good = head + R"("n_top": 0, "n_bottom": 2, "top_fraction": 0,)"
                                  R"( "mean_top_speed_m_s": null, "mean_bottom_speed_m_s": 3.6,)"
                                  R"( "run_id": "r1"})";
  EXPECT_HAS(summaryError("strail", good + "\n{}\n"), "not valid JSON");
  EXPECT_EQ(summaryError("sgood", good), "(no DataError)");  // null speed of an empty zone
  // The summary of one run beside the config.yaml of another.
  const fs::path mixed = scratchDir() / "smixed";
  fs::create_directories(mixed);
  std::ofstream(mixed / "config.yaml") << "# run_id: r2\nrun:\n  seed: 2\n";
  EXPECT_HAS(summaryError("smixed", good), "run_id 'r1' differs from 'r2'");
  EXPECT_HAS(errorOf([&] { readClumpedMillSummary(scratchDir().string()); }), "is a folder");
}

TEST(Pipeline, PsdOfAnUnknownConditionIsAnError) {
  PredictInputs in = paperInputs(kPaper);
  in.product_fragments = writeScratch("frags_unknown.csv",
                                      "condition,mass_kg,sieve_size_m\nA_50rpm_5mm,0.001,0.002\n");
  EXPECT_HAS(errorOf([&] { predict(in); }),
             "frags_unknown.csv: condition 'A_50rpm_5mm' is not a condition of");
  in.product_fragments.clear();
  std::string sieve = "condition,mesh_m,mass_kg\n";
  for (const char* m : {"3.35e-3", "1e-3", "850e-6", "600e-6", "425e-6", "250e-6", "pan"}) {
    sieve += std::string("nope,") + m + ",0.1\n";
  }
  in.sieve = writeScratch("sieve_unknown.csv", sieve);
  EXPECT_HAS(errorOf([&] { predict(in); }), "sieve_unknown.csv: condition 'nope'");
}

TEST(CsvTable, ByteOrderMarkFoldersUnitsAndHugeIntegers) {
  const CsvTable bom = CsvTable::parse("\xEF\xBB\xBFzone,fraction\ntop,1\n", "bom.csv");
  EXPECT_EQ(bom.column("zone"), 0u);
  EXPECT_HAS(errorOf([&] { CsvTable::read(scratchDir().string()); }), "is a folder, not a CSV");
  const CsvTable mm = CsvTable::parse("zone,fraction,speed_mm_s\ntop,1,2500\n", "mm.csv");
  EXPECT_HAS(errorOf([&] { mm.column("speed_m_s"); }),
             "column 'speed_mm_s' is in other units than this format uses: give 'speed_m_s'");
  const CsvTable big = CsvTable::parse("event\n99999999999\n", "big.csv");
  EXPECT_HAS(errorOf([&] { big.integer(0, 0, 1, 100000); }),
             "99999999999 is outside the allowed range [1, 100000]");
}

TEST(FinesModel, ListsMapsDuplicatesAndFoldersAreRefused) {
  const std::string base =
      "model: power_law_attrition\nK: 0.1\nstress_exponent: 1\nstrain_exponent: 1\n"
      "stress_ref_Pa: 1000\nfines_size_m: 100.0e-6\ncalibrated: false\n";
  EXPECT_EQ(errorOf([&] { readAttritionLaw(writeScratch("fm_ok.yaml", base)); }), "(no DataError)");
  EXPECT_HAS(errorOf([&] { readAttritionLaw(writeScratch("fm_list.yaml", base + "K: [1, 2]\n")); }),
             "fm_list.yaml:line 8: key 'K' is given twice (first on line 2)");
  std::string listed = base;
  listed.replace(listed.find("K: 0.1"), 6, "K: [1, 2]");
  EXPECT_HAS(errorOf([&] { readAttritionLaw(writeScratch("fm_list2.yaml", listed)); }),
             "key 'K': must be a single value");
  std::string mapped = base;
  mapped.replace(mapped.find("model: power_law_attrition"), 26, "model: {a: 1}");
  EXPECT_HAS(errorOf([&] { readAttritionLaw(writeScratch("fm_map.yaml", mapped)); }),
             "key 'model': must be a single value");
  EXPECT_HAS(errorOf([&] { readAttritionLaw(writeScratch("fm_key.yaml", "{[a]: 1}\n")); }),
             "a key must be a plain name");
  EXPECT_HAS(errorOf([&] { readAttritionLaw(scratchDir().string()); }), "is a folder");
}

}  // namespace
}  // namespace rm
