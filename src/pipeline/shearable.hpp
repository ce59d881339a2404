// The shear cell can only take fragments that fit across its annulus (paper 2.6): fragments
// whose longest dimension exceeds the 20 mm annulus width are set aside, and the prediction
// carries m_shear / m_impact through (Eq. 5). The paper measured 55 % (formula A) and 39 % (B)
// of the impact product as shearable.
#pragma once

#include <vector>

#include "pipeline/sieve.hpp"

namespace rm {

// Ajax cell (2.6): inner radius 60 mm, outer 80 mm.
inline constexpr double kShearCellAnnulusWidth = 0.020;  // m

struct ShearableSplit {
  std::vector<Fragment> shearable;  // longest <= width, go into the cell
  std::vector<Fragment> set_aside;  // longest > width
  double m_impact = 0;              // kg, all fragments
  double m_shear = 0;               // kg, the shearable ones
  double fraction() const { return m_impact > 0 ? m_shear / m_impact : 0.0; }
};

// Splits fragments by their longest dimension; m_impact = m_shear + m_set_aside exactly in the
// sense that both are sums over a partition of the input.
ShearableSplit splitShearable(const std::vector<Fragment>& fragments,
                              double annulus_width = kShearCellAnnulusWidth);

}  // namespace rm
