// The bonded scenes' world solver: the law of every contact (contact.model), the engine's
// worker threads (solver.threads) and the two limits the automatic time step is a fraction of.
// The bend test, the bonded mill, the drop test and the shear cell all register these keys
// and report them the same way.
//
// Two limits of an explicit step, each the time scale of one stiffness on one sphere:
//   bond:     sqrt(m / k_n), m a sphere's mass and k_n its bond's normal stiffness
//             (bond.hpp: the bonds are stable up to 0.60 of it for the formulas' bonds);
//   Rayleigh: pi r sqrt(rho / G) / (0.1631 nu + 0.8766) (contact_law.hpp), r and rho the
//             ribbon sphere's radius and density, G and nu the ribbon's (Table 2): the time a
//             Rayleigh wave takes to cross a sphere, which a Hertz contact needs resolved.
// With Hertz contacts the automatic step is solver.time_step_factor times the smaller; with
// rigid ones (Bullet's impulses) only the bond's applies. For the formulas' bonded ribbons the
// bond's is the smaller, so it governs under both laws:
//   A (r 0.9 mm, 4000 kg/m^3, E_b 60 MPa):  bond 12.0 us, Rayleigh 19.5 us;
//   B (r 0.45 mm, 7000 kg/m^3, E_b 300 MPa): bond 3.55 us, Rayleigh 12.9 us.
// (Mass scaling, the shear cell's run.mass_scale s, multiplies both by sqrt(s).)
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "engine/bond.hpp"
#include "engine/contact_law.hpp"
#include "engine/ribbon.hpp"
#include "engine/solver_spec.hpp"

namespace rm {

class ParamSet;

const char* contactModelName(ContactModel m);  // "hertz", "rigid"

// contact.model (into solver.contact_model) and solver.threads. `hertzText` says what hertz
// means in the scene (e.g. how its bars meet the spheres), appended to the key's description.
void registerContactSolver(ParamSet& params, SolverSpec& solver, const std::string& hertzText = "");

// Throws std::invalid_argument naming bond.backend and contact.model for constraint bonds
// under Hertz contacts: they are Bullet constraints, solved by its sequential-impulse solver,
// which a Hertz world does not run (the bonds would hold nothing).
void checkBondBackend(ContactModel model, BondBackend backend);

struct TimeStepLimits {
  ContactModel model = ContactModel::Hertz;
  double bond = 0;      // s, sqrt(m / k_n) of a sphere on its bond's normal spring
  double rayleigh = 0;  // s, Rayleigh time step of a ribbon sphere (computed for both laws)
  int substeps = 1;     // -, bond steps per world step (bond.substeps): the Rayleigh limit
                        // bounds the world (contact) step, so the bond step's is rayleigh / it
  // s, 0: none. Hertz only: the bond's scale shrunk so that a bonded sphere squeezed between
  // two walls (the mill's bar and trough, pinchTimeScale) keeps the bonds' stability margin.
  double pinch = 0;
  // s, of the bond step: what solver.time_step_factor multiplies. With Hertz contacts the
  // smaller of bond and rayleigh / substeps, with rigid ones the bond's.
  double governing() const;
  const char* governingName() const;  // "bond", "rayleigh" or "pinch"
};

// s: the pinch limit of TimeStepLimits. A sphere of radius r and mass m (kg) bonded with time
// scale `bondScale` (sqrt(m / k_n)) and stiffest bond mode `bondOmega` (rad/s,
// bondStableTimeStep), pressed by a capsule of radius `barRadius` against a flat wall `gap`
// away (all m), overlaps the two by 2r - gap in all, shared so that the two Hertz forces are
// equal (d_bar / d_wall = (R*_wall / R*_bar)^(1/3)). Each contact then adds a stiffness
// S = 2 E* sqrt(R* d) (`law`'s E*) and the sphere's stiffest mode rises to
// sqrt(bondOmega^2 + (S_bar + S_wall) / m): the bond's scale times bondOmega over that.
// 0 when the sphere passes the gap untouched (2r <= gap). For formula A in the bonded mill's
// 1 mm gap the overlaps are 0.41 and 0.39 mm and the limit is 0.72 of the bond's scale; a run
// at the bond's default factor (0.40) of the bond scale gained 12 % of its energy scale in one
// pinch, at 0.30 it stayed within 1e-5.
double pinchTimeScale(double bondScale, double bondOmega, double sphereRadius, double sphereMass,
                      double barRadius, double gap, const HertzMindlinLaw& law);

// solver.time_step_factor into *factor, range [0.01, 0.40]. `limits` says what it is a
// fraction of in the scene; the bonds' stability and margin are said the same way everywhere.
void registerTimeStepFactor(ParamSet& params, double* factor, const std::string& limits);

// The bonded scenes' contact and solver keys, in this order: contact.* (Table 3) into
// `contact`, contact.model and solver.threads (registerContactSolver with `hertzText`),
// solver.time_step (0: automatic; at most `maxTimeStep` s), solver.time_step_factor into
// *factor (registerTimeStepFactor with `limits`) and solver.iterations.
void registerBondedSolver(ParamSet& params, InteractionSpec& contact, SolverSpec& solver,
                          double* factor, const std::string& hertzText, const std::string& limits,
                          double maxTimeStep = 1e-3);

// The limits of a scene of unscaled bonded ribbons: its sphere's mass and bond, Table 2's
// ribbon, the bond's sub-steps.
TimeStepLimits ribbonStepLimits(ContactModel model, const RibbonSpec& ribbon, const BondSpec& bond);

// `mass` kg and `kNormal` N/m of the bond; `radius` m and `density` kg/m^3 of a ribbon sphere
// in the simulation (mass-scaled where the scene scales masses); G and nu are the ribbon's.
TimeStepLimits timeStepLimits(ContactModel model, double mass, double kNormal, double radius,
                              double density, int substeps = 1);

// The summary's solver fields: contact_model, threads (the workers the world used),
// bond_time_step_limit_s, rayleigh_time_step_s, time_step_limit ("bond" or "rayleigh").
void writeSolverSummary(nlohmann::json& j, ContactModel model, int threads,
                        const TimeStepLimits& limits);

// One console line: "contacts hertz, 2 threads; step limits: bond 12 us, Rayleigh 19.5 us
// (bond governs)".
std::string solverReport(ContactModel model, int threads, const TimeStepLimits& limits);

}  // namespace rm
