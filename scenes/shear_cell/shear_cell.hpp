// Scene 5: the annular shear cell with sieving (paper 2.6, 3.6, Eqs 3-4, Table 9).
//
// One layer of bonded fragments lies on the grooved base of an Ajax annular cell (radii 60 and
// 80 mm). The grooved lid is pressed onto them with the normal stress of the bonded mill
// (Eq. 3) and held against rotation; the base turns through the angle that gives the mill's
// shear strain (Eq. 4). After each such shearing event every fragment whose sieve size is
// below 3.35 mm (the mill outlet) is sieved out; what stays is sheared again, until all of it
// has passed or `run.max_events` events have run. Per event this gives the passing fraction
// of Table 9.
//
// World frame: the cell's axis is z, up; the base's floor top is z = 0 (engine/annular_cell.hpp).
// A piece lies flat (ribbon frame y along z), its length along the circle, its width radial.
//
// Reduced case by default (docs/scenes/shear_cell.md, "Reduced case: one sector"): the
// pieces fill one sector of the annulus, laid along the median circle, and the lid's load is
// the normal stress times that sector's area, so each fragment carries what it would in a full
// layer. The lid and base are whole annuli, so sheared fragments dragged along the circle stay
// between them.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/ribbon_fragments.hpp"
#include "engine/annular_cell.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/contact_probe.hpp"
#include "engine/physics_world.hpp"
#include "engine/prescribed_motion.hpp"
#include "engine/world_health.hpp"
#include "pipeline/shear_sequence.hpp"
#include "run/run_clock.hpp"
#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_state.hpp"
#include "shear_cell/shear_cell_spec.hpp"

namespace rm {

// Tags of the cell (physics_world.hpp); the fragments' spheres carry kBondedSphereTag.
inline constexpr BodyTag kCellBaseTag = 1;
inline constexpr BodyTag kCellLidTag = 2;

// One fragment sieved out (or, in `contents`, in the cell after an event).
struct CellFragment {
  int event = 0;      // event after which it was sieved (contents: the event)
  int piece = -1;     // feed piece
  int fragment = -1;  // component within the piece
  int spheres = 0;
  double mass = 0;        // kg, true
  double sieve_size = 0;  // m
  double longest = 0;     // m
};

// -, an event whose measured lid stress is further than this fraction from the target is
// flagged (events.csv stress_off_target, the status message): the lid's momentum balance holds
// the mean within M |dv| / T of the load (micronewtons against newtons), so a 10 % miss means
// the load did not reach the layer (lid on the base's ridges, layer gone), not noise.
inline constexpr double kStressTolerance = 0.10;
inline bool stressOffTarget(double measured, double target) {
  return !(std::fabs(measured - target) <= kStressTolerance * target);  // NaN: off target
}

struct ShearEventRecord {
  int event = 0;                   // 1, 2, ...
  double rotation_deg = 0;         // base rotation of this event
  double contents_mass = 0;        // kg in the cell during the event
  int contents_fragments = 0;      // fragments in the cell after the event, before sieving
  double passing_mass = 0;         // kg sieved out after it
  double passing_fraction = 0;     // of the sheared mass m_s
  double cumulative_fraction = 0;  // of m_s, after this event (Table 9)
  double normal_stress = 0;        // Pa, mean measured lid force from the fragments / load area
  double lid_on_base = 0;          // -, fraction of the rotation's steps the lid rested on the
                                   // base's ridges (the layer under it too thin to hold it)
  double lid_rise = 0;             // m, lid height at the end of the rotation minus the start
  double lid_momentum_bound = 0;   // N, lid mass |dv| / duration: how far the mean contact
                                   // force may differ from the applied load by momentum balance
  double work = 0;                 // J, done by the base's drive over the rotation (scaled world)
  double kinetic_mean = 0;         // J, fragments' kinetic energy, mean over the rotation
  double kinetic_max = 0;          // J, its maximum
  int bonds_broken = 0;            // in this event
  bool stress_off_target = false;  // the measured normal_stress is more than
                                   // kStressTolerance from the target: not sheared at the
                                   // mill's load (e.g. the lid held off the layer)
  long long steps = 0;
  long long sphere_steps = 0;
  double wall_s = 0, cpu_s = 0;        // cost of the event (rotation, rest and sieve)
  std::vector<CellFragment> contents;  // the cell's contents after the event, before sieving
};

class ShearCellScene : public SceneState {
 public:
  explicit ShearCellScene(const ShearCellSpec& spec);
  ~ShearCellScene();

  // One fixed step: drive base -> press lid -> Bullet step -> bond breakage -> contact loads
  // -> energy and work -> schedule (end of rotation, sieve) -> health check.
  void step();

  const ShearCellSpec& spec() const { return spec_; }
  int pieceCount() const { return static_cast<int>(pieces_.size()); }
  const BondedRibbon& piece(int k) const { return *pieces_[k]; }
  bool retired(int piece, int sphere) const { return retired_[piece][sphere]; }
  int liveSpheres() const { return liveSpheres_; }
  double shearedMass() const { return shearedMass_; }  // kg, true, m_s
  double setAsideMass() const { return setAsideMass_; }
  int setAsideCount() const { return setAsideCount_; }
  double passedMass() const { return passedMass_; }
  double inCellMass() const;  // kg, true: live spheres
  const std::vector<ShearEventRecord>& events() const { return events_; }
  const std::vector<CellFragment>& passing() const { return passing_; }
  const std::vector<CellFragment>& initialContents() const { return initial_; }
  double baseAngle() const { return spec_.baseAngle(time_); }  // rad
  double lidRidgeTipZ() const { return rig_->lidRidgeTipZ(); }
  double lastLidForce() const { return lidForce_; }  // N, this step's, from the fragments
  int currentEvent() const { return event_; }        // 0 while settling
  double lidMass() const { return rig_->lidMass(); }
  double loadArea() const { return loadArea_; }                 // m^2
  double lidLoad() const { return lidLoad_; }                   // N, sigma * A applied
  int bondsBrokenSettling() const { return brokenSettling_; }   // before event 1
  double energyExcess() const { return audit_.maxFraction(); }  // -, largest excess / scale

 private:
  void driveBase();
  void pressLid();
  void measureLoads();
  void accumulateEnergy();
  void advanceSchedule();
  void sieve();
  void checkHealth();
  void auditEnergy();         // after a step whose start the audit measured
  void stopLid();             // the rig's stop, its work given to the audit
  double pressForce() const;  // N, the push added to the lid's weight
  std::vector<CellFragment> liveFragments(int event);
  double kineticEnergy() const;
  void startEvent();

  ShearCellSpec spec_;
  double sphereMassTrue_ = 0;
  double loadArea_ = 0, lidLoad_ = 0;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<AnnularCellRig> rig_;
  std::unique_ptr<PrescribedMotion> baseMotion_;
  std::vector<std::unique_ptr<BondedRibbon>> pieces_;
  std::vector<std::vector<bool>> retired_;
  ContactProbe lidProbe_{kCellLidTag, {kBondedSphereTag}, 1};
  int liveSpheres_ = 0;
  double shearedMass_ = 0, setAsideMass_ = 0, passedMass_ = 0;
  int setAsideCount_ = 0;
  int event_ = 0;          // current event (1..), 0 while settling
  bool rotating_ = false;  // within the rotation of the current event
  double eventStart_ = 0;  // s, start of the current event's cycle
  // Accumulators over the current rotation.
  long long lidOnBaseSteps_ = 0;
  double accLid_ = 0, accKinetic_ = 0, accWork_ = 0, maxKinetic_ = 0;
  long long accSteps_ = 0;
  double lidZ0_ = 0, lidV0_ = 0;
  int brokenAtStart_ = 0;
  long long stepsAtStart_ = 0, sphereStepsAtStart_ = 0;
  CostClock eventCost_;  // the current event's
  ShearEventRecord pending_;
  double lidForce_ = 0;
  std::vector<ShearEventRecord> events_;
  std::vector<CellFragment> passing_;
  std::vector<CellFragment> initial_;
  int brokenSettling_ = 0;  // bonds broken before event 1 (the lid settling)
  EnergyAudit audit_;
  double lidZBefore_ = 0;  // m, the lid's centre at the audited step's start
};

struct ShearCellResult : RunRecord {
  std::vector<ShearEventRecord> events;
  std::vector<CellFragment> passing;
  std::vector<CellFragment> initial;
  double sheared_mass = 0;    // kg, m_s
  double set_aside_mass = 0;  // kg
  int set_aside_count = 0;
  int pieces = 0;
  int spheres = 0;
  int events_to_pass_all = -1;    // -1: not all passed within run.max_events
  double lid_force = 0;           // N, applied
  double load_area = 0;           // m^2
  double target_stress = 0;       // Pa
  double rotation_deg = 0;        // per event
  double strain = 0;              // per event
  double energy_ratio = 0;        // max over events of kinetic_max / work
  double inertial_number = 0;     // shear rate x d x sqrt(rho_scaled / sigma)
  double lid_mass = 0;            // kg (scaled world)
  int bonds_broken_settling = 0;  // broken while the lid settled, before event 1
  int bonds_broken = 0;           // all, settling and events
  double energy_excess = 0;       // -, the energy audit's largest excess / scale
  int events_off_target = 0;      // events flagged stress_off_target
  int threads = 0;                // -, worker threads the world used (solver.threads resolved)
};

using ShearCellRunOptions = SceneRunOptions<ShearCellScene>;

ShearCellResult runShearCell(const ShearCellSpec& spec, const ShearCellRunOptions& options);

// The cell's contents after each event as the sieve sequence reads them (mass check).
std::vector<std::vector<Fragment>> eventContents(const ShearCellResult& r);

}  // namespace rm
