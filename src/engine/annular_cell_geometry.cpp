// AnnularCellGeometry's closed forms: data only, with no world, so that the scene specs and
// the chain link them without Bullet (ribbonmill_engine_data). The rig is built in
// annular_cell.cpp.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/annular_cell.hpp"

namespace rm {

int AnnularCellGeometry::ridgeCount() const {
  return std::max(
      1, static_cast<int>(std::lround(2 * std::numbers::pi * medianRadius() / ridges.pitch)));
}

double AnnularCellGeometry::annulusArea() const {
  return std::numbers::pi * (outer_radius * outer_radius - inner_radius * inner_radius);
}

}  // namespace rm
