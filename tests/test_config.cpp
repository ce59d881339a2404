#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "bend/bend.hpp"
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

// A key given twice within one place is refused, whatever the form: nested and dotted in one
// file, a second YAML document, --set twice, --seed beside --set of the seed key. Each message
// names both places.
TEST(Config, AKeyGivenTwiceInOnePlaceIsRefusedNamingBoth) {
  ClumpedMillSpec spec;
  ParamSet p;
  spec.registerParams(p);
  std::string e = errorOf([&] {
    p.readYamlFile(
        writeScratch("rm_cfg_dotted.yaml", "mill:\n  speed_rpm: 50\nmill.speed_rpm: 60\n"));
  });
  EXPECT_NE(
      e.find("rm_cfg_dotted.yaml:line 3: key 'mill.speed_rpm' is given twice (first on line 2)"),
      std::string::npos)
      << e;
  e = errorOf([&] {
    p.readYamlFile(
        writeScratch("rm_cfg_docs.yaml", "mill:\n  speed_rpm: 50\n---\nmill:\n  speed_rpm: 60\n"));
  });
  EXPECT_NE(
      e.find("rm_cfg_docs.yaml:line 5: key 'mill.speed_rpm' is given twice (first on line 2)"),
      std::string::npos)
      << e;
  ParamSet q;
  spec.registerParams(q);
  q.readAssignment("mill.speed_rpm=50");
  e = errorOf([&] { q.readAssignment("mill.speed_rpm=60"); });
  EXPECT_NE(e.find("key 'mill.speed_rpm' is given twice: --set mill.speed_rpm=50 and --set "
                   "mill.speed_rpm=60"),
            std::string::npos)
      << e;
  ParamSet r;
  spec.registerParams(r);
  r.readAssignment("run.seed=5", "--seed");
  e = errorOf([&] { r.readAssignment("run.seed=7"); });
  EXPECT_NE(e.find("key 'run.seed' is given twice: --seed 5 and --set run.seed=7"),
            std::string::npos)
      << e;
  // A file and then --set, or two files: the later one wins (not a duplicate).
  ParamSet s;
  spec.registerParams(s);
  s.readYamlFile(writeScratch("rm_cfg_one.yaml", "mill:\n  speed_rpm: 50\n  bar_count: 3\n"));
  s.readYamlFile(writeScratch("rm_cfg_two.yaml", "mill:\n  speed_rpm: 60\n"));
  s.readAssignment("feeder.ribbon_count=7");
  s.apply();
  EXPECT_DOUBLE_EQ(spec.mill.speed_rpm, 60.0);
  EXPECT_EQ(spec.mill.bar_count, 3);
  EXPECT_EQ(spec.feeder.ribbon_count, 7);
  ParamSet t;
  spec.registerParams(t);
  t.readYamlFile(writeScratch("rm_cfg_three.yaml", "mill:\n  speed_rpm: 50\n"));
  t.readAssignment("mill.speed_rpm=65");
  t.apply();
  EXPECT_DOUBLE_EQ(spec.mill.speed_rpm, 65.0);
}

// Value errors from a file name the line as well as the file, the key and the allowed range;
// an echoed value is cut short.
TEST(Config, ValueErrorsNameTheLineAndCutLongValues) {
  ClumpedMillSpec spec;
  ParamSet p;
  spec.registerParams(p);
  for (const char* v : {".nan", "-5", "fast"}) {
    p.readYamlFile(writeScratch("rm_cfg_value.yaml",
                                std::string("mill:\n  bar_count: 4\n  speed_rpm: ") + v + "\n"));
    const std::string e = errorOf([&] { p.apply(); });
    EXPECT_NE(e.find("rm_cfg_value.yaml:line 3: key 'mill.speed_rpm': "), std::string::npos) << e;
    EXPECT_NE(e.find("[1, 300]"), std::string::npos) << e;
  }
  std::string e = errorOf([&] {
    p.readYamlFile(writeScratch("rm_cfg_null.yaml", "mill:\n  bar_count: 4\n  speed_rpm:\n"));
  });
  EXPECT_NE(e.find("rm_cfg_null.yaml:line 3: key 'mill.speed_rpm' has no value"), std::string::npos)
      << e;
  EXPECT_NE(e.find("[1, 300]"), std::string::npos) << e;
  e = errorOf([&] {
    p.readYamlFile(writeScratch("rm_cfg_unk.yaml", "mill:\n  bar_count: 4\n  sped_rpm: 5\n"));
  });
  EXPECT_NE(e.find("rm_cfg_unk.yaml:line 3: unknown key 'mill.sped_rpm'"), std::string::npos) << e;
  const std::string digits(100000, '9');
  for (const std::string& v : {digits, "1000." + digits, "x" + digits}) {
    ParamSet q;
    spec.registerParams(q);
    q.readAssignment("mill.speed_rpm=" + v);
    e = errorOf([&] { q.apply(); });
    EXPECT_LT(e.size(), 300u) << e.substr(0, 300);
    EXPECT_NE(e.find("…"), std::string::npos) << e.substr(0, 300);
    ParamSet r;
    spec.registerParams(r);
    e = errorOf([&] { r.readAssignment("mill." + v + "=1"); });
    EXPECT_LT(e.size(), 300u) << e.substr(0, 300);
  }
}

// Keys registered out of map order are written with each map once, and text values are quoted
// and escaped so that they read back unchanged.
TEST(Config, WrittenYamlHasEachMapOnceAndEscapedText) {
  double x = 1, y = 2, z = 3;
  std::string path = "fr\\tx.csv 'q' #", other = "a\tb\\";
  auto reg = [&](ParamSet& p) {
    p.real("a.x", &x, "m", "x", 0, 10);
    p.real("b.y", &y, "m", "y", 0, 10);
    p.text("a.path", &path, "a path");
    p.real("a.c.z", &z, "m", "z", 0, 10);
    p.text("b.other", &other, "another");
  };
  ParamSet p;
  reg(p);
  const std::string yaml = p.toYaml("test");
  EXPECT_EQ(yaml.find("\na:\n"), yaml.rfind("\na:\n")) << yaml;
  EXPECT_EQ(yaml.find("\nb:\n"), yaml.rfind("\nb:\n")) << yaml;
  const std::string keepPath = path, keepOther = other;
  path = other = "";
  x = y = z = 0;
  ParamSet q;
  reg(q);
  q.readYamlFile(writeScratch("rm_cfg_escape.yaml", yaml));
  q.apply();
  EXPECT_EQ(path, keepPath);
  EXPECT_EQ(other, keepOther);
  EXPECT_DOUBLE_EQ(x, 1);
  EXPECT_DOUBLE_EQ(y, 2);
  EXPECT_DOUBLE_EQ(z, 3);
  EXPECT_EQ(q.toYaml("test"), yaml);
}

}  // namespace
}  // namespace rm
