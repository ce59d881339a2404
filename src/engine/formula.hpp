// The two ribbon formulas of the paper, and every property the paper gives for each: one
// table, so a scene that needs a formula's density, its bonded-sphere size or its calibrated
// bond reads it here.
#pragma once

namespace rm {

enum class Formula { A, B };

struct FormulaProperties {
  const char* name;             // "A" or "B"
  double density;               // kg/m^3 (Table 2)
  double bonded_sphere_radius;  // m, sphere radius of the bonded ribbons (2.2: A 0.9, B 0.45 mm)
  double bend_width;            // m, bend-test ribbon width (2.2: A 20, B 26 mm)
  double bend_length;           // m, bend-test ribbon length (2.2: 50 mm both)
  double bond_youngs_modulus;   // Pa, the paper's calibrated bond (Tables 6, 7: A 60, B 300 MPa)
  double bond_strength;         // Pa, its tensile = shear = compressive strength (A 2.9, B 4.5 MPa)
};

const FormulaProperties& formulaProperties(Formula f);
inline const char* formulaName(Formula f) {
  return formulaProperties(f).name;
}

}  // namespace rm
