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
            "worker threads of the engine's loops over bonds, contacts and bodies (0: every "
            "core); results are the same for any count",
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
  return model == ContactModel::Hertz ? std::min(bond, rayleigh / substeps) : bond;
}

const char* TimeStepLimits::governingName() const {
  return model == ContactModel::Hertz && rayleigh / substeps < bond ? "rayleigh" : "bond";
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
  j["time_step_limit"] = limits.governingName();
}

std::string solverReport(ContactModel model, int threads, const TimeStepLimits& limits) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "contacts %s, %d thread%s; step limits: bond sqrt(m/k_n) %.3g s, Rayleigh %.3g s "
                "(%s governs)",
                contactModelName(model), threads, threads == 1 ? "" : "s", limits.bond,
                limits.rayleigh, limits.governingName());
  return buf;
}

}  // namespace rm
