// Scene 4: the drop test of bonded ribbons (paper 2.5, 3.5, Fig. 15).
//
// Ribbons are dropped one at a time onto a rigid flat steel base, as the paper dropped each
// into a box with a rigid floor: each ribbon in its own world (so a ribbon's result depends
// only on the spec and its seed), created with its lowest point `impact.start_gap` above the
// base, its long axis at `impact.angle_deg` to the horizontal and moving straight down at
// `impact.speed`, with gravity on. The lab released ribbons from a height (60 and 100 mm for
// 2.75 and 4 m/s); starting just above the base at the impact speed skips the free fall, which
// changes nothing but the cost. Each ribbon is followed from its first contact until its
// bonds have stopped breaking and its kinetic energy has settled (DropTestSpec, run.*); its
// fragments (scenes/common/ribbon_fragments.hpp) and its kinetic energy before and after
// the impact are recorded.
//
// World frame: z up, the base's top face is the plane z = 0; the ribbon's long axis lies in
// the x-z plane, its width along y.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "common/ribbon_fragments.hpp"
#include "core/stats.hpp"
#include "drop/drop_spec.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/contact_probe.hpp"
#include "engine/physics_world.hpp"
#include "engine/world_health.hpp"
#include "run/run_clock.hpp"
#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_state.hpp"

namespace rm {

// Tag of the base (physics_world.hpp); the ribbon's spheres carry kBondedSphereTag.
inline constexpr BodyTag kDropBaseTag = 1;

// One dropped ribbon's record.
struct DropRecord {
  int ribbon = -1;
  std::uint64_t seed = 0;
  double angle_deg = 0;        // deg, of its long axis to the horizontal at creation
  bool impacted = false;       // it touched the base
  bool settled = false;        // it met the end criterion before max_time
  double impact_time = 0;      // s, of the first contact, from the ribbon's creation
  double end_time = 0;         // s, from the ribbon's creation
  double ke_before = 0;        // J, kinetic energy (translation + rotation of every
                               // sphere) at the end of the step before the first contact
  double ke_after = 0;         // J, the same at the end of the ribbon's run
  double z_before = 0;         // m, centre of mass height at ke_before
  double z_after = 0;          // m, at ke_after
  double mass = 0;             // kg, the ribbon's
  double gravityWork() const;  // J, M g (z_before - z_after): the only energy input
  // -, the energy audit's largest excess over the ribbon's run as a fraction of its energy
  // scale (world_health.hpp): under 0 or a few % when stable, > kEnergyTolerance = unstable
  double energy_excess = 0;
  double energyRatio() const { return ke_before > 0 ? ke_after / ke_before : 0.0; }
  // -, mass fraction of its fragments with longest <= the shear cell's 20 mm annulus
  double shearableFraction() const;
  int bonds_total = 0;
  int bonds_broken = 0;
  long long steps = 0;
  long long sphere_steps = 0;
  double wall_seconds = 0, cpu_seconds = 0;
  std::vector<RibbonFragment> fragments;  // at the end of its run
};

// time() is the simulated time summed over the ribbons dropped so far (one world each).
class DropTestScene : public SceneState {
 public:
  explicit DropTestScene(const DropTestSpec& spec);
  ~DropTestScene();

  // One fixed step of the current ribbon: Bullet step -> bond breakage -> first contact ->
  // end criteria -> health check -> next ribbon. (The scene interface of run/run_loop.hpp.)
  void step();

  const DropTestSpec& spec() const { return spec_; }
  const RibbonSpec& ribbonSpec() const { return ribbonSpec_; }
  int currentIndex() const { return current_; }                 // the ribbon now falling
  const BondedRibbon* ribbon() const { return ribbon_.get(); }  // null once done
  const std::vector<DropRecord>& records() const { return records_; }
  double ribbonTime() const { return ribbonTime_; }  // s since the current ribbon's creation
  bool impacted() const { return impacted_; }
  // J, the current ribbon's kinetic energy, translational + rotational over its spheres.
  double kineticEnergy() const;
  double centreHeight() const;      // m, the current ribbon's centre of mass z
  double mechanicalEnergy() const;  // J, kineticEnergy() + M g centreHeight()
  // m/s, the fastest vertical speed at which any sphere of the current ribbon can reach the
  // base falling freely from its present height and velocity.
  double rehitSpeed() const;

 private:
  void startRibbon();
  void detectImpact();
  void checkEnd();
  void checkHealth();
  void auditEnergy();  // after a step whose start the audit measured
  void finishRibbon(bool settled);

  DropTestSpec spec_;
  RibbonSpec ribbonSpec_;  // resolved
  BondSpec bondSpec_;      // resolved
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<BondedRibbon> ribbon_;
  ContactProbe baseProbe_{kDropBaseTag, {kBondedSphereTag}, 1};
  int current_ = 0;
  // The current ribbon.
  DropRecord rec_;
  EnergyAudit audit_;  // the current ribbon's (its own world)
  double ribbonTime_ = 0;
  bool impacted_ = false;
  double lastKe_ = 0, lastZ_ = 0;  // at the end of the previous step, before the impact
  double lastBreak_ = 0;           // s (ribbon time) of the last broken bond, or the impact
  std::deque<std::pair<double, double>> energy_;  // (ribbon time s, mechanical energy J)
  int lastBroken_ = 0;
  CostClock cost_;  // the current ribbon's
  std::vector<DropRecord> records_;
};

// Statistics over a run's ribbons (one formula and speed per run).
struct DropStats {
  int ribbons = 0;
  double fragments_mean = 0, fragments_sd = 0;  // fragments per ribbon
  double largest_fraction_mean = 0;             // -, mass of the largest fragment / ribbon mass
  double passing_3350 = 0;  // -, mass fraction of all fragments with sieve size < 3.35 mm
  double passing_1000 = 0;  // -, < 1 mm
  double shearable = 0;     // -, mass fraction with longest <= the 20 mm annulus
  double energy_ratio_mean = 0, energy_ratio_sd = 0;  // KE after / before
  double bonds_broken_fraction = 0;                   // -, broken / total over all ribbons
  // Over the ribbons, each its own sample (mean, sd, 95 % t-interval; no interval for one):
  MeanInterval shearable_per_ribbon;  // -, each ribbon's shearable mass fraction (its mean is
                                      // `shearable`: every ribbon has the same mass)
  MeanInterval fragments_per_ribbon;  // -
  MeanInterval angle_deg;             // deg, the impact angles the ribbons were dropped at
};
DropStats dropStats(const std::vector<DropRecord>& records);

struct DropTestResult : RunRecord {
  std::vector<DropRecord> records;
  DropStats stats;
  int spheres = 0;            // per ribbon
  double bond_time_step = 0;  // s; RunRecord::time_step is the world (contact) step
  int threads = 0;            // -, worker threads the worlds used (solver.threads resolved)
};

using DropRunOptions = SceneRunOptions<DropTestScene>;

DropTestResult runDropTest(const DropTestSpec& spec, const DropRunOptions& options);

}  // namespace rm
