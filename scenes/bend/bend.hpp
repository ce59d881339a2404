// Scene 2: the three-point bend test of a bonded ribbon (paper 2.3, 3.2, Fig. 11, Table 5).
//
// The ribbon lies flat on two steel supports (cylinders across its width, `support.span`
// apart, centre to centre). A steel blade, a box whose 0.5 mm thick face spans the whole
// width, moves down at mid-span at a constant speed. The blade force is the sum of its
// contact impulses / dt, averaged over each `run.sample_interval` of blade travel; the
// breakage force is the peak of that curve before the sudden drop.
//
// World frame: x along the ribbon, y across it (the supports' and blade's long axis), z up;
// the supports' axes at z = 0, x = +-span/2.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bend/bend_spec.hpp"
#include "engine/bond.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/contact_probe.hpp"
#include "engine/physics_world.hpp"
#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_state.hpp"

namespace rm {

// Tags of the test rig (physics_world.hpp); the ribbon's spheres carry kBondedSphereTag.
inline constexpr BodyTag kSupportTag = 1;  // index 0 at -x, 1 at +x
inline constexpr BodyTag kBladeTag = 2;

struct ForceSample {
  double time = 0;           // s, end of the sample
  double displacement = 0;   // m, blade travel since touching (mean over the sample)
  double force = 0;          // N, upward force of the ribbon on the blade (mean)
  double support_force = 0;  // N, total upward force of the supports on the ribbon (mean)
  int bonds_broken = 0;      // so far
};

class BendTestScene : public SceneState {
 public:
  explicit BendTestScene(const BendTestSpec& spec);
  ~BendTestScene();

  // One fixed step: move blade -> Bullet step -> bond breakage -> contact forces -> sample ->
  // end criteria -> health check. (The scene interface of run/run_loop.hpp.)
  void step();

  double displacement() const;  // m, blade travel since touching
  const std::vector<ForceSample>& samples() const { return samples_; }
  const BondedRibbon& ribbon() const { return *ribbon_; }
  const BendTestSpec& spec() const { return spec_; }
  double peakForce() const { return peak_; }
  // Impulse-weighted mean |x| of where the (frictionless) reactions act on the ribbon's
  // mid-plane: the centres of the spheres touching a support with one layer, their line from
  // the support's axis carried up to the mid-plane with more; 0 if none yet.
  double effectiveHalfSpan() const;
  double bladeBottom() const;  // m, z of the blade face
  double supportTop() const { return spec_.support.radius; }

 private:
  void moveBlade();
  void measureContacts();
  void sample();
  void checkEnd();
  void checkHealth();

  BendTestSpec spec_;
  Eigen::AlignedBox3d rig_;  // m: supports, blade and ribbon at t = 0, 0.2 m around
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<BondedRibbon> ribbon_;
  Body* blade_ = nullptr;
  Body* supports_[2] = {nullptr, nullptr};
  ContactProbe bladeProbe_{kBladeTag, {kBondedSphereTag}, 1};
  ContactProbe supportProbe_{kSupportTag, {kBondedSphereTag}, 2};
  double bladeStartZ_ = 0;          // m, blade face z at t = 0
  double midPlaneAboveLowest_ = 0;  // m, the ribbon's mid-plane above its lowest layer's
                                    // centres: 0 with one layer, (layers - 1) r
  double touchTravel_ = 0;          // m, blade travel at which it touches the ribbon (geometry)
  // This step's contact forces.
  double bladeForce_ = 0, supportForce_ = 0;
  double spanWeight_ = 0, spanMoment_ = 0;  // N, N m: accumulated until the first break
  // Current sample's accumulators.
  double accForce_ = 0, accSupport_ = 0, accDisp_ = 0;
  int accCount_ = 0;
  double nextSampleTravel_ = 0;
  std::vector<ForceSample> samples_;
  double peak_ = 0;
};

// The result of a whole test and what it is compared with; the run's record (status, steps of
// the world's step, cost) is run/run_record.hpp's.
struct BendTestResult : RunRecord {
  std::vector<ForceSample> samples;
  std::vector<BrokenBond> broken;
  double peak_force = 0;            // N, largest force after the transient window: the
                                    // breakage force if a bond broke (broken not empty), else
                                    // only where the blade stopped (the summary writes null)
  double contact_transient = 0;     // N, largest excess of the force over the elastic line
                                    // (elastic_slope * displacement) within the transient window
  bool quasi_static = true;         // transient under max_transient_fraction of the peak, and no
                                    // bond broken within the window
  double displacement_at_peak = 0;  // m
  double elastic_slope = 0;         // N/m, fit over 10-50 % of the peak before any break
  double first_break_displacement = -1;  // m (-1: none)
  int bonds_total = 0;
  int fragments = 0;
  int spheres = 0;
  double effective_span = 0;  // m
  double bond_time_step = 0;  // s, bond step; RunRecord::time_step is the world (contact)
                              // step, bond_time_step * bond.substeps
  int threads = 0;            // -, worker threads the world used (solver.threads resolved)
};

using BendRunOptions = SceneRunOptions<BendTestScene>;

BendTestResult runBendTest(const BendTestSpec& spec, const BendRunOptions& options);

// Least-squares slope of force on displacement over samples with force in
// [lo, hi] * peak, taken before the first broken bond. 0 if fewer than 3 samples qualify.
double elasticSlope(const std::vector<ForceSample>& samples, double peak, double lo, double hi);

}  // namespace rm
