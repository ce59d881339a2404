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

#include <nlohmann/json_fwd.hpp>

#include "common/contact_solver.hpp"
#include "common/formula_bond.hpp"
#include "engine/bond.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/contact_probe.hpp"
#include "engine/formula.hpp"
#include "engine/materials.hpp"
#include "engine/physics_world.hpp"
#include "run/run_loop.hpp"
#include "run/run_record.hpp"
#include "run/scene_state.hpp"

namespace rm {

class ParamSet;

// Tags of the test rig (physics_world.hpp); the ribbon's spheres carry kBondedSphereTag.
inline constexpr BodyTag kSupportTag = 1;  // index 0 at -x, 1 at +x
inline constexpr BodyTag kBladeTag = 2;

// The most spheres a bend-test ribbon may have: the test's broadphase (btAxisSweep3,
// physics_world.hpp) holds 16384 bodies, the rig among them. Bullet's default broadphase
// pairs every two spheres within its margins of a ribbon this dense and runs out of memory.
inline constexpr long long kBendTestMaxSpheres = 16384 - 8;

struct BendSupportSpec {
  double span = 25e-3;   // m, centre-to-centre distance of the support cylinders (paper 2.3)
  double radius = 1e-3;  // m. Not stated in the paper; a 2 mm rod (README, Scene 2).
};

struct BladeSpec {
  double thickness = 0.5e-3;  // m, the face's extent along the ribbon (paper 2.3)
  double height = 5e-3;       // m, only needs to be a solid body
  double speed = 0.02;        // m/s. The lab used 1e-4 m/s; 0.02 m/s is still quasi-static
                              // (the ribbon's first bending period is ~6 ms, the loading to
                              // the peak ~0.14 s): test_bend_test checks that halving it moves
                              // the peak by under 5 % (measured -0.7 %). At 0.05 m/s the peak is
                              // 1.9 % higher, at 0.1 m/s 7.5 % (README, Speed).
  double start_gap = 20e-6;   // m, clearance between blade and ribbon at t = 0
};

struct BendTestSpec {
  Formula formula = Formula::A;  // the ribbon and bond the fields below leave unset
                                 // (A: r 0.9 mm, 50 x 20 mm, 4000 kg/m^3, E 60 MPa, 2.9 MPa;
                                 //  B: r 0.45 mm, 50 x 26 mm, 7000 kg/m^3, E 300 MPa, 4.5 MPa)
  RibbonOverrides ribbon;        // each unset field: the formula's (formulaRibbon)
  BondSpec bond;  // its youngs_modulus and strengths are not read: set bond_overrides
  BondOverrides bond_overrides;
  BendSupportSpec support;
  BladeSpec blade;
  InteractionSpec contact;  // Table 3; supports and blade are steel (the ribbon-steel pair)
  // contact.model (default hertz: every contact Hertz-Mindlin), solver.threads; time_step 0:
  // automatic, see autoTimeStep()
  SolverSpec solver{.time_step = 0.0, .iterations = 10, .contact_model = ContactModel::Hertz};
  double time_step_factor = 0.2;   // -, automatic dt = factor * the governing limit (stepLimits)
  double max_displacement = 5e-3;  // m of blade travel after touching: the run ends here
  double drop_fraction = 0.4;      // -, the run ends once bonds have broken and the force has
                                   // fallen below this fraction of the peak (the sudden drop)
  double transient_periods = 2.0;  // -, the first contact's transient: the blade travel during
                                   // this many first bending periods after touching. Forces
                                   // there are the impact, not bending: they are reported as
                                   // the transient and never taken as the peak.
  double max_transient_fraction = 0.5;  // -, a run whose transient exceeds this fraction of
                                        // the bending peak, or breaks a bond, is not
                                        // quasi-static: its summary says so
  double sample_interval = 5e-6;        // m of blade travel per force sample (CSV row)
  std::uint64_t seed = 1;               // bond strength draws

  // Stable explicit step for the bond springs: the stiffest mode of a bonded pair has
  // omega ~ sqrt(7 k_t/m) (the shear spring at the contact point also turns the spheres),
  // about 1.7 sqrt(k_n/m), and a sphere with four bonds sees up to about twice that; the
  // explicit limit dt < 2/omega is then ~0.6 sqrt(m/k_n). Measured (kernel bonds): a ribbon
  // three rows wide is fine at 0.6 and breaks wrongly at 0.7, a one-row strip goes unstable
  // between 0.8 and 0.9. 0.2 leaves a factor of three. The peak is converged in dt with
  // frictionless contacts; with friction 0.5 Bullet's stick improves at smaller steps and
  // the peak rises (A strip: +1.1 % at 0.1, +3.2 % at 0.05; notes/bond-kernel.md).
  // With Hertz contacts the factor multiplies the smaller of sqrt(m / k_n) and the ribbon
  // sphere's Rayleigh time step (over bond.substeps); for the formulas the bond's governs (A:
  // 12.0 us against 19.5 us, B: 3.55 us against 12.9 us; common/contact_solver.hpp).
  double autoTimeStep() const;
  TimeStepLimits stepLimits() const;
  // The bond step (solver.time_step, or automatic), and the world's (contact) step: the bond
  // step times bond.substeps (1: the same; kernel bonds only, bond_kernel.hpp).
  double timeStep() const { return solver.time_step > 0 ? solver.time_step : autoTimeStep(); }
  double contactTimeStep() const { return timeStep() * bond.substeps; }
  // First bending period of the ribbon on its supports: 2 pi sqrt(m_eff / k), k the
  // Euler-Bernoulli stiffness over support.span and m_eff = 17/35 of the mass between the
  // supports (Rayleigh's one-mode estimate for a central load). A: ~6 ms, B: ~4 ms.
  double firstBendingPeriod() const;
  // Blade travel after touching within which forces are the contact transient.
  double transientTravel() const { return transient_periods * firstBendingPeriod() * blade.speed; }
  // What the test runs: the fields set, the formula's values for the rest. A value put in
  // `bond` itself for a formula's field would be lost, so resolvedBond() refuses it.
  RibbonSpec resolvedRibbon() const;
  BondSpec resolvedBond() const;
  static RibbonSpec formulaRibbon(Formula which);
  void registerParams(ParamSet& params);
  // Checks the spec as a whole without building anything (cheap at any size): a ribbon of at
  // least one sphere each way, of at most kBendTestMaxSpheres, and longer than the span,
  // supports that do not overlap, a blade
  // that fits between them, and a sample interval shorter than the blade's travel. Throws
  // std::invalid_argument naming the keys involved.
  void validate() const;
  // The ribbon lying flat in the test's frame, its mid-plane at height z (m).
  static Eigen::Isometry3d ribbonPose(double z);
};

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

  double dt() const { return dt_; }
  int threads() const { return world_->threads(); }  // -, the world's worker threads
  long long sphereSteps() const { return steps_ * ribbon_->sphereCount(); }
  double displacement() const;  // m, blade travel since touching
  const std::vector<ForceSample>& samples() const { return samples_; }
  const BondedRibbon& ribbon() const { return *ribbon_; }
  const BendTestSpec& spec() const { return spec_; }
  double peakForce() const { return peak_; }
  // Impulse-weighted mean |x| of the centres of spheres touching a support, i.e. where the
  // (frictionless) reactions act on the ribbon's mid-plane; 0 if none yet.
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
  double dt_ = 0;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<BondedRibbon> ribbon_;
  btRigidBody* blade_ = nullptr;
  btRigidBody* supports_[2] = {nullptr, nullptr};
  ContactProbe bladeProbe_{kBladeTag, {kBondedSphereTag}, 1};
  ContactProbe supportProbe_{kSupportTag, {kBondedSphereTag}, 2};
  double bladeStartZ_ = 0;  // m, blade face z at t = 0
  double touchTravel_ = 0;  // m, blade travel at which it touches the ribbon (geometry)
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

// Closed forms the scene is compared with (README, Scene 2).
// Euler-Bernoulli stiffness of the ribbon as a simply supported beam of span L with a
// central load: 48 E I_total / L^3, I_total = n_w pi R_b^4 / 4 (one bond row per sphere row).
double eulerBernoulliSlope(const BendTestSpec& spec, double span);
// Beam estimate of the breaking load: F = n_w sigma pi R_b^3 / L.
double beamEstimatePeak(const BendTestSpec& spec, double span);
// The paper's simulated breakage force for its calibrated bonds (Tables 6/7): A 2.98 N,
// B 1.06 N; and the measured means of Table 5: A 2.85 N, B 1.13 N.
double paperSimulatedPeak(Formula f);
double paperMeasuredMean(Formula f);

std::string forceCsv(const std::vector<ForceSample>& samples);
std::string brokenBondsCsv(const std::vector<BrokenBond>& broken);
nlohmann::json bendTestSummaryJson(const BendTestSpec& spec, const BendTestResult& r);

}  // namespace rm
