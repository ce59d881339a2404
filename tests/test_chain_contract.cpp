// The chain's stage configurations against its scenes' specs, without running a scene. Each
// stage's --config (its spec built in code, written by the spec's registerParams) with its
// --set assignments resolves, through the spec's keys as the scene's command line resolves
// it, to the configuration that the key=value assignments the chain passed before its stages
// were typed gave (spelled out below): the stages' config.yaml, and so the chain's reuse of
// a finished stage, are unchanged. And every key the chain still names as text
// (chain/stage_contract.hpp) is one its stage's spec registers.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bonded_mill/bonded_mill_spec.hpp"
#include "chain/simulated_chain.hpp"
#include "chain/stage_contract.hpp"
#include "clumped_mill/clumped_mill_spec.hpp"
#include "core/config.hpp"
#include "drop/drop_spec.hpp"
#include "scratch_dir.hpp"
#include "shear_cell/shear_cell_spec.hpp"

namespace {

using rm::ParamSet;

// A scene's resolved configuration, of its spec's keys only (the renderer's are the scene
// executable's): from a --config file ("" for none), --set assignments and --seed.
template <class Spec>
std::string resolved(const std::string& configFile, const std::vector<std::string>& sets,
                     std::uint64_t seed) {
  Spec spec;
  ParamSet p;
  spec.registerParams(p);
  if (!configFile.empty()) p.readYamlFile(configFile);
  for (const auto& s : sets) {
    if (p.has(s.substr(0, s.find('=')))) p.readAssignment(s);
  }
  p.readAssignment("run.seed=" + std::to_string(seed), "--seed");
  p.apply();
  return p.toYaml("resolved");
}

rm::ChainSpec smallChain() {
  rm::ChainSpec c;
  c.formula = "B";
  c.speed_rpm = 65;
  c.ribbon_length = 0.1;
  c.seed = 9;
  c.clumped_ribbons = 7;
  c.drop_ribbons = 3;
  c.mill_ribbons = 2;
  c.mill_duration = 0.5;
  c.cell_max_events = 4;
  c.stage_sets = {"bonded_mill:mill.bar_trough_gap=0.002", "shear_cell:sieve.aperture=0.004"};
  return c;
}

template <class Spec>
void expectSameAsUntyped(const rm::ChainStage& stage, const std::vector<std::string>& untyped) {
  SCOPED_TRACE(stage.name);
  const rm::StageConfig config = stage.preview ? stage.preview() : stage.config();
  ASSERT_FALSE(config.yaml.empty());
  const std::string file = rm::testing::writeScratch(stage.name + ".yaml", config.yaml);
  EXPECT_EQ(resolved<Spec>(file, config.sets, stage.seed), resolved<Spec>("", untyped, stage.seed));
  // The renderer's key stays an assignment: the spec does not own it.
  EXPECT_NE(std::find(config.sets.begin(), config.sets.end(), "render.enabled=false"),
            config.sets.end());
}

}  // namespace

TEST(ChainContract, TypedStagesResolveAsTheirKeyValueAssignmentsDid) {
  const auto stages = rm::chainStages(smallChain(), rm::testing::scratchDir() / "chain");
  ASSERT_EQ(stages.size(), 5u);
  const std::vector<std::string> common = {"ribbon.formula=B", "ribbon.length=0.1"};
  auto with = [&common](std::vector<std::string> sets) {
    sets.insert(sets.begin(), common.begin(), common.end());
    return sets;
  };
  {
    SCOPED_TRACE("clumped_mill");
    const rm::StageConfig config = stages[0].config();
    const std::string file = rm::testing::writeScratch("clumped.yaml", config.yaml);
    EXPECT_TRUE(config.sets.empty());
    EXPECT_EQ(
        resolved<rm::ClumpedMillSpec>(file, config.sets, 9),
        resolved<rm::ClumpedMillSpec>("", with({"mill.speed_rpm=65", "feeder.ribbon_count=7"}), 9));
  }
  expectSameAsUntyped<rm::BondedMillSpec>(
      stages[1], with({"mill.speed_rpm=65", "release.ribbon_count=2", "run.duration=0.5",
                       "mill.bar_trough_gap=0.002"}));
  expectSameAsUntyped<rm::DropTestSpec>(
      stages[2], with({"impact.speed=2.75", "impact.zone=top", "impact.ribbons=3"}));
  expectSameAsUntyped<rm::DropTestSpec>(
      stages[3], with({"impact.speed=4", "impact.zone=bottom", "impact.ribbons=3"}));
  expectSameAsUntyped<rm::ShearCellSpec>(
      stages[4], {"ribbon.formula=B", "load.condition=B_65rpm_100mm", "load.normal_stress=26800",
                  "load.strain=168", "run.max_events=4", "load.speed=0.05", "load.ramp_time=0.02",
                  "sieve.aperture=0.004"});
}

TEST(ChainContract, EveryKeyTheChainNamesIsItsSpecs) {
  namespace cc = rm::chain_contract;
  // Registered into a ParamSet that holds pointers into the spec: keep each spec alive.
  rm::ClumpedMillSpec clumped;
  rm::BondedMillSpec mill;
  rm::DropTestSpec drop;
  rm::ShearCellSpec cell;
  ParamSet c, m, d, s;
  clumped.registerParams(c);
  mill.registerParams(m);
  drop.registerParams(d);
  cell.registerParams(s);
  for (const ParamSet* p : {&c, &m, &d, &s}) {
    EXPECT_TRUE(p->has(cc::all::kSeed));
    EXPECT_TRUE(p->has(cc::all::kFormula));
  }
  for (const ParamSet* p : {&c, &m, &d}) EXPECT_TRUE(p->has(cc::all::kRibbonLength));
  EXPECT_FALSE(s.has(cc::all::kRibbonLength));
  for (const char* k : {cc::clumped_mill::kSpeed, cc::clumped_mill::kRibbonCount}) {
    EXPECT_TRUE(c.has(k)) << k;
  }
  for (const char* k :
       {cc::bonded_mill::kSpeed, cc::bonded_mill::kRibbonCount, cc::bonded_mill::kDuration}) {
    EXPECT_TRUE(m.has(k)) << k;
  }
  for (const char* k : {cc::drop_test::kSpeed, cc::drop_test::kZone, cc::drop_test::kRibbons}) {
    EXPECT_TRUE(d.has(k)) << k;
  }
  for (const char* k :
       {cc::shear_cell::kCondition, cc::shear_cell::kNormalStress, cc::shear_cell::kStrain,
        cc::shear_cell::kFeedCsv, cc::shear_cell::kMaxEvents}) {
    EXPECT_TRUE(s.has(k)) << k;
  }
  // The renderer's key is the scene executables', never a spec's.
  for (const ParamSet* p : {&c, &m, &d, &s}) EXPECT_FALSE(p->has(cc::all::kRenderEnabled));
}
