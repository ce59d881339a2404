// Materials and per-pair contact laws (paper Tables 2 and 3).
#pragma once

#include <string>

namespace rm {

class ParamSet;

// The materials of every scene: the ribbon and the steel of the mill, the bend rig and the
// cells. A material is an index into the tables below.
enum class Material : int { Ribbon = 0, Steel = 1 };
inline constexpr int kMaterialCount = 2;
const char* materialName(Material m);  // "ribbon", "steel"

struct MaterialSpec {
  double density = 0;        // kg/m^3 (a ribbon's comes from its formula, formula.hpp)
  double shear_modulus = 0;  // Pa
  double poisson_ratio = 0;  // -
  // Young's modulus E = 2 G (1 + nu), Pa.
  double youngsModulus() const { return 2.0 * shear_modulus * (1.0 + poisson_ratio); }
};
// Table 2: ribbon G 0.1 GPa, nu 0.25 (density 0: by formula); steel 7800 kg/m^3, G 182 GPa,
// nu 0.25. Bullet's contacts are rigid (impulse based), so the moduli enter only where a scene
// sets contact stiffness from them (Hertz) and as the bond model's defaults.
const MaterialSpec& materialProperties(Material m);

// One pair's contact law. Bullet's own rule combines per-body values by product; we replace
// it with a table indexed by the two materials, so these are the pair's values exactly.
struct ContactPairSpec {
  double restitution = 0.4;        // -, normal coefficient of restitution
  double sliding_friction = 0.5;   // -, Coulomb coefficient
  double rolling_friction = 0.01;  // -, EDEM-style: resisting torque = mu_r * R * F_n
  // Pa: Thornton's limiting contact pressure of an elastic - perfectly plastic contact
  // (contact_law.hpp); 0 = elastic (Hertz), the paper's law. Penalty contacts only.
  double yield_pressure = 0;
};

// The contact law of every pair of materials (Table 3), a symmetric table: pair(a, b) and
// pair(b, a) are the same entry. Keys: <prefix>.<a>_<b>.*, e.g. contact.ribbon_steel.restitution.
struct InteractionSpec {
  static constexpr int kPairCount = kMaterialCount * (kMaterialCount + 1) / 2;
  // Table 3: restitution 0.3 ribbon-ribbon, 0.4 ribbon-steel; sliding 0.5, rolling 0.01. A
  // steel-steel contact never happens (steel parts are static or kinematic); its entry only
  // keeps the table full.
  ContactPairSpec pairs[kPairCount] = {{0.3, 0.5, 0.01}, {0.4, 0.5, 0.01}, {0.4, 0.5, 0.01}};

  static constexpr int slot(Material a, Material b) {
    int i = static_cast<int>(a), j = static_cast<int>(b);
    if (i > j) {
      const int t = i;
      i = j;
      j = t;
    }
    return i * kMaterialCount - i * (i - 1) / 2 + (j - i);  // upper triangle, row by row
  }
  const ContactPairSpec& pair(Material a, Material b) const { return pairs[slot(a, b)]; }
  ContactPairSpec& pair(Material a, Material b) { return pairs[slot(a, b)]; }
  void registerParams(ParamSet& params, const std::string& prefix);
};

}  // namespace rm
