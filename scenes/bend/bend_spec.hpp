// The bend test's definition (Scene 2, bend.hpp): the ribbon, its bond, the supports and the
// blade, and when the run ends; its keys, its checks, the values derived from it (the bonds'
// step limits, the first bending period, the resolved ribbon and bond, the beam closed forms),
// and the names of the files a run writes. Plain data: no Bullet and no world (the chain builds
// these specs in code).
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

#include "common/contact_solver.hpp"
#include "common/formula_bond.hpp"
#include "engine/bond.hpp"
#include "engine/formula.hpp"
#include "engine/materials.hpp"
#include "engine/ribbon.hpp"
#include "engine/solver_spec.hpp"

namespace rm {

class ParamSet;

// The bend test's output files, in the run's folder.
inline constexpr const char* kBendForceFile = "force_displacement.csv";       // one row per sample
inline constexpr const char* kBendBrokenBondsFile = "broken_bonds.csv";       // one row per bond
inline constexpr const char* kBendPlotFile = "fig11_force_displacement.png";  // plot_bend.py's

// The most spheres a bend-test ribbon may have: the test's broadphase (btAxisSweep3,
// physics_world.hpp) holds 16384 bodies, the rig among them. Bullet's default broadphase
// pairs every two spheres within its margins of a ribbon this dense and runs out of memory.
inline constexpr long long kBendTestMaxSpheres = 16384 - 8;

struct BendSupportSpec {
  double span = 25e-3;   // m, centre-to-centre distance of the support cylinders (paper 2.3)
  double radius = 1e-3;  // m. Not stated in the paper; a 2 mm rod (docs/scenes/bend.md,
                         // "The model").
};

struct BladeSpec {
  double thickness = 0.5e-3;  // m, the face's extent along the ribbon (paper 2.3)
  double height = 5e-3;       // m, only needs to be a solid body
  double speed = 0.02;        // m/s. The lab used 1e-4 m/s; 0.02 m/s is still quasi-static
                              // (the ribbon's first bending period is ~6 ms, the loading to
                              // the peak ~0.14 s): test_bend_test checks that halving it moves
                              // the peak by under 5 % (measured -0.7 %). At 0.05 m/s the peak is
                              // 1.9 % higher, at 0.1 m/s 7.5 % (docs/speed.md, "Summary").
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

// Closed forms the scene is compared with (docs/validation/bend.md, "Peak forces and slope"
// and "The beam closed form for the actual geometry").
// The bond section's second moment about the ribbon's mid-plane, m^4: each of the n_w rows
// of length bonds has one bond in each layer, at y_k = (k - (n - 1) / 2) 2 r, so
// I_total = n_w sum_k (pi R_b^4 / 4 + pi R_b^2 y_k^2) (the parallel axes; one layer: n_w pi
// R_b^4 / 4). Exact for the lattice under a uniform moment: its layers strain as y_k, its
// spheres turn together, and the bonds through the thickness and across carry nothing.
double ribbonBendingInertia(const RibbonSpec& ribbon, const BondSpec& bond);
// Euler-Bernoulli stiffness of the ribbon as a simply supported beam of span L with a
// central load: 48 E I_total / L^3.
double eulerBernoulliSlope(const BendTestSpec& spec, double span);
// Beam estimate of the breaking load, the outermost bonds at the strength: one layer
// F = n_w sigma pi R_b^3 / L; n layers F = 4 sigma I_total / (((n - 1) r + R_b) L).
double beamEstimatePeak(const BendTestSpec& spec, double span);

}  // namespace rm
