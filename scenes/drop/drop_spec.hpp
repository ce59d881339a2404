// The drop test's definition (Scene 4, drop.hpp): what is dropped, how, onto what, and when a
// ribbon's run ends; its keys, its checks and the values derived from it (the bond's step
// limits, the resolved ribbon and bond, the wave closed forms), and the names of the files a
// run writes. Plain data: no Bullet and no world (the chain builds these specs in code).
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

// The drop test's output files, in the run's folder (drop_report.hpp writes them).
inline constexpr const char* kDropFragmentsFile = "fragments.csv";  // every fragment
inline constexpr const char* kDropImpactFragmentsFile =
    "impact_fragments.csv";  // what predict --impact-fragments reads
inline constexpr const char* kDropRibbonsFile = "ribbons.csv";      // one row per ribbon
inline constexpr const char* kDropPlotFile = "fragment_sizes.png";  // plot_drop.py's

// Where a drop test stands in the prediction (stage 2, paper Fig. 3): ribbons first hit at the
// top (by a bar, slower) or at the bottom of the mill. `Auto`: the zone whose drop speed in
// data/paper/impact_drop_tests.csv (top 2.75, bottom 4 m/s) is nearer impact.speed.
enum class ImpactZone { Auto, Top, Bottom };

struct DropImpactSpec {
  double speed = 4.0;         // m/s, straight down at creation (paper 3.5: 4 m/s for impacts at
                              // the bottom of the mill, 2.75 m/s for those at the top)
  double angle_deg = 60.0;    // deg, of the ribbon's long axis to the horizontal (paper 2.5:
                              // "impact angles of approximately 60 deg with the horizontal")
  double angle_sd_deg = 0.0;  // deg, spread of each ribbon's angle about angle_deg: a normal
                              // draw per ribbon, folded into [0, 90] (a ribbon at -a or at
                              // 180 - a meets the floor as at a, by symmetry). The lab's
                              // ribbons "rotated slightly as they were dropped" (paper 2.5);
                              // the paper gives no spread, so 0 (every ribbon at angle_deg)
  double start_gap = 20e-6;   // m, between the ribbon's lowest point and the base at creation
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
  // deg, ribbon k's impact angle: angle_deg, or with angle_sd_deg > 0 its own draw, from a
  // stream derived from ribbonSeed(k) apart from the bond strengths' (so the spread changes no
  // ribbon's bonds).
  double ribbonAngleDeg(int k) const;
  static RibbonSpec formulaRibbon(Formula which);
  RibbonSpec resolvedRibbon() const { return ribbon.over(formulaRibbon(formula)); }
  BondSpec resolvedBond() const { return resolveFormulaBond(bond, bond_overrides, formula); }
  void registerParams(ParamSet& params);
  // A ribbon's orientation at creation: world from the ribbon frame of ribbon.hpp (width
  // along y, long axis at `angleDeg` to the horizontal in the x-z plane, rising towards +x).
  static Eigen::Isometry3d ribbonOrientation(double angleDeg);
};

// Closed form the scene is read against (docs/validation/drop.md, "Against Fig. 15", the wave
// estimate): the stress a bond carries in the wave that starts when a row of spheres is
// stopped by the base while its neighbours still move. For a chain of spheres of mass m
// joined by axial springs k_n, a step of velocity dv at one end sends a wave whose spring
// force is dv sqrt(k_n m); over the bond's section that is dv sqrt(k_n m) / (pi R_b^2), Pa.
// (For a continuum bar it is the familiar rho c dv.)
double bondWaveStressPerSpeed(const DropTestSpec& spec);  // Pa per m/s
// The impact speed at which that wave alone reaches the bond's tensile strength, for a step
// dv = v (the struck row stopped) or (1 + e) v (rebounding with e, ribbon-steel): the
// breakage threshold lies between the two.
double waveCriticalSpeed(const DropTestSpec& spec, double restitution);  // m/s

}  // namespace rm
