#include "common/contact_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "engine/contact_law.hpp"
#include "engine/materials.hpp"

namespace rm {

const char* contactModelName(ContactModel m) {
  return m == ContactModel::Hertz ? "hertz" : "rigid";
}

void registerContactSolver(ParamSet& p, SolverSpec& solver, const std::string& hertzText) {
  p.choice("contact.model", &solver.contact_model,
           {{"hertz", ContactModel::Hertz}, {"rigid", ContactModel::Rigid}},
           "law of every contact: hertz (Hertz-Mindlin with Tsuji damping from Table 2's moduli "
           "and Table 3's restitution and friction, EDEM's law; forces independent of the step, "
           "the world integrates the bodies itself" +
               (hertzText.empty() ? std::string() : "; " + hertzText) +
               ") or rigid (every contact Bullet's sequential-impulse solver's: a contact's force "
               "is its impulse over the step, an impact lasts a step or two)");
  p.integer("solver.threads", &solver.threads, "-",
            "worker threads of the engine's loops over bonds and contact points (0: every "
            "core); results are the same for any count; 1 is the fastest measured on 2 cores "
            "(docs/speed.md)",
            0, 64);
}

void checkBondBackend(ContactModel model, BondBackend backend) {
  if (model == ContactModel::Hertz && backend == BondBackend::Constraint) {
    throw std::invalid_argument(
        "bond.backend, contact.model: constraint bonds are Bullet constraints, solved by its "
        "sequential-impulse solver, which contact.model hertz does not run (the world "
        "integrates the bodies itself): set bond.backend kernel, or contact.model rigid");
  }
}

double TimeStepLimits::governing() const {
  if (model != ContactModel::Hertz) return bond;
  const double contact = std::min(bond, rayleigh / substeps);
  return pinch > 0 ? std::min(contact, pinch) : contact;
}

const char* TimeStepLimits::governingName() const {
  if (model != ContactModel::Hertz) return "bond";
  if (pinch > 0 && pinch < std::min(bond, rayleigh / substeps)) return "pinch";
  return rayleigh / substeps < bond ? "rayleigh" : "bond";
}

double pinchTimeScale(double bondScale, double bondOmega, double sphereRadius, double sphereMass,
                      double barRadius, double gap, const HertzMindlinLaw& law) {
  const double overlap = 2 * sphereRadius - gap;
  if (!(overlap > 0)) return 0;
  const double rBar = 1.0 / (1.0 / sphereRadius + 1.0 / barRadius);
  const double rWall = sphereRadius;             // a flat wall (the trough's curvature is left out)
  const double ratio = std::cbrt(rWall / rBar);  // d_bar / d_wall
  const double dWall = overlap / (1 + ratio), dBar = overlap - dWall;
  const double s = 2 * law.e_star * (std::sqrt(rBar * dBar) + std::sqrt(rWall * dWall));
  const double omega = std::sqrt(bondOmega * bondOmega + s / sphereMass);
  return bondScale * bondOmega / omega;
}

void registerTimeStepFactor(ParamSet& params, double* factor, const std::string& limits) {
  params.real("solver.time_step_factor", factor, "-",
              "automatic time step as a fraction of " + limits +
                  "; the bonds are stable below 0.60 (formula A and B bonds; unstable from "
                  "there: bonds break and energy grows), so at most 0.40 is allowed (margin 1.5; "
                  "a bond of other poisson_ratio, damping_ratio or radius_multiplier is checked "
                  "against its own limit)",
              0.01, 0.4);
}

void registerBondedSolver(ParamSet& p, InteractionSpec& contact, SolverSpec& solver, double* factor,
                          const std::string& hertzText, const std::string& limits,
                          double maxTimeStep) {
  contact.registerParams(p, "contact");
  // Thornton's yield pressure of the ribbon's pairs (contact_law.hpp). Unset (0), the paper's
  // elastic Hertz-Mindlin law. The range's floor is far below any compact's strength
  // (2.9-4.5 MPa for the paper's bonds) and its ceiling above Hertz's pressures at the
  // scenes' speeds (a 1.8 mm A sphere struck at 2 m/s peaks at ~50 MPa), where the law is
  // elastic again.
  for (Material b : {Material::Ribbon, Material::Steel}) {
    const std::string pair = std::string("ribbon_") + materialName(b);
    p.real("contact." + pair + ".yield_pressure", &contact.pair(Material::Ribbon, b).yield_pressure,
           "Pa",
           "ribbon-" + std::string(materialName(b)) +
               ": limiting contact pressure of Thornton's elastic-perfectly plastic contact "
               "(0: elastic Hertz, the paper's law; needs contact.model hertz)",
           0.0, 1e9);
  }
  registerContactSolver(p, solver, hertzText);
  p.real("solver.time_step", &solver.time_step, "s",
         "fixed time step; 0 = automatic (solver.time_step_factor * the governing limit)", 0.0,
         maxTimeStep);
  registerTimeStepFactor(p, factor, limits);
  p.integer("solver.iterations", &solver.iterations, "-", "sequential-impulse iterations", 1, 1000);
}

TimeStepLimits ribbonStepLimits(ContactModel model, const RibbonSpec& ribbon,
                                const BondSpec& bond) {
  const BondSection s = bondSection(bond, ribbon.sphere_radius, 2 * ribbon.sphere_radius);
  return timeStepLimits(model, ribbon.sphereMass(), s.k_normal, ribbon.sphere_radius,
                        ribbon.density, bond.substeps);
}

TimeStepLimits timeStepLimits(ContactModel model, double mass, double kNormal, double radius,
                              double density, int substeps) {
  // Table 2's ribbon: its shear modulus and Poisson ratio; the density is the formula's (the
  // table leaves it to the formula), scaled with the mass where the scene scales masses.
  MaterialSpec ribbon = materialProperties(Material::Ribbon);
  ribbon.density = density;
  TimeStepLimits l;
  l.model = model;
  l.bond = std::sqrt(mass / kNormal);
  l.rayleigh = rayleighTimeStep(radius, ribbon);
  l.substeps = std::max(1, substeps);
  return l;
}

void writeSolverSummary(nlohmann::json& j, ContactModel model, int threads,
                        const TimeStepLimits& limits) {
  j["contact_model"] = contactModelName(model);
  j["threads"] = threads;
  j["bond_time_step_limit_s"] = limits.bond;
  j["rayleigh_time_step_s"] = limits.rayleigh;
  if (limits.pinch > 0) j["pinch_time_step_s"] = limits.pinch;
  j["time_step_limit"] = limits.governingName();
}

std::string solverReport(ContactModel model, int threads, const TimeStepLimits& limits) {
  char pinchText[60] = "";
  if (limits.pinch > 0) std::snprintf(pinchText, sizeof pinchText, ", pinch %.3g s", limits.pinch);
  char buf[260];
  std::snprintf(buf, sizeof buf,
                "contacts %s, %d thread%s; step limits: bond sqrt(m/k_n) %.3g s, Rayleigh %.3g s"
                "%s (%s governs)",
                contactModelName(model), threads, threads == 1 ? "" : "s", limits.bond,
                limits.rayleigh, pinchText, limits.governingName());
  return buf;
}

}  // namespace rm
