// The shear cell's definition (Scene 5, shear_cell.hpp): the cell, the feed, the load and the
// sieve; its keys, its checks, the values derived from it (the Table 8 condition's stress and
// strain, the base's schedule, the feed pieces, the step limits of the mass-scaled world), and
// the names of the files a run writes. Plain data: no Bullet and no world (the chain builds
// these specs in code).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/contact_solver.hpp"
#include "common/formula_bond.hpp"
#include "engine/annular_cell.hpp"
#include "engine/bond.hpp"
#include "engine/formula.hpp"
#include "engine/materials.hpp"
#include "engine/solver_spec.hpp"
#include "pipeline/shear_sequence.hpp"
#include "pipeline/shear_strain.hpp"

namespace rm {

class ParamSet;

// The shear cell's output files, in the run's folder.
inline constexpr const char* kCellEventsFile = "events.csv";  // one row per event
inline constexpr const char* kCellShearEventsFile =
    "shear_events.csv";  // the contents after each event, as the pipeline reads them
inline constexpr const char* kCellPassingFile = "passing_fragments.csv";  // every one sieved out
inline constexpr const char* kCellPlotFile = "table9_passing.png";        // plot_shear_cell.py's

struct ShearFeedSpec {
  // Pieces from keys (fragments_csv empty): `pieces` equal rectangles of bonded spheres. The
  // default 10.8 x 10.8 mm (6 x 6 spheres of A) is a drop-test fragment as the paper's
  // shearable feed had them: a 20 mm wide ribbon broken across and along into pieces about
  // half its width, longest (diagonal 15.3 mm) under the 20 mm annulus width, all well above
  // the 3.35 mm sieve (docs/scenes/shear_cell.md, "The feed").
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
                                // Quasi-static (docs/scenes/shear_cell.md, "Quasi-static,
                                // mass-scaled"): the kinetic energy stays a small fraction
                                // of the work done (summary: energy_ratio).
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
  std::optional<double> sphere_radius;  // m; unset: the formula's (A 0.9, B 0.45 mm) over
                                        // `layers` (the formula's thickness kept)
  std::optional<int> layers;            // -, the pieces' layers of spheres through their
                                        // thickness (engine/ribbon.hpp); unset: 1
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

  // The pieces' spheres as RibbonOverrides resolves them (refusing a radius set with more
  // than one layer).
  double sphereRadius() const {
    return RibbonOverrides{sphere_radius, {}, {}, {}, layers}
        .over(formulaBondedRibbon(formula))
        .sphere_radius;
  }
  int ribbonLayers() const { return layers.value_or(1); }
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

}  // namespace rm
