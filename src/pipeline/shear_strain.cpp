#include "pipeline/shear_strain.hpp"

#include <numbers>
#include <stdexcept>

namespace rm {
namespace {

void checkCell(const ShearCellGeometry& c) {
  if (!(c.median_diameter > 0) || !(c.sheet_thickness > 0) || !(c.grip_factor > 0)) {
    throw std::invalid_argument(
        "shear cell: median diameter, sheet thickness and grip factor must be positive");
  }
}

}  // namespace

double millShearStrain(double bar_speed, double duration, double gap) {
  if (!(bar_speed > 0) || !(gap > 0) || !(duration >= 0)) {
    throw std::invalid_argument(
        "mill shear strain needs a positive bar speed and gap, and a "
        "non-negative duration");
  }
  return bar_speed * duration / gap;
}

double cellRotationForStrain(double strain, const ShearCellGeometry& c) {
  checkCell(c);
  return strain * 360.0 * c.sheet_thickness /
         (std::numbers::pi * c.median_diameter * c.grip_factor);
}

double cellStrainForRotation(double theta_deg, const ShearCellGeometry& c) {
  checkCell(c);
  return theta_deg * std::numbers::pi * c.median_diameter * c.grip_factor /
         (360.0 * c.sheet_thickness);
}

}  // namespace rm
