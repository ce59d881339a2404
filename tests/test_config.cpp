#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "clumped_mill/clumped_mill.hpp"
#include "core/config.hpp"
#include "scratch_dir.hpp"

namespace rm {
namespace {

using rm::testing::writeScratch;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, YamlAndSetOverrideDefaultsInRegistrationOrder) {
  ClumpedMillSpec spec;
  ParamSet p;
  spec.registerParams(p);
  const auto file = writeScratch(
      "rm_cfg_ok.yaml", "ribbon:\n  density: 5000\n  formula: B\nmill:\n  speed_rpm: 65\n");
  p.readYamlFile(file);
  p.readAssignment("feeder.position=spread");
  p.apply();
  // formula B is applied first (registration order) and then the explicit density wins.
  EXPECT_EQ(spec.formula, Formula::B);
  EXPECT_DOUBLE_EQ(spec.ribbon.density, 5000.0);
  EXPECT_DOUBLE_EQ(spec.mill.speed_rpm, 65.0);
  EXPECT_EQ(spec.feeder.position, ReleasePosition::Spread);
}

TEST(Config, FormulaSetsTable2Density) {
  ClumpedMillSpec spec;
  ParamSet p;
  spec.registerParams(p);
  p.readAssignment("ribbon.formula=B");
  p.apply();
  EXPECT_DOUBLE_EQ(spec.ribbon.density, 7000.0);
}

TEST(Config, BadInputNamesFileKeyAndRange) {
  ClumpedMillSpec spec;
  ParamSet p;
  spec.registerParams(p);
  const auto unknown = writeScratch("rm_cfg_unknown.yaml", "mill:\n  sped_rpm: 50\n");
  std::string e = errorOf([&] { p.readYamlFile(unknown); });
  EXPECT_NE(e.find("rm_cfg_unknown.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("mill.sped_rpm"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'mill.speed_rpm'"), std::string::npos) << e;

  const auto range = writeScratch("rm_cfg_range.yaml", "mill:\n  speed_rpm: 5000\n");
  e = errorOf([&] {
    p.readYamlFile(range);
    p.apply();
  });
  EXPECT_NE(e.find("rm_cfg_range.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("mill.speed_rpm"), std::string::npos) << e;
  EXPECT_NE(e.find("[1, 300]"), std::string::npos) << e;

  e = errorOf([&] {
    p.readAssignment("feeder.ribbon_count=many");
    p.apply();
  });
  EXPECT_NE(e.find("feeder.ribbon_count"), std::string::npos) << e;
  EXPECT_NE(e.find("not an integer"), std::string::npos) << e;

  e = errorOf([&] {
    p.readAssignment("feeder.position=middle");
    p.apply();
  });
  EXPECT_NE(e.find("centre | spread"), std::string::npos) << e;

  e = errorOf([&] { p.readYamlFile("/nonexistent/cfg.yaml"); });
  EXPECT_NE(e.find("not found"), std::string::npos) << e;

  const auto list = writeScratch("rm_cfg_list.yaml", "mill:\n  speed_rpm: [50, 65]\n");
  e = errorOf([&] { p.readYamlFile(list); });
  EXPECT_NE(e.find("mill.speed_rpm"), std::string::npos) << e;
}

TEST(Config, ResolvedYamlReadsBackToTheSameValues) {
  ClumpedMillSpec spec;
  spec.mill.speed_rpm = 65.0;
  spec.feeder.orientation = ReleaseOrientation::RandomYaw;
  spec.seed = 12345678901234ull;
  ParamSet p;
  spec.registerParams(p);
  const auto file = writeScratch("rm_cfg_roundtrip.yaml", p.toYaml("test"));
  ClumpedMillSpec back;
  ParamSet q;
  back.registerParams(q);
  q.readYamlFile(file);
  q.apply();
  EXPECT_EQ(q.toYaml("test"), p.toYaml("test"));
  EXPECT_DOUBLE_EQ(back.mill.speed_rpm, 65.0);
  EXPECT_EQ(back.feeder.orientation, ReleaseOrientation::RandomYaw);
  EXPECT_EQ(back.seed, 12345678901234ull);
}

// yaml-cpp accepts these silently or throws from deep inside; each must be one message
// naming the file, the line and the key.
TEST(Config, YamlListOrMapKeysAndDuplicateKeysAreRefused) {
  ClumpedMillSpec spec;
  ParamSet p;
  spec.registerParams(p);
  std::string e =
      errorOf([&] { p.readYamlFile(writeScratch("rm_cfg_listkey.yaml", "{[a]: 1}\n")); });
  EXPECT_NE(e.find("rm_cfg_listkey.yaml:line 1: a key must be a plain name"), std::string::npos)
      << e;
  e = errorOf([&] { p.readYamlFile(writeScratch("rm_cfg_mapkey.yaml", "mill:\n  {a: 1}: 2\n")); });
  EXPECT_NE(e.find("line 2: a key must be a plain name (under 'mill')"), std::string::npos) << e;
  e = errorOf([&] {
    p.readYamlFile(writeScratch("rm_cfg_dup.yaml", "mill:\n  speed_rpm: 50\n  speed_rpm: 65\n"));
  });
  EXPECT_NE(e.find("rm_cfg_dup.yaml:line 3: key 'mill.speed_rpm' is given twice (first on line 2)"),
            std::string::npos)
      << e;
  e = errorOf([&] {
    p.readYamlFile(
        writeScratch("rm_cfg_dup2.yaml", "mill:\n  speed_rpm: 50\nmill:\n  bar_count: 4\n"));
  });
  EXPECT_NE(e.find("key 'mill' is given twice (first on line 1)"), std::string::npos) << e;
}

TEST(Config, AHugeIntegerIsOutOfRangeNotNotAnInteger) {
  ClumpedMillSpec spec;
  ParamSet p;
  spec.registerParams(p);
  for (const char* v : {"99999999999", "99999999999999999999999"}) {
    p.readAssignment(std::string("feeder.ribbon_count=") + v);
    const std::string e = errorOf([&] { p.apply(); });
    EXPECT_NE(e.find(std::string(v) + " is out of range [1, "), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace rm
