// The bond's law as data and closed forms, with no world: its keys (BondSpec), its strength
// draws, its section, its stable time step, its stresses and its failure rule. Split from
// bond.cpp, which builds bonds in a PhysicsWorld, so that the scene specs and the chain link
// this without Bullet (ribbonmill_engine_data).
#include "engine/bond.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "core/config.hpp"
#include "core/random.hpp"

namespace rm {

double maxStrengthCov(StrengthDistribution d) {
  return d == StrengthDistribution::Weibull ? 2.0 : 1.0;
}

const char* strengthDistributionName(StrengthDistribution d) {
  return d == StrengthDistribution::Weibull ? "weibull" : "normal";
}

void checkStrengthDistribution(const BondSpec& spec, const std::string& prefix) {
  const double c = spec.strength_cov;
  const double cmax = maxStrengthCov(spec.strength_distribution);
  if (!(c >= 0) || c > cmax) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.6g", c);
    throw std::invalid_argument(
        prefix + ".strength_cov: " + buf + " is outside the range " + prefix +
        ".strength_distribution " + strengthDistributionName(spec.strength_distribution) +
        " allows (allowed: 0 to " + (cmax == 1.0 ? "1" : "2") +
        "; normal 0 to 1, its factor being clipped at 0.05 of the mean; weibull 0 to 2)");
  }
}

double weibullCov(double m) {
  // CoV^2 = Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1, through log-gamma (large m: both near 1).
  const double r = std::exp(std::lgamma(1.0 + 2.0 / m) - 2.0 * std::lgamma(1.0 + 1.0 / m));
  return std::sqrt(std::max(0.0, r - 1.0));
}

double weibullModulusForCov(double cov) {
  if (!(cov > 0) || cov > maxStrengthCov(StrengthDistribution::Weibull)) {
    throw std::invalid_argument("Weibull strength CoV must be in (0, 2]");
  }
  // CoV(m) falls monotonically: CoV(0.5) = 2.24, CoV(1) = 1, m ~ 1.28 / CoV for small CoV.
  double lo = std::log(0.5), hi = std::log(1e7);
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    (weibullCov(std::exp(mid)) > cov ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

double drawStrengthFactor(const BondSpec& spec, double weibullModulus, Rng& rng) {
  if (!(spec.strength_cov > 0)) return 1.0;
  if (spec.strength_distribution == StrengthDistribution::Weibull) {
    // Inverse CDF of a Weibull of modulus m and mean 1: scale 1 / Gamma(1 + 1/m). u is kept
    // off 0 (half the generator's resolution) so no bond gets a strength of exactly 0.
    const double m = weibullModulus;
    const double u = rng.uniform() + 0x1.0p-54;  // (0, 1)
    return std::pow(-std::log(u), 1.0 / m) / std::exp(std::lgamma(1.0 + 1.0 / m));
  }
  // Truncated at +-3 sd and kept above 5 % of the mean.
  const double z = std::clamp(rng.normal(), -3.0, 3.0);
  return std::max(0.05, 1.0 + spec.strength_cov * z);
}

double drawStrengthFactor(const BondSpec& spec, Rng& rng) {
  const bool weibull =
      spec.strength_distribution == StrengthDistribution::Weibull && spec.strength_cov > 0;
  return drawStrengthFactor(spec, weibull ? weibullModulusForCov(spec.strength_cov) : 0.0, rng);
}

void BondSpec::registerParams(ParamSet& p, const std::string& prefix) {
  p.choice(prefix + ".backend", &backend,
           {{"kernel", BondBackend::Kernel}, {"constraint", BondBackend::Constraint}},
           "bonds as explicit forces of a batched kernel (default), or as Bullet six-spring "
           "constraints (the reference)");
  p.real(prefix + ".youngs_modulus", &youngs_modulus, "Pa", "bond Young's modulus", 1e3, 1e12);
  p.real(prefix + ".poisson_ratio", &poisson_ratio, "-", "bond Poisson ratio", 0.0, 0.499);
  p.real(prefix + ".radius_multiplier", &radius_multiplier, "-",
         "bond radius as a multiple of the smaller sphere radius", 0.01, 2.0);
  p.flag(prefix + ".set_strengths_equal", &set_strengths_equal,
         "shear and compressive strengths follow the tensile strength (the paper's choice)");
  p.real(prefix + ".tensile_strength", &tensile_strength, "Pa",
         "bond tensile strength (the paper's 'bond strength')", 1.0, 1e12);
  p.then([this] {
    if (set_strengths_equal) shear_strength = compressive_strength = tensile_strength;
  });
  p.real(prefix + ".shear_strength", &shear_strength, "Pa", "bond shear strength", 1.0, 1e12);
  p.real(prefix + ".compressive_strength", &compressive_strength, "Pa", "bond compressive strength",
         1.0, 1e12);
  // The distribution before the CoV, so the CoV's check (run when it is read) sees it.
  p.choice(prefix + ".strength_distribution", &strength_distribution,
           {{"normal", StrengthDistribution::Normal}, {"weibull", StrengthDistribution::Weibull}},
           "law of the bond strengths around their mean (the strength keys) when strength_cov > "
           "0: normal (clipped at 0.05 of the mean) or weibull (modulus from strength_cov)");
  p.real(prefix + ".strength_cov", &strength_cov, "-",
         "coefficient of variation of the bond strengths (one draw per bond; at most 1 for the "
         "normal, 2 for the weibull)",
         0.0, 2.0);
  p.then([this, prefix] { checkStrengthDistribution(*this, prefix); });
  p.real(prefix + ".damping_ratio", &damping_ratio, "-",
         "viscous damping of each bond spring, fraction of the pair's critical damping", 0.0, 1.0);
  p.integer(prefix + ".substeps", &substeps, "-",
            "kernel backend: bond sub-steps per world (contact) step", 1, 1000);
  p.flag(prefix + ".bonded_spheres_collide", &bonded_spheres_collide,
         "contacts between bonded spheres act in parallel with the bond (default false)");
  p.flag(prefix + ".exact_springs", &exact_springs,
         "constraint backend: spring rows deliver exactly their spring impulse (false: Bullet's "
         "default rows)");
}

BondSection bondSection(const BondSpec& spec, double sphereRadius, double length) {
  if (!(sphereRadius > 0) || !(length > 0)) {
    throw std::invalid_argument("bond needs a positive sphere radius and length");
  }
  BondSection s;
  s.radius = spec.radius_multiplier * sphereRadius;
  s.length = length;
  s.area = std::numbers::pi * s.radius * s.radius;
  s.inertia = std::numbers::pi * std::pow(s.radius, 4) / 4.0;
  s.polar = 2.0 * s.inertia;
  const double E = spec.youngs_modulus;
  const double G = spec.shearModulus();
  s.k_normal = E * s.area / length;
  s.k_shear = G * s.area / length;
  s.k_bend = E * s.inertia / length;
  s.k_twist = G * s.polar / length;
  return s;
}

BondStepLimit bondStableTimeStep(const BondSection& s, double sphereMass, double sphereInertia,
                                 double dampingRatio, int bondsPerSphere) {
  const double m = sphereMass, I = sphereInertia, z = dampingRatio;
  const double b = std::max(1, bondsPerSphere);
  const double l = 0.5 * s.length;
  // The kernel's damping coefficients (bond_kernel.cpp): a fraction of the pair's critical
  // damping, with the pair's reduced mass m/2 and moment I/2.
  const double cn = 2 * z * std::sqrt(s.k_normal * 0.5 * m);
  const double ct = 2 * z * std::sqrt(s.k_shear * 0.5 * m);
  const double cb = 2 * z * std::sqrt(s.k_bend * 0.5 * I);
  BondStepLimit best;
  auto consider = [&best](double omega, double zeta, const char* mode) {
    const double dt = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / omega;
    if (best.time_step == 0 || dt < best.time_step) best = {dt, omega, mode};
  };
  const double wShear = std::sqrt(2 * b * s.k_shear * l * l / I);
  consider(wShear, b * ct * l * l / (I * wShear), "shear-rotation");
  const double wBend = std::sqrt(2 * b * s.k_bend / I);
  consider(wBend, b * cb / (I * wBend), "bending");
  const double wAxial = std::sqrt(4 * (s.k_normal + s.k_shear) / m);
  consider(wAxial, 2 * (cn + ct) / (m * wAxial), "translation");
  return best;
}

BondStepLimit gridBondStepLimit(const BondSpec& spec, double sphereRadius, double sphereMass,
                                int spheresLong, int spheresWide) {
  const BondSection s = bondSection(spec, sphereRadius, 2 * sphereRadius);
  const int b = std::min(2, spheresLong - 1) + std::min(2, spheresWide - 1);
  return bondStableTimeStep(s, sphereMass, 0.4 * sphereMass * sphereRadius * sphereRadius,
                            spec.damping_ratio, b);
}

void checkBondStep(double dt, double fixedStep, double factor, double natural,
                   const BondStepLimit& limit) {
  const double allowed = limit.time_step / kBondStepMargin;
  if (!(dt > allowed)) return;
  char buf[640];
  if (fixedStep > 0) {
    std::snprintf(buf, sizeof buf,
                  "solver.time_step: %.3g s is above the bonds' stable step: their stiffest "
                  "mode (%s, %.3g rad/s) is stable below %.3g s, and a run may use at most "
                  "that / %.1f = %.3g s; set solver.time_step <= %.3g s, or 0 for the automatic "
                  "step",
                  fixedStep, limit.mode, limit.omega, limit.time_step, kBondStepMargin, allowed,
                  allowed);
  } else {
    std::snprintf(buf, sizeof buf,
                  "solver.time_step_factor: %.3g gives a bond step of %.3g s, above the bonds' "
                  "stable step: their stiffest mode (%s, %.3g rad/s) is stable below factor %.3g "
                  "(%.3g s) with this bond (bond.poisson_ratio, bond.damping_ratio, "
                  "bond.radius_multiplier set it), and a run may use at most that / %.1f; set "
                  "solver.time_step_factor <= %.3g",
                  factor, dt, limit.mode, limit.omega, limit.time_step / natural, limit.time_step,
                  kBondStepMargin, allowed / natural);
  }
  throw std::invalid_argument(buf);
}

const char* breakModeName(BreakMode m) {
  switch (m) {
    case BreakMode::Tension:
      return "tension";
    case BreakMode::Shear:
      return "shear";
    case BreakMode::Compression:
      return "compression";
  }
  return "?";
}

BondStress bondStress(const BondSection& s, const BondLoad& load) {
  BondStress st;
  const double bendingStress = load.bending * s.radius / s.inertia;
  st.tensile = load.normal / s.area + bendingStress;
  st.compressive = -load.normal / s.area + bendingStress;
  st.shear = load.shear / s.area + load.torsion * s.radius / s.polar;
  return st;
}

bool bondFails(const BondStress& stress, const BondStrength& strength, BreakMode* mode) {
  const double ratios[3] = {stress.tensile / strength.tensile, stress.shear / strength.shear,
                            stress.compressive / strength.compressive};
  int worst = 0;
  for (int k = 1; k < 3; ++k) {
    if (ratios[k] > ratios[worst]) worst = k;
  }
  if (ratios[worst] <= 1.0) return false;
  if (mode != nullptr) *mode = static_cast<BreakMode>(worst);
  return true;
}

}  // namespace rm
