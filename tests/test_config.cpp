#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "bend_test/bend_test.hpp"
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
  // The explicit density wins over formula B's, whatever the order in the file.
  EXPECT_EQ(spec.formula, Formula::B);
  EXPECT_DOUBLE_EQ(spec.resolvedRibbon().density, 5000.0);
  EXPECT_DOUBLE_EQ(spec.mill.speed_rpm, 65.0);
  EXPECT_EQ(spec.feeder.position, ReleasePosition::Spread);
}

TEST(Config, FormulaSetsTable2Density) {
  ClumpedMillSpec spec;
  ParamSet p;
  spec.registerParams(p);
  p.readAssignment("ribbon.formula=B");
  p.apply();
  EXPECT_DOUBLE_EQ(spec.resolvedRibbon().density, 7000.0);
}

// The formula's values follow it in code, without any other call: the scene resolves them.
TEST(Config, FormulaInCodeGivesItsValues) {
  ClumpedMillSpec mill;
  mill.formula = Formula::B;
  EXPECT_DOUBLE_EQ(mill.resolvedRibbon().density, 7000.0);
  mill.feeder.ribbon_count = 1;
  EXPECT_DOUBLE_EQ(ClumpedMillScene(mill).clump().spec().density, 7000.0);
  mill.ribbon.density = 5000.0;  // set: kept whatever the formula
  EXPECT_DOUBLE_EQ(mill.resolvedRibbon().density, 5000.0);

  BendTestSpec bend;
  bend.formula = Formula::B;
  const RibbonSpec r = bend.resolvedRibbon();
  EXPECT_DOUBLE_EQ(r.sphere_radius, 0.45e-3);
  EXPECT_DOUBLE_EQ(r.width, 26e-3);
  EXPECT_DOUBLE_EQ(r.density, 7000.0);
  EXPECT_DOUBLE_EQ(bend.resolvedBond().youngs_modulus, 300e6);
  EXPECT_DOUBLE_EQ(bend.resolvedBond().compressive_strength, 4.5e6);
  bend.ribbon.width = 1.8e-3;
  bend.bond_overrides.tensile_strength = 1e7;
  EXPECT_DOUBLE_EQ(bend.resolvedRibbon().sphere_radius, 0.45e-3);
  EXPECT_DOUBLE_EQ(bend.resolvedRibbon().width, 1.8e-3);
  EXPECT_DOUBLE_EQ(bend.resolvedBond().shear_strength, 1e7);  // follows the tensile strength
  BendTestScene scene(bend);
  EXPECT_DOUBLE_EQ(scene.ribbon().spec().sphere_radius, 0.45e-3);
  EXPECT_EQ(scene.ribbon().spec().spheresWide(), 2);
  // A value put in the bond itself would be replaced by the formula's: refused.
  bend.bond.youngs_modulus = 1e8;
  EXPECT_THROW(bend.resolvedBond(), std::logic_error);
}

// A written config lists the formula's values as comments, so read back with another formula
// it gives that formula's values, and keeps what the user set.
TEST(Config, WrittenConfigDoesNotPinFormulaValues) {
  BendTestSpec a;
  std::string yaml;
  {
    ParamSet p;
    a.registerParams(p);
    p.readAssignment("ribbon.length=0.03");
    p.apply();
    yaml = p.toYaml("test");
  }
  EXPECT_NE(yaml.find("  # sphere_radius: 9e-04  # m;"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("unset: follows ribbon.formula"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("\n  length: 0.03  # m;"), std::string::npos) << yaml;
  const auto file = writeScratch("rm_cfg_written.yaml", yaml);
  BendTestSpec b;
  ParamSet p;
  b.registerParams(p);
  p.readYamlFile(file);
  p.readAssignment("ribbon.formula=B");
  p.apply();
  EXPECT_DOUBLE_EQ(b.resolvedRibbon().sphere_radius, 0.45e-3);
  EXPECT_DOUBLE_EQ(b.resolvedRibbon().density, 7000.0);
  EXPECT_DOUBLE_EQ(b.resolvedRibbon().length, 0.03);
  EXPECT_DOUBLE_EQ(b.resolvedBond().youngs_modulus, 300e6);
  EXPECT_DOUBLE_EQ(b.resolvedBond().tensile_strength, 4.5e6);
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
