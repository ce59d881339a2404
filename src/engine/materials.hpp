// Materials and per-pair contact laws (paper Tables 2 and 3).
#pragma once

#include <string>

namespace rm {

class ParamSet;

// Two materials take part in every scene: the ribbon and the mill's steel.
enum class Material : int { Ribbon = 0, Steel = 1 };
inline constexpr int kMaterialCount = 2;

struct MaterialSpec {
  double density = 4000.0;       // kg/m^3
  double shear_modulus = 0.1e9;  // Pa. Bullet's contacts are rigid (impulse based), so the
                                 // clumped scenes do not use it; kept for the record and for
                                 // the bond model's defaults.
  double poisson_ratio = 0.25;   // -
};

// One pair's contact law. Bullet's own rule combines per-body values by product; we replace
// it with a table indexed by the two materials, so these are the pair's values exactly.
struct ContactPairSpec {
  double restitution = 0.4;        // -, normal coefficient of restitution
  double sliding_friction = 0.5;   // -, Coulomb coefficient
  double rolling_friction = 0.01;  // -, EDEM-style: resisting torque = mu_r * R * F_n
};

struct InteractionSpec {
  ContactPairSpec ribbon_ribbon{0.3, 0.5, 0.01};
  ContactPairSpec ribbon_steel{0.4, 0.5, 0.01};
  ContactPairSpec steel_steel{0.4, 0.5, 0.01};  // never met in a scene (steel parts are static
                                                // or kinematic); present so the table is full

  const ContactPairSpec& pair(Material a, Material b) const {
    if (a == Material::Ribbon && b == Material::Ribbon) return ribbon_ribbon;
    if (a == Material::Steel && b == Material::Steel) return steel_steel;
    return ribbon_steel;
  }
  void registerParams(ParamSet& params, const std::string& prefix);
};

// Table 2 (the formulas' densities are in formula.hpp).
inline constexpr double kSteelDensity = 7800.0;  // kg/m^3

}  // namespace rm
