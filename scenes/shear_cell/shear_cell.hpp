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
// Reduced case by default (README, Scene 5): the pieces fill one sector of the annulus, laid
// along the median circle, and the lid's load is the normal stress times that sector's area,
// so each fragment carries what it would in a full layer. The lid and base are whole annuli,
// so sheared fragments dragged along the circle stay between them.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/contact_solver.hpp"
#include "common/formula_bond.hpp"
#include "common/ribbon_fragments.hpp"
#include "engine/annular_cell.hpp"
#include "engine/bond.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/contact_probe.hpp"
#include "engine/formula.hpp"
#include "engine/materials.hpp"
#include "engine/physics_world.hpp"
#include "engine/prescribed_motion.hpp"
#include "engine/world_health.hpp"
#include "pipeline/shear_sequence.hpp"
#include "pipeline/shear_strain.hpp"
#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_state.hpp"

namespace rm {

class ParamSet;

// Tags of the cell (physics_world.hpp); the fragments' spheres carry kBondedSphereTag.
inline constexpr BodyTag kCellBaseTag = 1;
inline constexpr BodyTag kCellLidTag = 2;

struct ShearFeedSpec {
  // Pieces from keys (fragments_csv empty): `pieces` equal rectangles of bonded spheres. The
  // default 10.8 x 10.8 mm (6 x 6 spheres of A) is a drop-test fragment as the paper's
  // shearable feed had them: a 20 mm wide ribbon broken across and along into pieces about
  // half its width, longest (diagonal 15.3 mm) under the 20 mm annulus width, all well above
  // the 3.35 mm sieve (README, Scene 5).
  int pieces = 6;                 // -
  double piece_length = 10.8e-3;  // m, along the circle; spheres = round(length / 2r)
  double piece_width = 10.8e-3;   // m, radial; spheres = round(width / 2r)
  double gap = 1.8e-3;            // m, between neighbouring pieces along the median circle
  // A fragments CSV as ribbonFragmentsCsv writes it (ribbon,fragment,spheres,mass_kg,
  // sieve_size_m,longest_m,...): each row becomes a rectangle with its longest dimension as
  // its length and its sphere count (rounded to whole rows). "" : pieces from the keys above.
  std::string fragments_csv;
  // m. Pieces whose longest dimension exceeds this (the annulus width, paper 2.6), or that do
  // not fit across the annulus, are set aside and carried through unsheared (their mass is
  // reported), as the paper did.
  double max_longest = 20e-3;
};

struct ShearLoadSpec {
  // Table 8 row (data/paper) giving the default stress and strain, and the Table 9 series the
  // run is compared with. A formula B row uses the A condition it names (the paper sheared B
  // under A's conditions).
  std::string condition = "A_50rpm_50mm";
  double normal_stress = 0;     // Pa, lid stress (Eq. 3); 0: the condition's max stress
  double strain = 0;            // -, shear strain per event; 0: the condition's (Eq. 2)
  double speed = 0.05;          // m/s, the base's speed at the median radius while it turns.
                                // Quasi-static (README, Scene 5): the kinetic energy stays a
                                // small fraction of the work done (summary: energy_ratio).
  double ramp_time = 0.02;      // s, the base speeds up (and slows down) linearly over this
  double rest_time = 0.03;      // s, at rest after each rotation, before sieving
  double settle_time = 0.06;    // s, before the first event: the lid comes down onto the layer
  double lid_mass_ratio = 2.0;  // -, lid mass / feed mass (both in the mass-scaled world)
};

struct FeedPiece {
  int along = 1, across = 1;  // spheres
  int source_row = -1;        // row of fragments_csv (-1: from keys)
  double source_mass = 0;     // kg, the row's mass (0: from keys)
};

struct ShearCellSpec {
  Formula formula = Formula::A;         // the sphere size, density and bond the fields below leave
                                        // unset (A: r 0.9 mm, 4000 kg/m^3, E 60 MPa, 2.9 MPa; B: r
                                        // 0.45 mm, 7000 kg/m^3, E 300 MPa, 4.5 MPa)
  std::optional<double> sphere_radius;  // m; unset: the formula's (A 0.9, B 0.45 mm)
  std::optional<double> density;        // kg/m^3, true density (Table 2; unset: the formula's);
                                        // masses reported are true
  BondSpec bond;                        // its modulus and strengths are not read: bond_overrides
  BondOverrides bond_overrides;         // unset: the formula's calibrated bond
  AnnularCellGeometry cell;
  ShearCellGeometry strain_geometry;  // Eq. 4: h and f (its median diameter follows `cell`)
  ShearFeedSpec feed;
  ShearLoadSpec load;
  double sieve_aperture = kOutletSieve;  // m, fragments with a smaller sieve size pass
  int max_events = 10;                   // -, the run ends after this many events at most
  double mass_scale = 100.0;             // -, every sphere's (and the lid's) mass times this in the
                              // simulation, gravity divided by it (weights unchanged): the
                              // time step grows by its square root. Allowed because the cell is
                              // quasi-static; the summary reports the energy ratio that shows it
  InteractionSpec contact;  // Table 3; base and lid are steel (the ribbon-steel pair)
  // contact.model (default hertz: every contact Hertz-Mindlin), solver.threads; time_step 0:
  // automatic
  SolverSpec solver{.time_step = 0.0, .iterations = 10, .contact_model = ContactModel::Hertz};
  double time_step_factor = 0.2;  // -, automatic dt = factor * sqrt(mass_scale m / k_n), as the
                                  // bend test (3x under the bonds' stability limit, 0.60 for
                                  // the formulas' bonds, bond.hpp); at most 0.40 (margin 1.5).
                                  // With Hertz contacts, factor * the smaller of that and the
                                  // Rayleigh time step of a mass-scaled sphere (stepLimits)
  std::uint64_t seed = 1;         // bond strength draws

  double sphereRadius() const {
    return sphere_radius.value_or(formulaProperties(formula).bonded_sphere_radius);
  }
  double trueDensity() const { return density.value_or(formulaProperties(formula).density); }
  BondSpec resolvedBond() const { return resolveFormulaBond(bond, bond_overrides, formula); }
  void registerParams(ParamSet& params);
  // Throws std::invalid_argument naming the keys when the spec cannot give a valid run:
  // validateSetup() and a bond step above the bonds' stable limit over kBondStepMargin.
  void validate() const;
  // Every rule but the step's stability (which the energy audit watches at run time): the
  // condition, the backend, the ramps, the feed (a piece must fit; the sector at most 360 deg).
  void validateSetup() const;

  double sphereMass() const;  // kg, true
  // Both limits in the mass-scaled world (each grows by sqrt(mass_scale)); for the formulas
  // the bond's governs (A: 12.0 us against 19.5 us, B: 3.55 us against 12.9 us, times
  // sqrt(mass_scale); common/contact_solver.hpp).
  TimeStepLimits stepLimits() const;
  double autoTimeStep() const;
  double timeStep() const { return solver.time_step > 0 ? solver.time_step : autoTimeStep(); }
  // The load and strain actually applied (keys, or the Table 8 condition's values).
  double targetStress() const;      // Pa
  double strainPerEvent() const;    // -
  double rotationPerEvent() const;  // rad, Eq. 4
  double angularSpeed() const;      // rad/s, load.speed / median radius
  double motionDuration() const;    // s, one rotation with its ramps
  double cycleDuration() const { return motionDuration() + load.rest_time; }
  // The name of the Table 8 row whose stress and strain are used (B: the A row it names).
  std::string shearConditionName() const;
  // The pieces to lay in the cell, and the mass set aside (kg, true) with its count.
  std::vector<FeedPiece> feedPieces(double* setAsideMass = nullptr,
                                    int* setAsideCount = nullptr) const;
  // rad of the median circle the feed covers, and the area (m^2) the lid load is spread over.
  double feedSectorAngle() const;
  double loadArea() const;
  double lidForce() const { return targetStress() * loadArea(); }  // N
  // Base angle (rad) at time t of the fixed schedule: settle, then (rotate, rest) cycles.
  double baseAngle(double t) const;
  int maxSpheres() const;
};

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
  double dt() const { return dt_; }
  int threads() const { return world_->threads(); }  // -, the world's worker threads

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
  double dt_ = 0;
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
  double wallAtStart_ = 0, cpuAtStart_ = 0;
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

// event,rotation_deg,contents_mass_kg,passing_mass_kg,passing_pct,cumulative_pct,
// normal_stress_Pa,target_stress_Pa,...
std::string shearEventsTableCsv(const ShearCellSpec& spec, const ShearCellResult& r);
// condition,event,mass_kg,sieve_size_m: the cell's contents after each event (stage_data.hpp).
std::string shearEventsCsv(const std::string& condition, const ShearCellResult& r);
// event,piece,fragment,spheres,mass_kg,sieve_size_m,longest_m
std::string passingFragmentsCsv(const std::vector<CellFragment>& passing);
// The cell's contents after each event as the sieve sequence reads them (mass check).
std::vector<std::vector<Fragment>> eventContents(const ShearCellResult& r);
// Table 9's cumulative passing fractions (0..1) for `condition`; empty if it has none.
std::vector<double> paperCumulativePassing(const std::string& condition);
nlohmann::json shearCellSummaryJson(const ShearCellSpec& spec, const ShearCellResult& r);

}  // namespace rm
