// The paper's two shear strains, and the rotation that makes them equal.
//
// In the mill (Eq. 2): a fragment dragged by a bar through the bar-trough gap for t seconds is
// sheared by Gamma = V_r t / d, V_r the bar-centre speed and d the gap.
// In the annular shear cell (Eq. 4): turning the base by theta degrees shears a sheet of
// thickness h by Gamma = theta pi D_c f / (360 h), D_c the cell's median diameter and f the
// grip factor (the fraction of the base's travel the sheet follows).
//
// The paper's Table 8 rotations follow from its strains with h = 0.9 mm (168 -> 124 deg,
// 250 -> 184, 93 -> 68 for formula A), although its text calls h the sheet thickness, which for
// formula A would be the 1.8 mm ribbon. ShearCellGeometry keeps h a field and says so.
#pragma once

namespace rm {

struct ShearCellGeometry {
  double median_diameter = 0.140;   // m, D_c: inner radius 60 mm, outer 80 mm (Ajax cell)
  double sheet_thickness = 0.9e-3;  // m, h; 0.9 mm reproduces the paper's Table 8 angles
  double grip_factor = 1.0;         // -, f (the paper's value)
};

// Eq. 2. bar_speed m/s (> 0), duration s (>= 0), gap m (> 0); throws std::invalid_argument.
double millShearStrain(double bar_speed, double duration, double gap);
// Eq. 4 and its inverse: the base rotation (deg) giving `strain`, and the strain of a rotation.
double cellRotationForStrain(double strain, const ShearCellGeometry& cell);
double cellStrainForRotation(double theta_deg, const ShearCellGeometry& cell);

}  // namespace rm
