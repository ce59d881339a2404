// Every name through which the chain talks to the scenes, in one place: the config keys it
// sets on each stage, the output files it reads from each stage's folder, the summary fields
// it reads, and the scene defaults it relies on. simulated_chain.cpp spells none of them
// itself.
//
// The scenes own these names (each key is registered by its spec's registerParams, each file
// is written by its executable). Once each scene's spec is its own Bullet-free library
// (scene_<scene>_spec), the chain builds the specs in code and every entry here becomes a
// field or a constant of that spec, so that a key or file renamed in a scene breaks the
// build; until then a rename is caught by tests/test_chain.sh (every stage's configuration is
// checked with --print-config before any stage runs).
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
// Files and summary.json fields.
inline constexpr const char* kConditionsFile = "mill_conditions.csv";
inline constexpr const char* kEvents = "events";
inline constexpr const char* kThetaDeg = "theta_deg";
}  // namespace bonded_mill

namespace drop_test {
inline constexpr const char* kSpeed = "impact.speed";
inline constexpr const char* kZone = "impact.zone";
inline constexpr const char* kRibbons = "impact.ribbons";
// Files, and the fragments file's column the cell's feed is filtered by.
inline constexpr const char* kFragmentsFile = "fragments.csv";
inline constexpr const char* kImpactFragmentsFile = "impact_fragments.csv";
inline constexpr const char* kLongestColumn = "longest_m";
}  // namespace drop_test

namespace shear_cell {
inline constexpr const char* kCondition = "load.condition";
inline constexpr const char* kNormalStress = "load.normal_stress";
inline constexpr const char* kStrain = "load.strain";
inline constexpr const char* kSpeed = "load.speed";
inline constexpr const char* kRampTime = "load.ramp_time";
inline constexpr const char* kFeedCsv = "feed.fragments_csv";
inline constexpr const char* kMaxEvents = "run.max_events";
inline constexpr const char* kShearEventsFile = "shear_events.csv";
// The shear cell scene's defaults the chain relies on (scenes/shear_cell: ShearCellSpec).
inline constexpr double kAnnulusWidth = 0.02;     // m, feed.max_longest: longer fragments set aside
inline constexpr double kMedianRadius = 0.07;     // m, of cell.inner_radius 60 and outer 80 mm
inline constexpr double kBaseSpeed = 0.05;        // m/s, load.speed: quasi-static
inline constexpr double kDefaultRampTime = 0.02;  // s, load.ramp_time
}  // namespace shear_cell

}  // namespace rm::chain_contract
