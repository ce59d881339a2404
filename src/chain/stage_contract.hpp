// The names through which the chain still talks to the scenes as text, in one place. The rest
// is typed: each stage's configuration is its scene's spec (scenes/<scene>/<scene>_spec.hpp),
// built in code and written as the stage's --config by the spec's own registerParams, and the
// output files it reads are the spec headers' constants (kMillConditionsFile,
// kDropFragmentsFile, kDropImpactFragmentsFile, kCellShearEventsFile), so a field or file
// renamed in a scene breaks the chain's build. What is left here has no typed counterpart:
//   - the keys the chain sets itself, by name: a --stage-set STAGE:key=value of one is
//     refused (chainOwner in simulated_chain.cpp); test_chain_contract checks that each is
//     registered by its stage's spec;
//   - the renderer's key, registered by the scene executables' OutputSpec, not by a spec;
//   - the summary.json file and the summary fields the chain reads (written by the scenes'
//     mains and run code as JSON, with no constants of their own);
//   - the column of a drop test's fragments.csv the cell's feed is filtered by.
#pragma once

namespace rm::chain_contract {

// Keys shared by every stage (run/scene_cli.hpp: --seed sets the seed key).
namespace all {
inline constexpr const char* kSeed = "run.seed";
inline constexpr const char* kFormula = "ribbon.formula";
inline constexpr const char* kRibbonLength = "ribbon.length";  // not the shear cell's
// The renderer's key (render/scene_outputs.hpp, registered by the scene executables, not by
// their specs): drop_test and shear_cell write frames unless it is false.
inline constexpr const char* kRenderEnabled = "render.enabled";
}  // namespace all

// Every scene folder: the scene's summary (run/scene_cli.hpp, writeRunSummary).
inline constexpr const char* kSummaryFile = "summary.json";

namespace clumped_mill {
inline constexpr const char* kSpeed = "mill.speed_rpm";
inline constexpr const char* kRibbonCount = "feeder.ribbon_count";
// summary.json
inline constexpr const char* kTopFraction = "top_fraction";
inline constexpr const char* kMeanTopSpeed = "mean_top_speed_m_s";
inline constexpr const char* kMeanBottomSpeed = "mean_bottom_speed_m_s";
}  // namespace clumped_mill

namespace bonded_mill {
inline constexpr const char* kSpeed = "mill.speed_rpm";
inline constexpr const char* kRibbonCount = "release.ribbon_count";
inline constexpr const char* kDuration = "run.duration";
// summary.json
inline constexpr const char* kEvents = "events";
inline constexpr const char* kThetaDeg = "theta_deg";
}  // namespace bonded_mill

namespace drop_test {
inline constexpr const char* kSpeed = "impact.speed";
inline constexpr const char* kZone = "impact.zone";
inline constexpr const char* kRibbons = "impact.ribbons";
// The fragments file's column the cell's feed is filtered by (ribbonFragmentsCsv's).
inline constexpr const char* kLongestColumn = "longest_m";
}  // namespace drop_test

namespace shear_cell {
inline constexpr const char* kCondition = "load.condition";
inline constexpr const char* kNormalStress = "load.normal_stress";
inline constexpr const char* kStrain = "load.strain";
inline constexpr const char* kFeedCsv = "feed.fragments_csv";
inline constexpr const char* kMaxEvents = "run.max_events";
}  // namespace shear_cell

}  // namespace rm::chain_contract
