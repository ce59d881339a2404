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

#include <nlohmann/json_fwd.hpp>

#include "common/contact_solver.hpp"
#include "common/formula_bond.hpp"
#include "common/ribbon_fragments.hpp"
#include "engine/bond.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/contact_probe.hpp"
#include "engine/formula.hpp"
#include "engine/materials.hpp"
#include "engine/physics_world.hpp"
#include "engine/world_health.hpp"
#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_state.hpp"

class btBoxShape;

namespace rm {

class ParamSet;

// Tag of the base (physics_world.hpp); the ribbon's spheres carry kBondedSphereTag.
inline constexpr BodyTag kDropBaseTag = 1;

// Where a drop test stands in the prediction (stage 2, paper Fig. 3): ribbons first hit at the
// top (by a bar, slower) or at the bottom of the mill. `Auto`: the zone whose drop speed in
// data/paper/impact_drop_tests.csv (top 2.75, bottom 4 m/s) is nearer impact.speed.
enum class ImpactZone { Auto, Top, Bottom };

struct DropImpactSpec {
  double speed = 4.0;        // m/s, straight down at creation (paper 3.5: 4 m/s for impacts at
                             // the bottom of the mill, 2.75 m/s for those at the top)
  double angle_deg = 60.0;   // deg, of the ribbon's long axis to the horizontal (paper 2.5:
                             // "impact angles of approximately 60 deg with the horizontal")
  double start_gap = 20e-6;  // m, between the ribbon's lowest point and the base at creation
};

struct DropBaseSpec {
  double half_width = 1.0;   // m, half the side of the square steel floor. The paper's box is
                             // 250 mm across and has walls; we model its floor alone, wide
                             // enough that a fragment thrown sideways at up to the impact speed
                             // stays on it for run.max_time
  double thickness = 10e-3;  // m, only needs to be a solid body
  double margin = 2e-6;      // m, Bullet's collision margin of the box (it rounds the edges by
                             // it; the default 4 cm would be 20x the sphere size)
};

struct DropTestSpec {
  DropTestSpec();

  Formula formula = Formula::A;  // the ribbon and bond the fields below leave unset
                                 // (A: r 0.9 mm, 50 x 20 mm, 4000 kg/m^3, E 60 MPa, 2.9 MPa;
                                 //  B: r 0.45 mm, 50 x 26 mm, 7000 kg/m^3, E 300 MPa, 4.5 MPa).
                                 // The paper gives no size for its dropped ribbons; the bend
                                 // test's cut size is the one it states.
  RibbonOverrides ribbon;        // each unset field: the formula's (formulaRibbon)
  BondSpec bond;  // strength_cov defaults to 0.2 here, see the constructor; its modulus and
                  // strengths are not read: bond_overrides
  BondOverrides bond_overrides;  // unset: the formula's calibrated bond
  DropImpactSpec impact;
  DropBaseSpec base;
  InteractionSpec contact;  // Table 3; the base is steel (the ribbon-steel pair)
  // contact.model (default hertz: every contact Hertz-Mindlin), solver.threads; time_step 0:
  // automatic, see autoTimeStep(); the broadphase half extent is set in the constructor
  SolverSpec solver{.time_step = 0.0, .iterations = 10, .contact_model = ContactModel::Hertz};
  double time_step_factor = 0.2;  // -, automatic dt = factor * the governing limit (stepLimits:
                                  // sqrt(m / k_n), with Hertz contacts also the Rayleigh time
                                  // step), as the bend test; stable below 0.60 for the
                                  // formulas' bonds (bond.hpp, bondStableTimeStep), allowed up
                                  // to 0.40 (margin 1.5)
  int ribbons = 10;               // -, dropped one after another (paper 2.5: ten per condition)
  ImpactZone zone = ImpactZone::Auto;  // the zone label of impact_fragments.csv
  // End of a ribbon's run, after its first contact with the base. Bonds break only while an
  // impact loads them; the run ends when all three hold:
  double quiet_time = 2e-3;     // s without a broken bond. A stress wave crosses the 50 mm ribbon
                                // in ~0.3 ms (A: 2r sqrt(k_n/m) ~ 150 m/s; B ~ 220 m/s), so 2 ms
                                // is several crossings: no wave from the last break is still on
                                // its way
  double rehit_fraction = 0.5;  // -, no sphere can hit the base again faster than this
                                // fraction of impact.speed: for every sphere
                                // sqrt(v_z^2 + 2 g (z - r)) (its vertical speed on arrival,
                                // falling freely) is below it. After a corner contact at 60 deg
                                // the rest of the ribbon rotates onto the base at about the
                                // impact speed (the slap-down), so this waits for it; after it,
                                // rebounds come back at about e = 0.4 of the speed. The stress
                                // of an impact grows with its speed (a bar's is v sqrt(rho E));
                                // at half the first impact's speed it is half of that which
                                // decided the breakage
  double settle_tolerance = 0.01;  // -, and the mechanical energy (kinetic + M g z_cm) has
                                   // fallen by less than this fraction of the energy before
                                   // the impact over the last quiet_time: contacts and bonds
                                   // no longer dissipate, the fragments are in free flight
                                   // (rebounding) or at rest, and the kinetic energy changes
                                   // only by gravity's exchange with height. (A criterion on
                                   // the kinetic energy's level would set the energy ratio.)
  double max_time = 0.06;          // s after the first contact: a ribbon not settled by then ends
                                   // there (its record says so)
  std::uint64_t seed = 1;          // ribbon k's bonds draw from a seed derived from (seed, k)

  // The bonds' stable explicit step (scenes/bend/bend.hpp explains the factor 0.2). With Hertz
  // contacts the factor multiplies the smaller of sqrt(m / k_n) and the ribbon sphere's
  // Rayleigh time step (over bond.substeps); for the formulas the bond's governs (A: 12.0 us
  // against 19.5 us, B: 3.55 us against 12.9 us; common/contact_solver.hpp).
  double autoTimeStep() const;
  TimeStepLimits stepLimits() const;
  // Throws std::invalid_argument naming the keys when the spec cannot give a valid run: a
  // bond step above the bonds' stable limit over kBondStepMargin (bond.hpp), or a base too
  // small for the ribbon to land on.
  void validate() const;
  double timeStep() const { return solver.time_step > 0 ? solver.time_step : autoTimeStep(); }
  double contactTimeStep() const { return timeStep() * bond.substeps; }
  ImpactZone resolvedZone() const;
  const char* zoneName() const;  // "top" or "bottom"
  std::uint64_t ribbonSeed(int k) const;
  static RibbonSpec formulaRibbon(Formula which);
  RibbonSpec resolvedRibbon() const { return ribbon.over(formulaRibbon(formula)); }
  BondSpec resolvedBond() const { return resolveFormulaBond(bond, bond_overrides, formula); }
  void registerParams(ParamSet& params);
  // The ribbon's orientation at creation: world from the ribbon frame of ribbon.hpp (width
  // along y, long axis at angle_deg to the horizontal in the x-z plane, rising towards +x).
  Eigen::Isometry3d ribbonOrientation() const;
};

// One dropped ribbon's record.
struct DropRecord {
  int ribbon = -1;
  std::uint64_t seed = 0;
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

  double dt() const { return dt_; }
  int threads() const { return threads_; }  // -, worker threads of the ribbons' worlds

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
  double dt_ = 0;
  int threads_ = 0;
  std::unique_ptr<btBoxShape> baseShape_;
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
  double wall0_ = 0, cpu0_ = 0;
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

// Closed form the scene is read against (README, Scene 4): the stress a bond carries in the
// wave that starts when a row of spheres is stopped by the base while its neighbours still
// move. For a chain of spheres of mass m joined by axial springs k_n, a step of velocity dv
// at one end sends a wave whose spring force is dv sqrt(k_n m); over the bond's section that
// is dv sqrt(k_n m) / (pi R_b^2), Pa. (For a continuum bar it is the familiar rho c dv.)
double bondWaveStressPerSpeed(const DropTestSpec& spec);  // Pa per m/s
// The impact speed at which that wave alone reaches the bond's tensile strength, for a step
// dv = v (the struck row stopped) or (1 + e) v (rebounding with e, ribbon-steel): the
// breakage threshold lies between the two.
double waveCriticalSpeed(const DropTestSpec& spec, double restitution);  // m/s

// Every fragment of every ribbon (ribbonFragmentsCsv's columns).
std::string dropFragmentsCsv(const std::vector<DropRecord>& records);
// formula,zone,mass_kg,sieve_size_m,longest_m: what predict --impact-fragments reads.
std::string impactFragmentsCsv(const DropTestSpec& spec, const std::vector<DropRecord>& records);
// ribbon,seed,impact_time_s,end_time_s,settled,ke_before_J,ke_after_J,gravity_work_J,...
std::string dropRibbonsCsv(const std::vector<DropRecord>& records);
nlohmann::json dropTestSummaryJson(const DropTestSpec& spec, const DropTestResult& r);

}  // namespace rm
