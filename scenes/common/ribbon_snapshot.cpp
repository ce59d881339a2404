#include "common/ribbon_snapshot.hpp"

#include "engine/body_state.hpp"
#include "engine/bond.hpp"
#include "engine/bonded_ribbon.hpp"

namespace rm {

SceneSnapshot fragmentSnapshot(double time) {
  SceneSnapshot s;
  s.time = time;
  s.group_name = "fragment";
  return s;
}

DrawnRibbon drawRibbonSpheres(SceneSnapshot& s, const BondedRibbon& ribbon, double radius,
                              int groupBase, const std::function<bool(int)>& left) {
  DrawnRibbon drawn;
  const std::vector<int> label =
      fragmentLabels(ribbon.bonds(), ribbon.sphereCount(), &drawn.fragments);
  drawn.index.assign(ribbon.sphereCount(), -1);
  for (int i = 0; i < ribbon.sphereCount(); ++i) {
    if (left && left(i)) continue;
    const BodyState b = bodyState(ribbon.sphere(i));
    SphereSnapshot sp;
    sp.centre = b.pose.translation();
    sp.radius = radius;
    sp.group = groupBase + label[i];
    sp.velocity = b.velocity;
    drawn.index[i] = static_cast<int>(s.spheres.size());
    s.spheres.push_back(sp);
  }
  return drawn;
}

void drawRibbonBonds(SceneSnapshot& s, const BondedRibbon& ribbon, const DrawnRibbon& drawn,
                     const std::function<bool(int)>& hide) {
  const BondNetwork& bonds = ribbon.bonds();
  for (int b = 0; b < bonds.size(); ++b) {
    const int ia = drawn.index[bonds.sphereA(b)], ib = drawn.index[bonds.sphereB(b)];
    if (ia < 0 || ib < 0 || (hide && hide(b))) continue;
    BondSnapshot bs;
    bs.a = ia;
    bs.b = ib;
    bs.broken = !bonds.alive(b);
    s.bonds.push_back(bs);
  }
}

}  // namespace rm
