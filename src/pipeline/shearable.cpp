#include "pipeline/shearable.hpp"

namespace rm {

ShearableSplit splitShearable(const std::vector<Fragment>& fragments, double annulus_width) {
  ShearableSplit s;
  for (const Fragment& f : fragments) {
    // "longest dimension being greater than 20 mm" (2.6): exactly 20 mm still fits.
    (f.longest > annulus_width ? s.set_aside : s.shearable).push_back(f);
  }
  s.m_shear = totalMass(s.shearable);
  s.m_impact = s.m_shear + totalMass(s.set_aside);
  return s;
}

}  // namespace rm
