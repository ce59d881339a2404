// Scene 1: the clumped-sphere mill. Where and how fast each ribbon first hits (paper 2.1,
// 3.1, Figs 9-10).
//
// A spec (plain data with defaults) builds the scene; step() advances it by one fixed step
// through named stages. Tests, benchmarks and the executable all run this same code.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "clumped_mill/clumped_mill_spec.hpp"
#include "clumped_mill/first_impact.hpp"
#include "engine/clump.hpp"
#include "engine/mill.hpp"
#include "engine/physics_world.hpp"
#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_state.hpp"

namespace rm {

struct ClumpedMillSummary {
  int n_released = 0, n_hit = 0, n_top = 0, n_bottom = 0, n_missed = 0;
  double top_fraction = 0, top_fraction_se = 0;
  double mean_top_speed = 0, sd_top_speed = 0;
  double mean_bottom_speed = 0, sd_bottom_speed = 0;
  int n_bar = 0, n_trough = 0, n_wall = 0, n_ribbon = 0;
};

ClumpedMillSummary summarize(const std::vector<FirstImpact>& impacts);

class ClumpedMillScene : public SceneState {
 public:
  explicit ClumpedMillScene(const ClumpedMillSpec& spec);
  ~ClumpedMillScene();

  // One fixed step: release due ribbons -> drive bars -> Bullet step -> first-impact probe ->
  // retire impacted ribbons (first-impact mode) -> health check.
  void step();
  // In first-impact mode with no ribbon in the mill, nothing moves but the kinematic bars, so
  // time can jump to the next release exactly. Returns true if it jumped.
  bool skipIdleTime();

  // Simulated time at which the run is complete, if nothing ends it earlier.
  double endTime() const { return endTime_; }
  int liveRibbons() const { return static_cast<int>(live_.size()); }
  const std::vector<FirstImpact>& impacts() const { return impacts_; }
  const std::vector<RibbonRelease>& releases() const { return releases_; }
  const ClumpedMillSpec& spec() const { return spec_; }
  const ClumpTemplate& clump() const { return *clump_; }
  PhysicsWorld& world() { return *world_; }
  const Mill& mill() const { return *mill_; }
  // Live ribbons: (ribbon id, body).
  struct Live {
    int id;
    Body* body;
  };
  const std::vector<Live>& live() const { return live_; }

 private:
  void releaseDueRibbons();
  void probeFirstImpacts(const std::vector<Eigen::Vector3d>& preStepVelocity);
  void retireRibbons();
  void checkHealth();

  ClumpedMillSpec spec_;
  std::unique_ptr<ClumpTemplate> clump_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<Mill> mill_;
  std::vector<RibbonRelease> releases_;
  std::vector<FirstImpact> impacts_;  // one per released ribbon, in release order
  std::vector<char> awaitingImpact_;  // per ribbon id
  std::vector<Live> live_;
  std::size_t nextRelease_ = 0;
  double endTime_ = 0;
};

using RunOptions = SceneRunOptions<ClumpedMillScene>;

// The run's record (status, cost; run/run_record.hpp) and the scene's results.
struct ClumpedMillResult : RunRecord {
  std::vector<FirstImpact> impacts;
  ClumpedMillSummary summary;
};

// Runs the scene until it finishes, goes unstable or is interrupted.
ClumpedMillResult runClumpedMill(const ClumpedMillSpec& spec, const RunOptions& options);

}  // namespace rm
